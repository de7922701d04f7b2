#pragma once
// The simulated world: field, ball and robots moving under rigid-body physics (Box2D, hidden
// behind this interface). Headless and deterministic: the same configuration and the same calls
// give bit-identical states — no wall clock, no randomness, fixed steps and solver iterations,
// robots always processed in index order.
//
//   csf::sim::WorldConfig config;                 // the 2001 field, ball on the centre spot
//   config.robots.push_back({.name = "own-1", .pose = {-1.0, 0.0, 0.0}});
//   csf::sim::World world(config);
//   world.set_command(0, {.v = 0.5});             // once per control cycle
//   world.step_cycle();                           // 100 ms of physics in 10 ms steps
//   auto ball = world.ball();
#include <cstdint>
#include <memory>

#include <csf/model/geometry.hpp>
#include <csf/model/motion.hpp>

#include "csf/sim/config.hpp"

namespace csf::sim {

struct BallState {
  double x = 0.0, y = 0.0;    // m
  double vx = 0.0, vy = 0.0;  // m/s
  int held_by = -1;           // index of the robot whose flippers hold it, or -1
};

struct RobotState {
  csf::model::Pose2D pose;
  csf::model::Velocity2D velocity;  // actual, in the robot frame
  csf::model::Flippers flippers = csf::model::Flippers::open;
  bool holds_ball = false;
  double time_to_kick_s = 0.0;  // until the kicker is re-strained; 0: ready
  // How often place_robot put it somewhere (a referee's or an operator's hand, not its wheels).
  std::uint64_t placements = 0;
};

class World {
 public:
  /// Builds the field and the ball, then adds config.robots in order. Throws
  /// csf::Error(config_invalid) naming the key or robot and the bad value.
  explicit World(WorldConfig config);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Adds a robot at config.pose; returns its index (0, 1, ...). Throws config_invalid if its
  /// figures are bad, it is outside the field, or it overlaps a wall, a robot or the ball.
  int add_robot(RobotConfig config);
  int robot_count() const;
  const RobotConfig& robot_config(int robot) const;

  /// The command the robot's controller follows from the next physics step on, until the next
  /// call. A kick fires once, at the next physics step: it moves the ball if the ball is in the
  /// mouth and the kicker is re-strained. Throws config_invalid on an unknown robot or a
  /// non-finite number.
  void set_command(int robot, const csf::model::MotionCommand& command);

  /// Advances whole physics steps covering `seconds` (a multiple of physics_step_s).
  void step(double seconds);
  /// Advances one control period.
  void step_cycle();
  /// Advances exactly one physics step.
  void step_once();

  BallState ball() const;
  RobotState robot(int robot) const;
  /// Simulated seconds since construction (steps × physics_step_s, no accumulated rounding).
  double time() const;
  std::int64_t steps() const;

  /// Puts the ball somewhere (released from any flippers). Throws config_invalid if the spot is
  /// outside the field or inside a wall or robot.
  void place_ball(double x, double y, double vx = 0.0, double vy = 0.0);
  /// Puts a robot somewhere, at rest, with the same checks as add_robot.
  void place_robot(int robot, const csf::model::Pose2D& pose);

  const WorldConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace csf::sim
