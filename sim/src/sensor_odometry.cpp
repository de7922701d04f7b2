// Wheel odometry: the true motion between calls, with proportional noise and a heading drift.
#include <cmath>

#include "sensor_internal.hpp"

namespace csf::sim::sensor_detail {

void OdometryModel::start(const World& world, int robot) {
  const auto index = static_cast<std::size_t>(robot);
  if (index >= states_.size()) states_.resize(index + 1);
  if (states_[index]) return;
  State s;
  s.last_true = world.robot(robot).pose;
  s.last_placements = world.robot(robot).placements;
  s.last_time = world.time();
  s.pose = config_.start_at_origin ? csf::model::Pose2D{} : s.last_true;
  states_[index] = s;
}

csf::model::Odometry OdometryModel::read(const World& world, int robot, Rng& rng, TimePoint now) {
  start(world, robot);
  State& s = *states_[static_cast<std::size_t>(robot)];
  const RobotState truth = world.robot(robot);
  const double time = world.time();
  const double dt = time - s.last_time;

  // The true motion since the previous call, in the robot's frame at that call.
  const Eigen::Vector2d d = s.last_true.to_local(truth.pose.position());
  const double turn = csf::model::normalize_angle(truth.pose.theta - s.last_true.theta);

  // Two draws per call: one scale factor for the translation, one for the rotation.
  double f_translation = 1.0 + config_.translation_sigma * rng.normal();
  double f_rotation = 1.0 + config_.rotation_sigma * rng.normal();
  double drift = config_.heading_drift;
  // Put somewhere by hand (the referee's kick-off placement) since the last call: the wheels did
  // not make that move, and the robot is told where it was put, as a team's operator does. The
  // move reaches the pose exactly. Before, it came with the proportional noise of a drive: a
  // robot turned 2.5 rad at a kick-off believed its heading 7° off on average, some lost their
  // localization for the rest of the match (match logs).
  if (truth.placements != s.last_placements) {
    f_translation = f_rotation = 1.0;
    drift = 0.0;
    s.last_placements = truth.placements;
  }

  const csf::model::Pose2D step{d.x() * f_translation, d.y() * f_translation,
                                turn * f_rotation + drift * dt};
  s.pose = s.pose * step;
  s.pose.theta = csf::model::normalize_angle(s.pose.theta);
  s.last_true = truth.pose;
  s.last_time = time;

  csf::model::Odometry out;
  out.stamp = now;
  out.pose = s.pose;
  // The encoders measure the velocity with the same errors as the displacement.
  out.velocity = {truth.velocity.vx * f_translation, truth.velocity.vy * f_translation,
                  truth.velocity.omega * f_rotation + drift};
  return out;
}

}  // namespace csf::sim::sensor_detail
