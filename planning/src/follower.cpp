#include "csf/planning/follower.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace csf::planning {
namespace {

double ramp(double current, double target, double max_change) {
  return current + std::clamp(target - current, -max_change, max_change);
}

}  // namespace

PathFollower::PathFollower(FollowerConfig config) : config_(config) {
  const DriveLimits& l = config_.limits;
  if (l.max_speed <= 0 || l.max_omega <= 0 || l.max_acceleration <= 0 ||
      l.max_angular_acceleration <= 0 || config_.period_s <= 0 || config_.lookahead <= 0 ||
      config_.goal_tolerance <= 0 || config_.turn_gain <= 0)
    throw std::invalid_argument(
        "csf::planning::FollowerConfig: limits, period, lookahead, "
        "goal_tolerance and turn_gain must be positive");
}

csf::model::MotionCommand PathFollower::step(const csf::model::Pose2D& pose, const Polyline& path,
                                             double speed_scale) {
  const DriveLimits& lim = config_.limits;
  double v = 0.0, omega = 0.0;  // what the robot should do, before the acceleration ramps
  arrived_ = false;
  if (!path.empty()) {
    const Eigen::Vector2d p = pose.position();
    const double to_goal = (path.back() - p).norm();
    arrived_ = to_goal <= config_.goal_tolerance;
    if (!arrived_) {
      const double s = closest_arc_length(path, p) + config_.lookahead;
      const Eigen::Vector2d aim = to_goal < config_.lookahead ? path.back() : point_at(path, s);
      const Eigen::Vector2d local = pose.to_local(aim);
      const double alpha = std::atan2(local.y(), local.x());
      if (std::abs(alpha) > config_.turn_in_place_angle) {
        omega = std::clamp(config_.turn_gain * alpha, -lim.max_omega, lim.max_omega);
      } else {
        // Brake so the robot can stop at the end, and never overshoot it within one period.
        const double brake = std::sqrt(2.0 * lim.max_acceleration * to_goal);
        v = std::min({lim.max_speed * std::clamp(speed_scale, 0.0, 1.0), brake,
                      to_goal / config_.period_s}) *
            std::cos(alpha);
        // Pure pursuit: the arc through the aim point has curvature 2 sin α / distance.
        const double curvature = 2.0 * std::sin(alpha) / std::max(local.norm(), 1e-6);
        omega = curvature * v;
        if (std::abs(omega) > lim.max_omega) {  // keep the arc, slow down
          v *= lim.max_omega / std::abs(omega);
          omega = std::copysign(lim.max_omega, omega);
        }
      }
    }
  }
  last_.v = std::clamp(ramp(last_.v, v, lim.max_acceleration * config_.period_s), -lim.max_speed,
                       lim.max_speed);
  last_.omega =
      std::clamp(ramp(last_.omega, omega, lim.max_angular_acceleration * config_.period_s),
                 -lim.max_omega, lim.max_omega);
  last_.vy = 0.0;
  return last_;
}

}  // namespace csf::planning
