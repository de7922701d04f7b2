#pragma once
// Poses and velocities on the field. Global frame: origin at the centre spot, x towards the
// opponent goal, y to the left, θ counter-clockwise from +x in radians; lengths in metres.
#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "csf/representation.hpp"

namespace csf::model {

struct Pose2D {
  double x = 0.0;      // m
  double y = 0.0;      // m
  double theta = 0.0;  // rad, normalised to (-π, π]

  Eigen::Vector2d position() const { return {x, y}; }
  /// This pose composed with a displacement given in this pose's frame.
  Pose2D operator*(const Pose2D& local) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * local.x - s * local.y, y + s * local.x + c * local.y, theta + local.theta};
  }
  /// A global point expressed in this pose's frame.
  Eigen::Vector2d to_local(const Eigen::Vector2d& global) const {
    const double c = std::cos(theta), s = std::sin(theta);
    const Eigen::Vector2d d = global - position();
    return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
  }
};

/// Velocity of a robot: translational along its heading (differential drive uses vx only), and
/// rotational. Omnidirectional robots also use vy.
struct Velocity2D {
  double vx = 0.0;     // m/s, along the heading
  double vy = 0.0;     // m/s, to the left
  double omega = 0.0;  // rad/s
};

/// Wraps an angle to (-π, π].
inline double normalize_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

}  // namespace csf::model

CSF_REPRESENTATION(csf::model::Pose2D, "csf.model.Pose2D");
CSF_REPRESENTATION(csf::model::Velocity2D, "csf.model.Velocity2D");
