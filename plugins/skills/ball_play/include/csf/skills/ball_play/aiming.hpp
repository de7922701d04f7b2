#pragma once
// Aiming a kick with the ball held: the kicking plate sends the ball along the robot's heading,
// so a kick at a point needs the heading from the body centre through that point (the held ball
// lies on that ray, so it goes there too). The robot turns on the spot with a bounded turn rate
// and kicks only once it is aligned, has stopped turning and the ball is in the mouth.
#include <Eigen/Core>

#include <csf/model/motion.hpp>

#include "csf/skills/ball_play/situation.hpp"

namespace csf::skills::ball_play {

struct AimConfig {
  double max_omega = 1.5;   // rad/s while turning with the ball
  double tolerance = 0.05;  // rad: aligned when the heading is this close
  // A kick while still turning fast sends the ball off sideways (ω · ball_rest_x); the last
  // turn rate must have come down to this.
  double settle_omega = 0.4;  // rad/s
  double gain = 3.0;          // 1/s: the turn rate per radian of heading error
};

struct Aim {
  model::MotionCommand command;  // turn on the spot, flippers closed, no kick
  double error = 0.0;            // rad, the heading error to the point
  bool aligned = false;          // within tolerance and no longer turning fast
};

/// Turn the robot at `self` so that its heading points at `point`. `last` is the previous
/// cycle's command (its turn rate tells whether the robot has settled).
Aim aim_at(const model::Pose2D& self, const Eigen::Vector2d& point, const AimConfig& config,
           const model::MotionCommand& last);

/// `aim` with the kick added if it is aligned and the ball is held; otherwise it stays a turn.
model::MotionCommand kick_when_aligned(const Aim& aim, bool ball_held, model::Kick strength);

/// Stand still with the flippers closed: what a ball skill does when it cannot act this cycle
/// (no ball known, nowhere to kick). Closing the flippers never loses a ball.
model::MotionCommand hold_still();

}  // namespace csf::skills::ball_play
