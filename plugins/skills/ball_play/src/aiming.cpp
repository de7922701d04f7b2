// Aiming a kick (csf/skills/ball_play/aiming.hpp).
#include "csf/skills/ball_play/aiming.hpp"

#include <cmath>

#include "csf/skills/ball_play/steering.hpp"

namespace csf::skills::ball_play {

Aim aim_at(const model::Pose2D& self, const Eigen::Vector2d& point, const AimConfig& config,
           const model::MotionCommand& last) {
  Aim aim;
  aim.error = model::normalize_angle(bearing(self.position(), point) - self.theta);
  aim.aligned =
      std::abs(aim.error) <= config.tolerance && std::abs(last.omega) <= config.settle_omega;
  aim.command = hold_still();
  // Aligned: stop turning, so the kick leaves along the heading; otherwise turn on the spot.
  if (!aim.aligned) aim.command.omega = turn_rate(aim.error, config.max_omega, config.gain);
  return aim;
}

model::MotionCommand kick_when_aligned(const Aim& aim, bool ball_held, model::Kick strength) {
  model::MotionCommand command = aim.command;
  if (aim.aligned && ball_held) command.kick = strength;
  return command;
}

model::MotionCommand hold_still() {
  model::MotionCommand command;
  command.flippers = model::Flippers::closed;
  return command;
}

}  // namespace csf::skills::ball_play
