// Robot bodies as the sensors see them: rectangles length × width around the body centre.
#include <algorithm>
#include <cmath>

#include "sensor_internal.hpp"

namespace csf::sim::sensor_detail {

Body body_of(const csf::model::Pose2D& pose, double length, double width) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double hl = length / 2, hw = width / 2;
  // Front left, back left, back right, front right: counter-clockwise.
  const double lx[4] = {hl, -hl, -hl, hl};
  const double ly[4] = {hw, hw, -hw, -hw};
  Body b;
  for (int i = 0; i < 4; ++i) {
    b.corners[static_cast<std::size_t>(i)] = {pose.x + c * lx[i] - s * ly[i],
                                              pose.y + s * lx[i] + c * ly[i]};
  }
  return b;
}

bool segment_hits_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      const csf::model::Pose2D& pose, double length, double width) {
  // Far from the segment (beyond the half diagonal): no trigonometry needed.
  const Eigen::Vector2d centre = pose.position(), ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((centre - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  const double reach2 = (length * length + width * width) / 4;
  if ((a + u * ab - centre).squaredNorm() > reach2) return false;
  // Slab test in the box frame, for the parameter t in [0, 1] along a → b.
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const Eigen::Vector2d ra = a - centre;
  const Eigen::Vector2d la{c * ra.x() + s * ra.y(), -s * ra.x() + c * ra.y()};
  const Eigen::Vector2d d{c * ab.x() + s * ab.y(), -s * ab.x() + c * ab.y()};
  const double half[2] = {length / 2, width / 2};
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 2; ++k) {
    const double o = la[k], dk = d[k];
    if (std::abs(dk) < 1e-15) {
      if (std::abs(o) > half[k]) return false;
      continue;
    }
    double ta = (-half[k] - o) / dk, tb = (half[k] - o) / dk;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace csf::sim::sensor_detail
