// Number checks of the configuration (placement is checked against the built world, in
// world_build.cpp). The limits are the ones the physics needs to stay meaningful, and the rules.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include <csf/error.hpp>

#include "checks.hpp"

namespace csf::sim {
namespace {

constexpr std::string_view kPositive = "must be a positive finite number";

bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}
bool non_negative(double v) {
  return std::isfinite(v) && v >= 0.0;
}

void check_surface(const Surface& s, std::string_view who, const std::string& key) {
  check(non_negative(s.restitution) && s.restitution <= 1.0, who, key + ".restitution",
        s.restitution, "must lie in [0, 1]");
  check(non_negative(s.friction), who, key + ".friction", s.friction,
        "must be a non-negative finite number");
}

}  // namespace

void check(bool ok, std::string_view who, std::string_view key, double value,
           std::string_view rule) {
  if (!ok)
    throw Error(ErrorCode::config_invalid, fmt::format("{}{} = {} {}", who, key, value, rule));
}

void validate_world(const WorldConfig& c) {
  c.field.validate();
  // Above 50 ms a kicked ball moves further than its own diameter per step.
  check(positive(c.physics_step_s) && c.physics_step_s <= 0.05, "", "physics_step_s",
        c.physics_step_s, "must lie in (0, 0.05] s");
  check(positive(c.control_period_s), "", "control_period_s", c.control_period_s, kPositive);
  const double ratio = c.control_period_s / c.physics_step_s;
  check(std::abs(ratio - std::round(ratio)) < 1e-9 * ratio && ratio >= 1.0, "", "control_period_s",
        c.control_period_s,
        fmt::format("must be a whole number of physics steps of {} s", c.physics_step_s));
  check(c.velocity_iterations >= 1 && c.velocity_iterations <= 100, "", "velocity_iterations",
        c.velocity_iterations, "must lie in [1, 100]");
  check(c.position_iterations >= 1 && c.position_iterations <= 100, "", "position_iterations",
        c.position_iterations, "must lie in [1, 100]");
  check(positive(c.ball.radius) && c.ball.radius <= 0.5, "", "ball.radius", c.ball.radius,
        "must lie in (0, 0.5] m");
  check(positive(c.ball.mass), "", "ball.mass", c.ball.mass, kPositive);
  check(non_negative(c.ball.deceleration), "", "ball.deceleration", c.ball.deceleration,
        "must be a non-negative finite number (m/s²)");
  check_surface(c.walls, "", "walls");
  check(non_negative(c.restitution_threshold), "", "restitution_threshold", c.restitution_threshold,
        "must be a non-negative finite number (m/s)");
  check(non_negative(c.robot_friction), "", "robot_friction", c.robot_friction,
        "must be a non-negative finite number");
  check(std::isfinite(c.ball_velocity.x()), "", "ball_velocity.x", c.ball_velocity.x(),
        "must be finite");
  check(std::isfinite(c.ball_velocity.y()), "", "ball_velocity.y", c.ball_velocity.y(),
        "must be finite");
}

void validate_robot(const RobotConfig& r, const BallConfig& ball, const std::string& who) {
  check(std::isfinite(r.pose.x), who, "pose.x", r.pose.x, "must be finite");
  check(std::isfinite(r.pose.y), who, "pose.y", r.pose.y, "must be finite");
  check(std::isfinite(r.pose.theta), who, "pose.theta", r.pose.theta, "must be finite");
  check(positive(r.length), who, "length", r.length, kPositive);
  check(positive(r.width), who, "width", r.width, kPositive);
  const FlipperConfig& f = r.flippers;
  check(positive(f.thickness), who, "flippers.thickness", f.thickness, kPositive);
  check(positive(f.length), who, "flippers.length", f.length, kPositive);
  // The league's footprint limit (paper section I: 2000 cm² per robot), lowered flippers included.
  const double footprint = r.length * r.width + 2.0 * f.length * f.thickness;
  check(footprint <= 0.2 + 1e-12, who, "footprint (body and lowered flippers, m²)", footprint,
        "exceeds the rules' 2000 cm² (0.2 m²)");
  check(positive(r.mass), who, "mass", r.mass, kPositive);
  check(positive(r.limits.max_speed), who, "limits.max_speed", r.limits.max_speed, kPositive);
  check(positive(r.limits.max_omega), who, "limits.max_omega", r.limits.max_omega, kPositive);
  check(positive(r.limits.max_acceleration), who, "limits.max_acceleration",
        r.limits.max_acceleration, kPositive);
  check(positive(r.limits.max_angular_acceleration), who, "limits.max_angular_acceleration",
        r.limits.max_angular_acceleration, kPositive);
  check(non_negative(r.kicker.normal_speed), who, "kicker.normal_speed", r.kicker.normal_speed,
        "must be a non-negative finite number (m/s)");
  check(non_negative(r.kicker.strong_speed), who, "kicker.strong_speed", r.kicker.strong_speed,
        "must be a non-negative finite number (m/s)");
  check(non_negative(r.kicker.reload_s), who, "kicker.reload_s", r.kicker.reload_s,
        "must be a non-negative finite number (s)");
  check(std::isfinite(f.mouth_width) && f.mouth_width > 2.0 * ball.radius, who,
        "flippers.mouth_width", f.mouth_width,
        fmt::format("must exceed the ball diameter {} m", 2.0 * ball.radius));
  check(f.mouth_width + 2.0 * f.thickness <= r.width, who, "flippers.mouth_width", f.mouth_width,
        fmt::format("with both flippers must fit the robot width {} m", r.width));
  check(std::isfinite(f.capture_depth) && f.capture_depth > ball.radius, who,
        "flippers.capture_depth", f.capture_depth,
        fmt::format("must exceed the ball radius {} m", ball.radius));
  check(non_negative(f.capture_max_speed), who, "flippers.capture_max_speed", f.capture_max_speed,
        "must be a non-negative finite number (m/s)");
  check_surface(r.ball_contact, who, "ball_contact");
}

}  // namespace csf::sim
