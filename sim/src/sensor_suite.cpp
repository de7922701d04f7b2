// SensorSuite: configuration checks, per-robot noise streams and the sensor models.
#include <utility>

#include "csf/sim/sensors.hpp"
#include "sensor_internal.hpp"

namespace csf::sim {

using sensor_detail::BallModel;
using sensor_detail::GoalModel;
using sensor_detail::LaserModel;
using sensor_detail::OdometryModel;
using sensor_detail::Streams;

struct SensorSuite::Impl {
  Impl(const World& w, SensorConfig c, std::uint64_t seed)
      : world(w),
        config(validated(std::move(c), w)),
        laser(w, config.laser),
        ball(config),
        odometry(config.odometry),
        goals(config),
        laser_streams(seed, SensorKind::laser),
        ball_streams(seed, SensorKind::ball),
        odometry_streams(seed, SensorKind::odometry),
        goal_streams(seed, SensorKind::goals) {
    for (; checked < world.robot_count(); ++checked) {
      sensor_detail::validate_mount(config, world, checked);
    }
    for (int r = 0; r < world.robot_count(); ++r) odometry.start(world, r);
  }

  static SensorConfig validated(SensorConfig c, const World& w) {
    sensor_detail::validate_config(c, w);
    return c;
  }

  // Checks the index, and the mounts of robots added to the world after the suite was built.
  void admit(int robot, const char* sensor) {
    sensor_detail::require_robot(world, robot, sensor);
    for (; checked <= robot; ++checked) sensor_detail::validate_mount(config, world, checked);
  }

  const csf::model::Pose2D& mount_of(int robot) const {
    const auto index = static_cast<std::size_t>(robot);
    return index < config.mounts.size() ? config.mounts[index] : config.default_mount;
  }

  const World& world;
  SensorConfig config;
  LaserModel laser;
  BallModel ball;
  OdometryModel odometry;
  GoalModel goals;
  Streams laser_streams, ball_streams, odometry_streams, goal_streams;
  int checked = 0;  // robots [0, checked) have valid mounts
};

SensorSuite::SensorSuite(const World& world, SensorConfig config, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(world, std::move(config), seed)) {}
SensorSuite::~SensorSuite() = default;
SensorSuite::SensorSuite(SensorSuite&&) noexcept = default;

csf::model::LaserScan SensorSuite::laser(int robot, TimePoint now) {
  impl_->admit(robot, "laser");
  return impl_->laser.scan(impl_->world, robot, impl_->mount_of(robot),
                           impl_->laser_streams.at(robot), now);
}

csf::model::BallPercept SensorSuite::ball(int robot, TimePoint now) {
  impl_->admit(robot, "ball");
  return impl_->ball.percept(impl_->world, robot, impl_->mount_of(robot),
                             impl_->ball_streams.at(robot), now);
}

csf::model::GoalPercept SensorSuite::goals(int robot, TimePoint now) {
  impl_->admit(robot, "goals");
  return impl_->goals.percept(impl_->world, robot, impl_->mount_of(robot),
                              impl_->goal_streams.at(robot), now);
}

csf::model::Odometry SensorSuite::odometry(int robot, TimePoint now) {
  impl_->admit(robot, "odometry");
  return impl_->odometry.read(impl_->world, robot, impl_->odometry_streams.at(robot), now);
}

csf::model::Pose2D SensorSuite::mount(int robot) const {
  sensor_detail::require_robot(impl_->world, robot, "mount");
  return impl_->mount_of(robot);
}

const SensorConfig& SensorSuite::config() const {
  return impl_->config;
}

}  // namespace csf::sim
