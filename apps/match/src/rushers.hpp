#pragma once
// The "rushers": an opponent team of faster, omnidirectional robots that all chase the ball —
// the kind of team the paper's finals were played against ("against fast playing teams the CS
// Freiburg players are often outperformed in the race for the ball", V-B). A scripted
// controller with perfect knowledge of the simulated world (they do not perceive): each robot
// runs for a spot behind the ball as seen from the goal it attacks (the own goal, −x), drives
// through the ball towards that goal, and kicks when the ball is in its mouth and the goal is
// ahead. They avoid each other only by Box2D's contacts.
#include <vector>

#include <csf/model/motion.hpp>
#include <csf/sim/world.hpp>

namespace csf::match {

struct RusherConfig {
  double speed = 1.5;         // m/s, translational (omnidirectional)
  double behind_ball = 0.35;  // m, the approach spot behind the ball
  double gain = 2.5;          // 1/s, position error to speed
  double turn_gain = 3.0;     // 1/s, heading error to ω
  double kick_angle = 0.35;   // rad, the goal within this of the heading: kick
};

/// The commands of the rushers (robot indices of the world) for this cycle.
std::vector<model::MotionCommand> rusher_commands(const sim::World& world,
                                                  const std::vector<int>& robots,
                                                  const RusherConfig& config);

}  // namespace csf::match
