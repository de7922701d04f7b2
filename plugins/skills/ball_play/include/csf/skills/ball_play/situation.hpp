#pragma once
// One cycle's view of a player with the ball (or racing for it): its pose, the ball, whether
// the ball is between its flippers, and the other robots as discs for csf::fields' line and
// goal queries. Every skill of plugins/skills/{turn_ball, shoot_goal, ...} reads the world
// model through this, so they agree on what "the ball is held" means.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include <csf/fields/geometry.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/skills/body.hpp>

namespace csf::skills::ball_play {

/// The radius of every other robot's disc (a 0.45 × 0.42 m robot's circle, as the planning
/// scenes use it: csf::skills::SceneOptions).
inline constexpr double kRobotRadius = 0.31;

/// How far the ball estimate may be outside the mouth and still count as held: the estimate is
/// a few centimetres off now and then, and dropping a held ball over that would be worse than
/// trying to kick a ball that is not there (the plate then fires into the air).
inline constexpr double kHoldTolerance = 0.04;  // m

struct Teammate {
  std::uint8_t number = 0;
  fields::Disc disc;
};

struct Situation {
  model::Pose2D self;
  std::uint8_t number = 0;              // own shirt number
  std::optional<Eigen::Vector2d> ball;  // nullopt: the ball is not known
  bool held = false;                    // the ball (estimate) is between the flippers
  std::vector<fields::Disc> opponents;  // radius kRobotRadius
  std::vector<Teammate> teammates;      // without this player

  /// Opponents and teammates together (the obstacles of a shot or of a line to dribble along).
  std::vector<fields::Disc> robots() const;
  /// As robots(), without the teammate with shirt number `skip` (a pass receiver).
  std::vector<fields::Disc> robots_except(std::uint8_t skip) const;
  /// The ball if known, else where a held ball would be (the kick starts there).
  Eigen::Vector2d ball_or_mouth(const Body& body) const;
};

Situation situation_of(const model::WorldModel& world, const Body& body = {});

/// The robot's own motion as the world model estimates it, as a command: what a skill's first
/// cycle continues from (the previous skill's last command is not its to read).
model::MotionCommand current_motion(const model::WorldModel& world);

/// The bearing from `from` to `to` (rad, (−π, π]).
double bearing(const Eigen::Vector2d& from, const Eigen::Vector2d& to);

/// The unit vector of a heading.
Eigen::Vector2d unit(double heading);

}  // namespace csf::skills::ball_play
