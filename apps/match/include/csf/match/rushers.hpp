#pragma once
// The "rushers": an opponent team of faster, omnidirectional robots that all chase the ball —
// the kind of team the paper's finals were played against ("against fast playing teams the CS
// Freiburg players are often outperformed in the race for the ball", V-B). A scripted
// controller: each robot runs for a spot behind the ball as seen from the goal it attacks (the
// own goal, −x), drives through the ball towards that goal, and kicks when the ball is in its
// mouth and the goal is ahead. They avoid each other only by Box2D's contacts.
//
// What they know of the ball (RusherPerception):
//  * camera (default): as a real team of the time — each robot's camera (the ball sensor of the
//    SensorSuite given: field of view, range, occlusion by robots, noise, misses; the match
//    gives them a suite of their own, 90° or 360°) and a team ball shared at once: the
//    sightings of this cycle, weighted by their range variance, else the last one for
//    `ball_memory_s`, else they search: turn on the spot, and after a whole turn drive to the
//    centre spot, still turning. Far from the ball a rusher faces it (its camera looks ahead);
//    near it, it faces the goal it attacks, to kick. Their own poses and whether the ball is in
//    a mouth (a light barrier between the flippers) are exact.
//  * omniscient: the true ball, every cycle, whatever is in view; they always face the goal.
//
// They do not charge opposing robots (RusherConfig::charge, keep_clear): by their own drive
// they stop short of touching one, as a team under the rules must.
//
// They keep the 10-second rule as every team must (paper, footnote 5): a rusher that has been
// in a penalty area for `area_limit_s` runs out of it and stays out for `area_rest_s`, waiting
// at the area's edge if the ball is inside. Without this they camped in the CS Freiburg
// penalty area for minutes (243 violations in 10 full matches), which a referee would not allow.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <csf/model/motion.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

namespace csf::match {

enum class RusherPerception { camera, omniscient };

struct RusherConfig {
  RusherPerception perception = RusherPerception::camera;
  double speed = 1.5;         // m/s, translational (omnidirectional)
  double behind_ball = 0.35;  // m, the approach spot behind the ball
  double gain = 2.5;          // 1/s, position error to speed
  double turn_gain = 3.0;     // 1/s, heading error to ω
  double kick_angle = 0.35;   // rad, the goal within this of the heading: kick
  // The 10-second rule: leave a penalty area after this long in it (s, < the referee's 10 s;
  // from deep in the area leaving takes 1.5 s), then keep out of it this long (s).
  double area_limit_s = 7.0;
  double area_rest_s = 3.0;
  // Camera perception only:
  double ball_memory_s = 2.0;     // s: a ball nobody has seen for longer is searched for
  double face_ball_beyond = 1.0;  // m: farther from the ball, a rusher faces it
  double search_omega = 2.0;      // rad/s, > 0: the turn while searching
  // Pushing an opponent is a foul in football (FIFA Law 12, which the league's rules adapt) and
  // in every robot league ("substantial contact"); a referee would not let a team drive through
  // its opponents. So a rusher's own drive takes it no closer to an opposing robot than their
  // circumcircles touching plus keep_clear: the part of its velocity towards that robot is
  // capped at gain × (distance − that stand-off), none once there. It still plays a ball lying
  // at an opponent's front (it reaches the ball, not the body), is still pushed by its own
  // teammates (they do not avoid each other), and still bumps into robots the circles miss.
  // charge = true: the rushers before this rule, which drove through everything in their way
  // (40 full matches, seeds 1-40, 1000 planner iterations: 394:384 and 78 10-second
  // violations by CS Freiburg, most of them robots pushed into their own penalty area; with
  // keep_clear 0.05 m: 393:283 and 15).
  bool charge = false;
  double keep_clear = 0.05;  // m, >= 0
};

/// The rushers' controller. Stateful: it remembers how long each rusher has been in a
/// penalty area.
class Rushers {
 public:
  /// `robots`: the rushers' robot indices in the world. `cameras`: the sensors their cameras
  /// read, needed (and kept by reference) with RusherPerception::camera; throws
  /// Error(config_invalid) without them.
  Rushers(std::vector<int> robots, RusherConfig config, sim::SensorSuite* cameras = nullptr);

  /// The commands of the rushers for this cycle, in the order of `robots`.
  std::vector<model::MotionCommand> commands(const sim::World& world);

  /// The ball as the team knows it after the last commands(): nullopt while searching.
  const std::optional<Eigen::Vector2d>& known_ball() const { return known_ball_; }

  const std::vector<int>& robots() const { return robots_; }
  const RusherConfig& config() const { return config_; }

 private:
  struct AreaClock {
    double entered_s = -1.0;     // World::time() the rusher entered a penalty area; < 0: outside
    double rest_until_s = -1.0;  // keeps out of the penalty areas until then
  };
  // `v` (world frame) with no part towards an opposing robot closer than keep_clear allows.
  Eigen::Vector2d keep_clear_of_opponents(const sim::World& world, int robot,
                                          Eigen::Vector2d v) const;
  // The team ball of this cycle (camera: this cycle's sightings or the remembered one).
  std::optional<Eigen::Vector2d> perceive(const sim::World& world);

  std::vector<int> robots_;
  RusherConfig config_;
  sim::SensorSuite* cameras_;
  std::vector<AreaClock> clocks_;
  std::optional<Eigen::Vector2d> known_ball_;
  Eigen::Vector2d last_sighting_ = Eigen::Vector2d::Zero();
  double last_sighting_s_ = -1e9;           // World::time() of the last cycle with a sighting
  std::optional<double> search_started_s_;  // World::time() the search began; unset: a ball
};

}  // namespace csf::match
