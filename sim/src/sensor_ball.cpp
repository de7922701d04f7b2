// The camera's ball percept: field of view, range, occlusion by robots, misses, false balls and
// the range-dependent noise of eq. 7.
#include <algorithm>
#include <cmath>

#include "sensor_internal.hpp"

namespace csf::sim::sensor_detail {

double BallModel::range_variance(double r) const {
  const BallSensorConfig& b = config_.ball;
  return b.range_variance_base + b.range_variance_per_m * r + b.range_variance_per_m2 * r * r;
}

bool BallModel::in_view(const World& world, int robot, const csf::model::Pose2D& pose,
                        const csf::model::Pose2D& camera, const Eigen::Vector2d& target) const {
  const BallSensorConfig& b = config_.ball;
  if ((target - pose.position()).norm() > b.max_range) return false;
  const Eigen::Vector2d d = target - camera.position();
  const double bearing = csf::model::normalize_angle(std::atan2(d.y(), d.x()) - camera.theta);
  if (std::abs(bearing) > b.fov / 2) return false;
  for (int j = 0; j < world.robot_count(); ++j) {
    if (j == robot) continue;
    const RobotConfig& rc = world.robot_config(j);
    if (segment_hits_box(camera.position(), target, world.robot(j).pose, rc.length, rc.width)) {
      return false;
    }
  }
  return true;
}

csf::model::BallPercept BallModel::percept(const World& world, int robot,
                                           const csf::model::Pose2D& mount, Rng& rng,
                                           TimePoint now) const {
  const BallSensorConfig& b = config_.ball;
  const csf::model::Pose2D pose = world.robot(robot).pose;
  const csf::model::Pose2D camera = pose * mount;

  // A fixed number of draws per call, whatever is seen: the stream does not depend on the scene.
  const double u_miss = rng.uniform();
  const Eigen::Vector2d* target = nullptr;
  for (const FalseBall& f : config_.false_balls) {
    if (f.robot != robot) continue;
    const double u = rng.uniform();
    if (target == nullptr && u < f.probability && in_view(world, robot, pose, camera, f.position)) {
      target = &f.position;
    }
  }
  const double n_heading = rng.normal();
  const double n_range = rng.normal();

  const BallState ball = world.ball();
  const Eigen::Vector2d ball_position{ball.x, ball.y};
  if (target == nullptr && u_miss >= b.miss_probability &&
      in_view(world, robot, pose, camera, ball_position)) {
    target = &ball_position;
  }

  csf::model::BallPercept out;
  out.stamp = now;
  if (target == nullptr) return out;
  const Eigen::Vector2d local = pose.to_local(*target);
  const double r = local.norm();
  const double variance = range_variance(r);
  out.seen = true;
  out.range = std::max(0.0, r + std::sqrt(variance) * n_range);
  out.heading =
      csf::model::normalize_angle(std::atan2(local.y(), local.x()) + b.heading_sigma * n_heading);
  out.range_variance = variance;
  out.heading_variance = b.heading_sigma * b.heading_sigma;
  return out;
}

}  // namespace csf::sim::sensor_detail
