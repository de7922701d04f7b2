// Checks of the sensor configuration: every figure, with the key path, the value and the rule.
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include <csf/error.hpp>

#include "sensor_internal.hpp"

namespace csf::sim::sensor_detail {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void require(bool ok, std::string_view key, double value, std::string_view rule) {
  if (!ok) {
    throw Error(ErrorCode::config_invalid, fmt::format("sensors.{} = {} {}", key, value, rule));
  }
}

void require_fov(std::string_view key, double value) {
  require(std::isfinite(value) && value > 0.0 && value <= kTwoPi, key, value,
          "must lie in (0, 2π] rad");
}
void require_positive(std::string_view key, double value) {
  require(std::isfinite(value) && value > 0.0, key, value, "must be a positive finite number");
}
void require_non_negative(std::string_view key, double value) {
  require(std::isfinite(value) && value >= 0.0, key, value, "must be a non-negative finite number");
}
void require_probability(std::string_view key, double value) {
  require(std::isfinite(value) && value >= 0.0 && value <= 1.0, key, value, "must lie in [0, 1]");
}
void require_finite_pose(const std::string& key, const csf::model::Pose2D& p) {
  require(std::isfinite(p.x), key + ".x", p.x, "must be finite");
  require(std::isfinite(p.y), key + ".y", p.y, "must be finite");
  require(std::isfinite(p.theta), key + ".theta", p.theta, "must be finite");
}

}  // namespace

void validate_config(const SensorConfig& c, const World& world) {
  // A scan of more beams than this is no laser the league has seen; it also bounds the memory.
  constexpr int kMaxBeams = 100000;
  require(c.laser.beams >= 2, "laser.beams", c.laser.beams, "must be at least 2");
  require(c.laser.beams <= kMaxBeams, "laser.beams", c.laser.beams,
          fmt::format("must be at most {}", kMaxBeams));
  require_fov("laser.fov", c.laser.fov);
  require_positive("laser.max_range", c.laser.max_range);
  require_non_negative("laser.range_sigma", c.laser.range_sigma);

  require_fov("ball.fov", c.ball.fov);
  require_positive("ball.max_range", c.ball.max_range);
  require_non_negative("ball.heading_sigma", c.ball.heading_sigma);
  require_non_negative("ball.range_variance_base", c.ball.range_variance_base);
  require_non_negative("ball.range_variance_per_m", c.ball.range_variance_per_m);
  require_non_negative("ball.range_variance_per_m2", c.ball.range_variance_per_m2);
  require_probability("ball.miss_probability", c.ball.miss_probability);

  require_non_negative("goals.heading_sigma", c.goals.heading_sigma);
  require_probability("goals.miss_probability", c.goals.miss_probability);

  require_non_negative("odometry.translation_sigma", c.odometry.translation_sigma);
  require_non_negative("odometry.rotation_sigma", c.odometry.rotation_sigma);
  require(std::isfinite(c.odometry.heading_drift), "odometry.heading_drift",
          c.odometry.heading_drift, "must be finite (rad/s)");

  for (std::size_t i = 0; i < c.mounts.size(); ++i) {
    require_finite_pose(fmt::format("mounts[{}]", i), c.mounts[i]);
  }
  require_finite_pose("default_mount", c.default_mount);

  for (std::size_t i = 0; i < c.false_balls.size(); ++i) {
    const FalseBall& f = c.false_balls[i];
    const std::string key = fmt::format("false_balls[{}]", i);
    require(f.robot >= 0 && f.robot < world.robot_count(), key + ".robot", f.robot,
            fmt::format("must index a robot of the world, in [0, {})", world.robot_count()));
    require(std::isfinite(f.position.x()), key + ".position.x", f.position.x(), "must be finite");
    require(std::isfinite(f.position.y()), key + ".position.y", f.position.y(), "must be finite");
    require_probability(key + ".probability", f.probability);
  }
}

void validate_mount(const SensorConfig& c, const World& world, int robot) {
  const auto index = static_cast<std::size_t>(robot);
  const bool own = index < c.mounts.size();
  const csf::model::Pose2D& m = own ? c.mounts[index] : c.default_mount;
  const RobotConfig& rc = world.robot_config(robot);
  const double hl = rc.length / 2, hw = rc.width / 2;
  if (std::abs(m.x) > hl || std::abs(m.y) > hw) {
    const std::string key = own ? fmt::format("mounts[{}]", robot) : std::string("default_mount");
    const std::string name = rc.name.empty() ? fmt::format("robot {}", robot) : rc.name;
    throw Error(ErrorCode::config_invalid,
                fmt::format("sensors.{} = ({}, {}) must lie inside the footprint of {} "
                            "(x in [{}, {}], y in [{}, {}] m)",
                            key, m.x, m.y, name, -hl, hl, -hw, hw));
  }
}

void require_robot(const World& world, int robot, const char* sensor) {
  if (robot < 0 || robot >= world.robot_count()) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("sensors.{}: robot {} does not exist (the world has {} robots, "
                            "indices [0, {}))",
                            sensor, robot, world.robot_count(), world.robot_count()));
  }
}

}  // namespace csf::sim::sensor_detail
