// The goalkeeper's line-keeping controller (csf/goalkeeper/line_keeper.hpp).
#include "csf/goalkeeper/line_keeper.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <csf/error.hpp>

namespace csf::goalkeeper {

namespace {

double ramp(double current, double wanted, double max_change) {
  return current + std::clamp(wanted - current, -max_change, max_change);
}

double sign(double x) {
  return x < 0.0 ? -1.0 : 1.0;
}

// The speed at which to approach a point `distance` away: v(d) = √(2·b·d + (b/k)²) − b/k. Far
// off it is the braking curve √(2·b·d), close by the linear k·d, and along the whole curve the
// deceleration it asks for, v·dv/dd = b·v / (v + b/k), stays below b — so the keeper stops at the
// target without overshooting, unlike min(k·d, √(2·b·d)), which near its kink asks for 2·b.
double approach_speed(double distance, double max_speed, double braking, double gain) {
  const double knee = braking / gain;
  return std::min(max_speed, std::sqrt(2.0 * braking * distance + knee * knee) - knee);
}

bool finite(const model::Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

}  // namespace

void LineKeeperConfig::validate() const {
  auto refuse = [](const std::string& what) {
    throw Error(ErrorCode::parameter_range, "csf::goalkeeper::LineKeeperConfig: " + what);
  };
  const KeeperLimits& l = limits;
  if (!(l.max_speed > 0 && l.max_acceleration > 0 && l.max_omega > 0 &&
        l.max_angular_acceleration > 0)) {
    refuse("speed, acceleration and turn-rate limits must be positive");
  }
  if (!(speed_gain > 0 && turn_gain > 0 && lateral_gain >= 0 && braking_share > 0 &&
        braking_share <= 1)) {
    refuse("gains must be positive and the braking share in (0, 1]");
  }
  // Driving needs |sin θ| well above 0: θ stays within both angles of the line heading.
  if (!(max_lateral_angle >= 0 && drive_angle > 0 &&
        max_lateral_angle + drive_angle <= std::numbers::pi / 3)) {
    refuse("max_lateral_angle and drive_angle must be non-negative and sum to at most pi/3");
  }
  if (!(arrive_tolerance > 0 && leave_tolerance > arrive_tolerance && heading_tolerance > 0 &&
        settled_speed > 0 && settled_turn_rate > 0 && recover_exit > 0 &&
        recover_enter > recover_exit && y_limit >= 0)) {
    refuse("tolerances must be positive and each 'enter' threshold above its 'exit' one");
  }
  if (!std::isfinite(line_x) || !std::isfinite(line_heading)) refuse("line must be finite");
}

LineKeeper::LineKeeper(LineKeeperConfig config) : config_(config) {
  config_.validate();
}

void LineKeeper::reset(const model::MotionCommand& current) {
  last_ = {};
  if (std::isfinite(current.v) && std::isfinite(current.omega)) {
    last_.v = current.v;
    last_.omega = current.omega;
  }
  arrived_ = at_target_ = recovering_ = false;
}

model::MotionCommand LineKeeper::brake(double dt) {
  at_target_ = false;
  return command({}, dt);
}

model::MotionCommand LineKeeper::step(const model::Pose2D& pose, const KeeperTarget& target,
                                      double dt) {
  if (!finite(pose) || !std::isfinite(target.y) ||
      (target.heading && !std::isfinite(*target.heading))) {
    return brake(dt);
  }
  const double y = std::clamp(target.y, -config_.y_limit, config_.y_limit);
  const double off_line = std::abs(pose.x - config_.line_x);
  if (off_line > config_.recover_enter) recovering_ = true;
  if (off_line < config_.recover_exit) recovering_ = false;
  if (recovering_) {
    arrived_ = at_target_ = false;
    return command(back_to_line(pose, y), dt);
  }
  const model::MotionCommand c = command(along_line(pose, y, target.heading), dt);
  at_target_ = at_target_ && std::abs(c.v) < config_.settled_speed &&
               std::abs(c.omega) < config_.settled_turn_rate;
  return c;
}

LineKeeper::Wish LineKeeper::along_line(const model::Pose2D& pose, double y,
                                        const std::optional<double>& heading) {
  const double to_go = y - pose.y;
  if (std::abs(to_go) < config_.arrive_tolerance) arrived_ = true;
  if (std::abs(to_go) > config_.leave_tolerance) arrived_ = false;
  // On the way, the line heading tilted by α to steer back onto the line. With the heading
  // ±π/2 + α and v = along / sin θ, x changes at v·cos θ ≈ −along·sin α: α with the sign of
  // (x − line_x)·along brings it back, whichever way the robot faces along the line.
  const double off = pose.x - config_.line_x;
  const double tilt = std::clamp(std::atan(config_.lateral_gain * off), -config_.max_lateral_angle,
                                 config_.max_lateral_angle) *
                      sign(to_go);
  const double travel_heading = model::normalize_angle(config_.line_heading + tilt);
  const double wanted_heading = arrived_ ? heading.value_or(config_.line_heading) : travel_heading;
  Wish wish;
  wish.omega = turn_towards(wanted_heading, pose.theta);
  // Drive only while roughly along the travel heading, and the slower the farther off it, so
  // that turning back to the line (from a sweep, the corner, the kick-off pose) hardly moves the
  // keeper off it. Along y the robot moves at v·sin θ, so v = (wanted speed along y) / sin θ;
  // within drive_angle + max_lateral_angle (≤ 60°) of the line heading, |sin θ| ≥ 0.5.
  const double misalignment = std::abs(model::normalize_angle(pose.theta - travel_heading));
  if (misalignment < config_.drive_angle) {
    const double along = sign(to_go) * speed_for(std::abs(to_go));
    wish.v = along / std::sin(pose.theta) * (1.0 - misalignment / config_.drive_angle);
  }
  // Stricter than `arrived_`: that keeps the tactic's heading over small moves, this says the
  // keeper stands at the target now.
  at_target_ =
      arrived_ && std::abs(to_go) < config_.arrive_tolerance &&
      std::abs(model::normalize_angle(wanted_heading - pose.theta)) < config_.heading_tolerance;
  return wish;
}

LineKeeper::Wish LineKeeper::back_to_line(const model::Pose2D& pose, double y) const {
  const double dx = config_.line_x - pose.x, dy = y - pose.y;
  const double bearing = std::atan2(dy, dx);
  const double forwards = model::normalize_angle(bearing - pose.theta);
  const double backwards = model::normalize_angle(bearing + std::numbers::pi - pose.theta);
  const bool ahead = std::abs(forwards) <= std::abs(backwards);
  const double error = ahead ? forwards : backwards;
  Wish wish;
  wish.omega = turn_towards(pose.theta + error, pose.theta);
  if (std::abs(error) < config_.drive_angle) {
    wish.v = (ahead ? 1.0 : -1.0) * speed_for(std::hypot(dx, dy)) * std::cos(error);
  }
  return wish;
}

double LineKeeper::speed_for(double distance) const {
  const KeeperLimits& l = config_.limits;
  return approach_speed(distance, l.max_speed, config_.braking_share * l.max_acceleration,
                        config_.speed_gain);
}

double LineKeeper::turn_towards(double heading, double current) const {
  const KeeperLimits& l = config_.limits;
  const double error = model::normalize_angle(heading - current);
  return sign(error) * approach_speed(std::abs(error), l.max_omega,
                                      config_.braking_share * l.max_angular_acceleration,
                                      config_.turn_gain);
}

model::MotionCommand LineKeeper::command(const Wish& wish, double dt) {
  const KeeperLimits& l = config_.limits;
  const double step = std::isfinite(dt) && dt > 0.0 ? dt : 0.0;
  last_.v = std::clamp(ramp(last_.v, wish.v, l.max_acceleration * step), -l.max_speed, l.max_speed);
  last_.omega = std::clamp(ramp(last_.omega, wish.omega, l.max_angular_acceleration * step),
                           -l.max_omega, l.max_omega);
  last_.vy = 0.0;  // a differential drive
  return last_;
}

}  // namespace csf::goalkeeper
