#include "csf/planning/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace csf::planning {
namespace {

// Parameter in [0, 1] of the point of segment a–b closest to p.
double project(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 < 1e-18) return 0.0;
  return std::clamp((p - a).dot(d) / len2, 0.0, 1.0);
}

struct Closest {
  std::size_t segment = 0;  // index of the segment's first point
  double t = 0.0;           // parameter along it
  double distance = std::numeric_limits<double>::infinity();
};

Closest closest(const Polyline& path, const Eigen::Vector2d& p) {
  Closest best;
  if (path.size() == 1) best.distance = (path[0] - p).norm();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double t = project(path[i], path[i + 1], p);
    const double dist = (path[i] + t * (path[i + 1] - path[i]) - p).norm();
    if (dist < best.distance) best = {i, t, dist};
  }
  return best;
}

}  // namespace

double length(const Polyline& path) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) sum += (path[i + 1] - path[i]).norm();
  return sum;
}

Eigen::Vector2d point_at(const Polyline& path, double s) {
  if (path.empty()) return Eigen::Vector2d::Zero();
  if (s <= 0.0) return path.front();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double seg = (path[i + 1] - path[i]).norm();
    if (s <= seg) return seg > 0.0 ? path[i] + (s / seg) * (path[i + 1] - path[i]) : path[i];
    s -= seg;
  }
  return path.back();
}

double closest_arc_length(const Polyline& path, const Eigen::Vector2d& p) {
  if (path.size() < 2) return 0.0;
  const Closest c = closest(path, p);
  double s = 0.0;
  for (std::size_t i = 0; i < c.segment; ++i) s += (path[i + 1] - path[i]).norm();
  return s + c.t * (path[c.segment + 1] - path[c.segment]).norm();
}

double distance_to(const Polyline& path, const Eigen::Vector2d& p) {
  return path.empty() ? std::numeric_limits<double>::infinity() : closest(path, p).distance;
}

Polyline remaining(const Polyline& path, const Eigen::Vector2d& p) {
  Polyline rest{p};
  if (path.size() < 2) {
    if (path.size() == 1) rest.push_back(path[0]);
    return rest;
  }
  const Closest c = closest(path, p);
  rest.insert(rest.end(), path.begin() + static_cast<std::ptrdiff_t>(c.segment) + 1, path.end());
  return rest;
}

Polyline thinned(const Polyline& path, std::size_t most) {
  if (path.size() <= most) return path;
  if (most < 2) most = 2;
  Polyline out;
  out.reserve(most);
  const double stride = static_cast<double>(path.size() - 1) / static_cast<double>(most - 1);
  for (std::size_t i = 0; i < most; ++i) {
    out.push_back(path[static_cast<std::size_t>(std::lround(stride * static_cast<double>(i)))]);
  }
  return out;
}

}  // namespace csf::planning
