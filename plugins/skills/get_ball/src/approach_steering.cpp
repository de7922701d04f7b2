// GetBall's steering law (approach_steering.hpp).
#include "approach_steering.hpp"

#include <algorithm>
#include <cmath>

namespace csf::skills::get_ball {

namespace {

constexpr double kSlowDistance = 0.6;     // m before the ball rests at the plate: slow down below
constexpr double kSlowestShare = 0.25;    // of approach_speed, right at the ball
constexpr double kTurnInPlace = 0.8;      // rad, a larger heading error turns on the spot
constexpr double kBackOffSpeed = 0.15;    // m/s
constexpr double kSweepGap = 0.02;        // m, beyond the turning body's reach
constexpr double kAlignedShare = 0.8;     // of the mouth's half width: the ball goes in
constexpr double kBrakeClearance = 0.05;  // m, a robot this close ahead stops the approach
constexpr double kDeflectionGain = 2.0;   // weight of a robot at contact against the ball's 1

// How far the ball centre is from the body's centre when a turn on the spot may just touch it.
double sweep_reach(const Body& body) {
  return body.radius() + body.ball_radius + kSweepGap;
}

// The aim, field frame: towards the ball, bent around robots near the way to it.
Eigen::Vector2d aim(const SteeringConfig& config, const Eigen::Vector2d& position,
                    const Eigen::Vector2d& ball, const std::vector<Eigen::Vector2d>& robots) {
  const Eigen::Vector2d to_ball = ball - position;
  const double ball_distance = to_ball.norm();
  const Eigen::Vector2d attraction = to_ball / ball_distance;
  Eigen::Vector2d direction = attraction;
  for (const Eigen::Vector2d& robot : robots) {
    const Eigen::Vector2d offset = robot - position;
    const double ahead = offset.dot(attraction);
    // Behind this robot, or beyond the ball (the ball is between): not in the way.
    if (ahead <= 0.0 || ahead > ball_distance) continue;
    const double distance = offset.norm();
    const double clearance = distance - 2 * config.robot_radius;
    if (clearance >= config.avoid_distance) continue;
    const Eigen::Vector2d towards = offset / distance;
    // Around it on the side the ball is on; straight ahead of it, to the left.
    Eigen::Vector2d around = attraction - attraction.dot(towards) * towards;
    if (around.norm() < 1e-6) around = Eigen::Vector2d{-towards.y(), towards.x()};
    around.normalize();
    const double closeness = 1.0 - std::max(0.0, clearance) / config.avoid_distance;
    direction += kDeflectionGain * closeness * closeness * (around - closeness * towards);
  }
  return direction;
}

// Whether a robot is so close in front that driving on would push it.
bool blocked_ahead(const SteeringConfig& config, const model::Pose2D& pose,
                   const std::vector<Eigen::Vector2d>& robots) {
  return std::any_of(robots.begin(), robots.end(), [&](const Eigen::Vector2d& robot) {
    const Eigen::Vector2d local = pose.to_local(robot);
    return local.x() > 0.0 && local.norm() - 2 * config.robot_radius < kBrakeClearance;
  });
}

}  // namespace

model::MotionCommand steer(const SteeringConfig& config, const model::Pose2D& pose,
                           const Eigen::Vector2d& ball,
                           const std::vector<Eigen::Vector2d>& robots) {
  const Body& body = config.body;
  const Eigen::Vector2d local_ball = in_robot_frame(pose, ball);
  model::MotionCommand command;
  const bool aligned = std::abs(local_ball.y()) <= kAlignedShare * body.mouth_half_width();
  if (local_ball.norm() < sweep_reach(body) && !(aligned && local_ball.x() > 0.0)) {
    // Beside or behind the ball, too close to turn: straight away from it along the axis.
    command.v = local_ball.x() >= 0.0 ? -kBackOffSpeed : kBackOffSpeed;
    return command;
  }
  const Eigen::Vector2d direction = aim(config, pose.position(), ball, robots);
  const double error =
      model::normalize_angle(std::atan2(direction.y(), direction.x()) - pose.theta);
  command.omega = std::clamp(config.turn_gain * error, -config.max_omega, config.max_omega);
  if (std::abs(error) > kTurnInPlace || blocked_ahead(config, pose, robots)) return command;
  // Slow down as the ball nears the plate, so it is caught rather than bounced off.
  const double to_plate = std::max(0.0, local_ball.norm() - body.ball_rest_x());
  const double share = std::clamp(to_plate / kSlowDistance, kSlowestShare, 1.0);
  command.v = config.approach_speed * share * std::cos(error);
  return command;
}

}  // namespace csf::skills::get_ball
