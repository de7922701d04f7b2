#pragma once
// A scripted ball for closed-loop tests of the skills with the ball (no simulator): held in the
// mouth while the flippers are closed, kicked along the heading at the simulator's kick speeds
// when the plate fires with the ball in the mouth, released when the flippers open, rolling
// straight with the simulator's deceleration otherwise, and hit forwards by a robot's front
// that runs into it (bump shots). Walls are not modelled: tests trace rebounds with
// csf::fields::trace_shot. Every kick is recorded for the assertions.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include <csf/model/geometry.hpp>
#include <csf/model/motion.hpp>
#include <csf/skills/body.hpp>

namespace csf::skills::ball_play::test {

struct KickEvent {
  int cycle = 0;
  model::Pose2D robot;                                 // the robot when the plate fired
  Eigen::Vector2d from = Eigen::Vector2d::Zero();      // the ball then
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // the ball right after
  model::Kick strength = model::Kick::none;
  double omega = 0.0;  // rad/s, the robot's turn rate then
};

class ScriptedBall {
 public:
  static constexpr double kNormalKick = 2.0;       // m/s (csf::sim::KickerConfig)
  static constexpr double kStrongKick = 4.0;       // m/s
  static constexpr double kDeceleration = 0.4;     // m/s² (csf::sim::BallConfig)
  static constexpr double kBumpRestitution = 0.3;  // ball against the plate (RobotConfig)

  explicit ScriptedBall(Eigen::Vector2d position, bool held = false)
      : position_(std::move(position)), held_(held) {}
  /// A ball resting against the plate of a robot at `robot`, held.
  static ScriptedBall held_by(const model::Pose2D& robot, const Body& body = {}) {
    return ScriptedBall(rest_point(robot, body), true);
  }
  static Eigen::Vector2d rest_point(const model::Pose2D& robot, const Body& body = {}) {
    return (robot * model::Pose2D{body.ball_rest_x(), 0.0, 0.0}).position();
  }

  /// One control period in which the robot went from `before` to `after` executing `command`.
  void step(const model::Pose2D& before, const model::Pose2D& after,
            const model::MotionCommand& command, double dt, int cycle) {
    const Eigen::Vector2d heading{std::cos(before.theta), std::sin(before.theta)};
    if (command.kick != model::Kick::none && ball_in_mouth(body_, before, position_)) {
      // The plate fires: the ball leaves along the heading, plus the robot's own motion at the
      // ball (forwards v, sideways ω · distance ahead).
      const double speed = command.kick == model::Kick::strong ? kStrongKick : kNormalKick;
      const Eigen::Vector2d left{-heading.y(), heading.x()};
      const double ahead = before.to_local(position_).x();
      velocity_ = (speed + command.v) * heading + command.omega * ahead * left;
      held_ = false;
      kicks_.push_back({cycle, before, position_, velocity_, command.kick, command.omega});
    } else if (command.flippers == model::Flippers::open) {
      if (held_) velocity_ = command.v * heading;  // released: it keeps rolling as it was
      held_ = false;
    } else if (!held_ && ball_in_mouth(body_, before, position_)) {
      held_ = true;  // closed flippers around a ball in the mouth hold it
    }
    if (held_) {
      position_ = rest_point(after, body_);
      velocity_ = Eigen::Vector2d::Zero();
      return;
    }
    roll(dt);
    bump(after, command);
  }

  const Eigen::Vector2d& position() const { return position_; }
  const Eigen::Vector2d& velocity() const { return velocity_; }
  bool held() const { return held_; }
  const std::vector<KickEvent>& kicks() const { return kicks_; }

 private:
  void roll(double dt) {
    const double speed = velocity_.norm();
    if (speed <= 0.0) return;
    const double slower = std::max(0.0, speed - kDeceleration * dt);
    position_ += (speed + slower) / 2 * dt * velocity_ / speed;
    velocity_ *= slower / speed;
  }
  // The robot's front ran into the ball: the ball is pushed out in front of the plate and
  // bounces off it forwards.
  void bump(const model::Pose2D& robot, const model::MotionCommand& command) {
    const Eigen::Vector2d local = robot.to_local(position_);
    const double front = body_.ball_rest_x();
    if (local.x() < 0.0 || local.x() >= front || std::abs(local.y()) > body_.width / 2) return;
    const Eigen::Vector2d heading{std::cos(robot.theta), std::sin(robot.theta)};
    position_ = (robot * model::Pose2D{front, local.y(), 0.0}).position();
    const double closing = command.v - velocity_.dot(heading);
    if (closing > 0.0) velocity_ += (1.0 + kBumpRestitution) * closing * heading;
  }

  Body body_;
  Eigen::Vector2d position_;
  Eigen::Vector2d velocity_ = Eigen::Vector2d::Zero();
  bool held_ = false;
  std::vector<KickEvent> kicks_;
};

}  // namespace csf::skills::ball_play::test
