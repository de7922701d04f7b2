// Eq. 16 and its fuzzy functions (csf/strategy/utility.hpp).
#include "csf/strategy/utility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <csf/error.hpp>
#include <csf/fields/geometry_sight.hpp>

namespace csf::strategy {

namespace {

double wrapped_abs(double angle) {
  return std::abs(std::remainder(angle, 2.0 * std::numbers::pi));
}

void require(bool ok, const std::string& message) {
  if (!ok) throw Error(ErrorCode::parameter_range, message);
}

}  // namespace

double Ramp::operator()(double x) const {
  if (full == zero) return x <= full ? 1.0 : 0.0;
  const double t = (x - zero) / (full - zero);  // 0 at zero, 1 at full
  return std::clamp(t, 0.0, 1.0);
}

void UtilityConfig::validate() const {
  for (const auto& [name, w] : {std::pair{"w_d", w_d}, std::pair{"w_tr", w_tr},
                                std::pair{"w_o", w_o}, std::pair{"w_tp", w_tp}}) {
    require(w >= 0.0 && w <= 1.0, std::string(name) + " must be in [0, 1]");
  }
  require(std::abs(w_d + w_tr + w_o + w_tp - 1.0) < 1e-9,
          "w_d must make the weights sum to 1 (w_d + w_tr + w_o + w_tp = " +
              std::to_string(w_d + w_tr + w_o + w_tp) + ")");
  require(importance_active > 0.0 && importance_active <= 1.0,
          "importance_active must be in (0, 1]");
  require(importance_strategic > 0.0 && importance_strategic < importance_active,
          "importance_strategic must be positive and below importance_active");
  require(importance_support > 0.0 && importance_support < importance_strategic,
          "importance_support must be positive and below importance_strategic");
  require(at_target >= 0.0, "at_target must not be negative");
}

double UtilityConfig::importance(model::Role role) const {
  switch (role) {
    case model::Role::active:
      return importance_active;
    case model::Role::strategic:
      return importance_strategic;
    case model::Role::support:
      return importance_support;
    default:
      return 0.0;
  }
}

UtilityTerms utility_terms(const model::Pose2D& robot, const model::Pose2D& target,
                           std::span<const Eigen::Vector2d> objects, double at_target) {
  const Eigen::Vector2d r(robot.x, robot.y), p(target.x, target.y);
  const Eigen::Vector2d d = p - r;
  UtilityTerms t;
  t.u_d = d.norm();
  // The direction of travel; at the target the robot's own heading stands in for it.
  const bool there = t.u_d <= at_target;
  const double travel = there ? robot.theta : std::atan2(d.y(), d.x());
  t.u_tr = there ? 0.0 : wrapped_abs(travel - robot.theta);
  t.u_tp = wrapped_abs(travel - target.theta);
  t.u_o = std::numeric_limits<double>::infinity();
  for (const auto& o : fields::objects_between(r, p, objects)) {
    t.u_o = std::min(t.u_o, std::abs(o.lateral));
  }
  return t;
}

double pose_utility(const UtilityTerms& t, const UtilityConfig& c) {
  return c.w_d * c.distance(t.u_d) + c.w_tr * c.turn_to_target(t.u_tr) +
         c.w_o * c.clearance(t.u_o) + c.w_tp * c.turn_at_target(t.u_tp);
}

double role_utility(model::Role role, const UtilityTerms& terms, const UtilityConfig& config) {
  return config.importance(role) * pose_utility(terms, config);
}

}  // namespace csf::strategy
