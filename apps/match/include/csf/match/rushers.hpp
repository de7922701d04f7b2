#pragma once
// The "rushers": an opponent team of faster, omnidirectional robots that all chase the ball —
// the kind of team the paper's finals were played against ("against fast playing teams the CS
// Freiburg players are often outperformed in the race for the ball", V-B). A scripted
// controller with perfect knowledge of the simulated world (they do not perceive): each robot
// runs for a spot behind the ball as seen from the goal it attacks (the own goal, −x), drives
// through the ball towards that goal, and kicks when the ball is in its mouth and the goal is
// ahead. They avoid each other only by Box2D's contacts.
//
// They keep the 10-second rule as every team must (paper, footnote 5): a rusher that has been
// in a penalty area for `area_limit_s` runs out of it and stays out for `area_rest_s`, waiting
// at the area's edge if the ball is inside. Without this they camped in the CS Freiburg
// penalty area for minutes (243 violations in 10 full matches), which a referee would not allow.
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
  // The 10-second rule: leave a penalty area after this long in it (s, < the referee's 10 s;
  // from deep in the area leaving takes 1.5 s), then keep out of it this long (s).
  double area_limit_s = 7.0;
  double area_rest_s = 3.0;
};

/// The rushers' controller. Stateful: it remembers how long each rusher has been in a
/// penalty area.
class Rushers {
 public:
  /// `robots`: the rushers' robot indices in the world.
  Rushers(std::vector<int> robots, RusherConfig config);

  /// The commands of the rushers for this cycle, in the order of `robots`.
  std::vector<model::MotionCommand> commands(const sim::World& world);

  const std::vector<int>& robots() const { return robots_; }
  const RusherConfig& config() const { return config_; }

 private:
  struct AreaClock {
    double entered_s = -1.0;     // World::time() the rusher entered a penalty area; < 0: outside
    double rest_until_s = -1.0;  // keeps out of the penalty areas until then
  };
  std::vector<int> robots_;
  RusherConfig config_;
  std::vector<AreaClock> clocks_;
};

}  // namespace csf::match
