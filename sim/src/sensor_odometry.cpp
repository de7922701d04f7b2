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
  const double f_translation = 1.0 + config_.translation_sigma * rng.normal();
  const double f_rotation = 1.0 + config_.rotation_sigma * rng.normal();
  const double drift = config_.heading_drift;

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
