#pragma once
// The field frame a team's players work in. The whole player stack (localization maps, world
// model, strategy, skills) assumes its own goal at −x, the goal the field colours yellow
// (csf/sim/field.hpp). The world's frame is the own team's (sim::Team::own defends −x); the
// second team (sim::Team::opponent) defends +x, so its players get a mirrored frame: the
// rotation by π about the centre spot, (x, y, θ) → (−x, −y, θ + π). It is its own inverse.
//
// The frame is applied at the boundary between the simulator and a team's players, and only to
// what is absolute on the field: a pose or point given to a player (the odometry's pose, a
// start pose for localization) or taken from one, and the colours of the goals the camera
// reports — the mirrored team's own goal is the world's +x goal, and its map names the goal at
// its −x by the colour the field gives the own goal, so the colours are swapped too. Whatever is
// relative to the robot (laser ranges, ball and goal bearings, odometry speeds, motion and kick
// commands) is the same in every frame: a π rotation does not change the robot's frame.
//
//   csf::sim::FieldFrame frame = csf::sim::FieldFrame::mirrored();
//   auto start = frame.to_player(world.robot(4).pose);   // where robot 4 believes it starts
//   csf::sim::TeamHost host(world, suite, bus, registry, frame);
#include <csf/model/geometry.hpp>
#include <csf/model/sensors.hpp>

#include "csf/sim/sensor_link.hpp"

namespace csf::sim {

class FieldFrame {
 public:
  /// The world's own frame (the own team's): everything passes unchanged.
  static FieldFrame world() { return FieldFrame(false); }
  /// Rotated by π about the centre spot (the second team's).
  static FieldFrame mirrored() { return FieldFrame(true); }
  FieldFrame() = default;  // the world's

  bool is_mirrored() const { return mirrored_; }

  /// A world pose in this frame, θ normalised to (−π, π].
  model::Pose2D to_player(const model::Pose2D& world) const;
  /// A pose of this frame in the world, θ normalised to (−π, π].
  model::Pose2D to_world(const model::Pose2D& player) const;
  Eigen::Vector2d to_player(const Eigen::Vector2d& world) const;
  Eigen::Vector2d to_world(const Eigen::Vector2d& player) const;
  /// The colour a player of this frame calls a goal the world colours `world`.
  model::GoalColour to_player(model::GoalColour world) const;

  bool operator==(const FieldFrame&) const = default;

 private:
  explicit FieldFrame(bool mirrored) : mirrored_(mirrored) {}
  bool mirrored_ = false;
};

/// A robot's sensors in a field frame: wraps another source (e.g. SuiteSensorSource) and turns
/// its field-absolute outputs into the frame — the odometry's pose and the goals' colours; the
/// laser scan, the ball percept and the odometry's velocity pass unchanged (robot frame). Keeps
/// a reference to the wrapped source, which must outlive it.
class FramedSensorSource final : public RobotSensorSource {
 public:
  FramedSensorSource(RobotSensorSource& source, FieldFrame frame)
      : source_(&source), frame_(frame) {}
  model::LaserScan laser(TimePoint now) override;
  model::BallPercept ball(TimePoint now) override;
  model::GoalPercept goals(TimePoint now) override;
  model::Odometry odometry(TimePoint now) override;
  FieldFrame frame() const { return frame_; }

 private:
  RobotSensorSource* source_;
  FieldFrame frame_;
};

}  // namespace csf::sim
