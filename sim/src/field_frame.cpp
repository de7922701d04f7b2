// FieldFrame and FramedSensorSource (csf/sim/field_frame.hpp): the mirrored team's view.
#include "csf/sim/field_frame.hpp"

#include <numbers>

namespace csf::sim {

model::Pose2D FieldFrame::to_player(const model::Pose2D& world) const {
  if (!mirrored_) return {world.x, world.y, model::normalize_angle(world.theta)};
  return {-world.x, -world.y, model::normalize_angle(world.theta + std::numbers::pi)};
}

model::Pose2D FieldFrame::to_world(const model::Pose2D& player) const {
  return to_player(player);  // a rotation by π is its own inverse
}

Eigen::Vector2d FieldFrame::to_player(const Eigen::Vector2d& world) const {
  return mirrored_ ? Eigen::Vector2d(-world) : world;
}

Eigen::Vector2d FieldFrame::to_world(const Eigen::Vector2d& player) const {
  return to_player(player);
}

model::GoalColour FieldFrame::to_player(model::GoalColour world) const {
  if (!mirrored_) return world;
  return world == model::GoalColour::yellow ? model::GoalColour::blue : model::GoalColour::yellow;
}

model::LaserScan FramedSensorSource::laser(TimePoint now) {
  return source_->laser(now);  // ranges in the sensor frame
}

model::BallPercept FramedSensorSource::ball(TimePoint now) {
  return source_->ball(now);  // range and heading in the robot frame
}

model::GoalPercept FramedSensorSource::goals(TimePoint now) {
  model::GoalPercept out = source_->goals(now);
  for (auto& g : out.goals) g.colour = frame_.to_player(g.colour);  // bearings: robot frame
  return out;
}

model::Odometry FramedSensorSource::odometry(TimePoint now) {
  model::Odometry out = source_->odometry(now);
  // The pose is the robot's dead-reckoned pose on the field; its increments, and the velocity,
  // are in the robot frame, which the rotation leaves as it is.
  out.pose = frame_.to_player(out.pose);
  return out;
}

}  // namespace csf::sim
