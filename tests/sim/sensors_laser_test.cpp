// The laser against the geometry and the statistics it promises: walls, poles and robot bodies at
// the true distance (checked beam by beam against a brute-force ray caster), never the ball, the
// range noise and the range limit; and the goalkeeper's side mount, which turns laser and camera.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

#include "sim/sensor_test_support.hpp"
#include "sim/sim_test_support.hpp"

namespace {

using csf::model::Pose2D;
using csf::sim::SensorConfig;
using csf::sim::SensorSuite;
using csf::sim::World;
using csf::sim::WorldConfig;
using sensor_test::beam_angle;
using sensor_test::field_2001;
using sensor_test::field_2002;
using sensor_test::kNow;
using sensor_test::kPi;
using sensor_test::middle;
using sensor_test::Stats;
using sensor_test::stats;
using sim_test::robot_at;

// --- Reference ray caster: every beam against every obstacle, no cleverness -------------------

double ray_box(double ox, double oy, double dx, double dy, const csf::sim::Rect& r) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  const double o[2] = {ox, oy}, d[2] = {dx, dy}, lo[2] = {r.x_min, r.y_min},
               hi[2] = {r.x_max, r.y_max};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-300) {
      if (o[k] < lo[k] || o[k] > hi[k]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1 && t0 > 0.0 ? t0 : std::numeric_limits<double>::infinity();
}

std::vector<double> reference_scan(const World& world, int robot, const Pose2D& mount,
                                   const csf::sim::LaserConfig& laser) {
  const Pose2D origin = world.robot(robot).pose * mount;
  const auto& field = world.config().field;
  std::vector<double> out;
  for (int i = 0; i < laser.beams; ++i) {
    const double a = origin.theta - laser.fov / 2 + i * laser.fov / (laser.beams - 1);
    const double dx = std::cos(a), dy = std::sin(a);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& r : field.wall_blocks())
      best = std::min(best, ray_box(origin.x, origin.y, dx, dy, r));
    for (const auto& p : field.poles()) {
      const double wx = p.centre.x() - origin.x, wy = p.centre.y() - origin.y;
      const double b = dx * wx + dy * wy, disc = b * b - (wx * wx + wy * wy - p.radius * p.radius);
      if (disc >= 0.0 && b - std::sqrt(disc) > 0.0) best = std::min(best, b - std::sqrt(disc));
    }
    for (int j = 0; j < world.robot_count(); ++j) {
      if (j == robot) continue;
      const Pose2D q = world.robot(j).pose;
      const auto& rc = world.robot_config(j);
      // In the other robot's frame, its body is an axis-aligned box.
      const Eigen::Vector2d lo = q.to_local(origin.position());
      const double c = std::cos(q.theta), s = std::sin(q.theta);
      const double ldx = c * dx + s * dy, ldy = -s * dx + c * dy;
      best = std::min(best, ray_box(lo.x(), lo.y(), ldx, ldy,
                                    {-rc.length / 2, -rc.width / 2, rc.length / 2, rc.width / 2}));
    }
    out.push_back(best > laser.max_range ? 0.0 : best);
  }
  return out;
}

// --- Laser -------------------------------------------------------------------------------------

TEST(SensorLaser, FillsTheScanAsConfigured) {
  World world(field_2001());
  world.add_robot(robot_at("a", 1.0, 0.0, kPi / 2));
  SensorSuite suite(world, SensorConfig{}, 1);
  const auto scan = suite.laser(0, kNow);
  EXPECT_EQ(scan.stamp, kNow);
  EXPECT_EQ(scan.ranges.size(), 361U);
  EXPECT_DOUBLE_EQ(scan.angle_min, -kPi / 2);
  EXPECT_DOUBLE_EQ(scan.angle_increment, kPi / 360);
  EXPECT_DOUBLE_EQ(scan.max_range, 8.0);
  EXPECT_DOUBLE_EQ(scan.mount.theta, 0.0);
}

TEST(SensorLaser, SeesTheWallAtTheTrueDistance) {
  World world(field_2001());
  world.add_robot(robot_at("a", 1.0, 0.0, kPi / 2));  // facing the +y side wall, 2.5 m away
  SensorSuite suite(world, SensorConfig::noise_free(), 1);
  const auto scan = suite.laser(0, kNow);
  EXPECT_FLOAT_EQ(scan.ranges[middle(scan)], 2.5f);
  // Every beam within 45° of the heading hits the same wall at 2.5 / cos(angle).
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = beam_angle(scan, i);
    if (std::abs(a) > kPi / 4) continue;
    EXPECT_NEAR(scan.ranges[i], 2.5 / std::cos(a), 1e-5) << "beam " << i;
  }
}

TEST(SensorLaser, RangeNoiseIsGaussianWithTheConfiguredSigma) {
  World world(field_2001());
  world.add_robot(robot_at("a", 1.0, 0.0, kPi / 2));
  SensorSuite suite(world, SensorConfig{}, 7);  // range_sigma = 1 cm
  std::vector<double> errors;
  for (int k = 0; k < 20; ++k) {
    const auto scan = suite.laser(0, kNow);
    const std::size_t m = middle(scan);
    EXPECT_NEAR(scan.ranges[m], 2.5, 4 * 0.01);
    for (std::size_t i = m - 60; i <= m + 60; ++i) {
      errors.push_back(scan.ranges[i] - 2.5 / std::cos(beam_angle(scan, i)));
    }
  }
  const Stats s = stats(errors);  // 2420 samples
  EXPECT_NEAR(s.mean, 0.0, 4 * 0.01 / std::sqrt(2420.0));
  EXPECT_NEAR(std::sqrt(s.variance), 0.01, 0.01 * 0.06);
}

TEST(SensorLaser, NeverSeesTheBall) {
  World world(field_2001());
  world.add_robot(robot_at("a", 1.0, 0.0, kPi / 2));
  world.place_ball(1.0, 1.2);  // right in front, between the robot and the wall
  SensorSuite suite(world, SensorConfig::noise_free(), 1);
  const auto scan = suite.laser(0, kNow);
  EXPECT_FLOAT_EQ(scan.ranges[middle(scan)], 2.5f);
}

TEST(SensorLaser, SeesAnotherRobotsBody) {
  World world(field_2001());
  world.add_robot(robot_at("a", 1.0, 0.0, kPi / 2));
  world.add_robot(robot_at("b", 1.0, 1.5, 0.0));  // 0.45 long along x, 0.42 wide along y
  SensorSuite suite(world, SensorConfig::noise_free(), 1);
  EXPECT_FLOAT_EQ(suite.laser(0, kNow).ranges[180], static_cast<float>(1.5 - 0.21));
  world.place_robot(1, {1.0, 1.5, kPi / 2});  // now its back faces us
  EXPECT_FLOAT_EQ(suite.laser(0, kNow).ranges[180], static_cast<float>(1.5 - 0.225));
  // Robot b does not see itself: its own scan ahead (+y) reaches the wall, 1 m away.
  EXPECT_FLOAT_EQ(suite.laser(1, kNow).ranges[180], 1.0f);
}

TEST(SensorLaser, BeamsBeyondMaxRangeReturnNoEcho) {
  World world(field_2001());
  world.add_robot(robot_at("a", 1.0, 0.0, kPi / 2));
  SensorConfig s = SensorConfig::noise_free();
  s.laser.max_range = 2.0;  // the nearest wall is 2.5 m away
  SensorSuite suite(world, s, 1);
  for (float r : suite.laser(0, kNow).ranges) EXPECT_EQ(r, 0.0f);
  s.laser.max_range = 3.0;
  SensorSuite wider(world, s, 1);
  const auto scan = wider.laser(0, kNow);
  EXPECT_FLOAT_EQ(scan.ranges[180], 2.5f);
  // 2.5 / cos(a) > 3 beyond a = 33.6°.
  const double a = beam_angle(scan, 0);
  EXPECT_LT(a, -std::acos(2.5 / 3.0));
  EXPECT_EQ(scan.ranges[0], 0.0f);
}

TEST(SensorLaser, SeesThePolesOfThe2002Field) {
  World world(field_2002());
  world.add_robot(robot_at("a", 0.3, 1.5, kPi / 2));  // facing the +y line of poles
  SensorSuite suite(world, SensorConfig::noise_free(), 1);
  const auto scan = suite.laser(0, kNow);
  const Pose2D origin = world.robot(0).pose;
  int checked = 0;
  for (const auto& pole : world.config().field.poles()) {
    const Eigen::Vector2d local = origin.to_local(pole.centre);
    const double bearing = std::atan2(local.y(), local.x());
    if (std::abs(bearing) > kPi / 3 || local.norm() > 4.0) continue;
    // The beam nearest to the pole's centre hits its near side.
    const auto i =
        static_cast<std::size_t>(std::lround((bearing - scan.angle_min) / scan.angle_increment));
    const double a = origin.theta + beam_angle(scan, i);
    const Eigen::Vector2d d{std::cos(a), std::sin(a)};
    const Eigen::Vector2d w = pole.centre - origin.position();
    const double b = d.dot(w);
    const double expected = b - std::sqrt(b * b - (w.squaredNorm() - pole.radius * pole.radius));
    EXPECT_NEAR(scan.ranges[i], expected, 1e-5) << "pole at " << pole.centre.transpose();
    EXPECT_LT(scan.ranges[i], local.norm());
    ++checked;
  }
  EXPECT_GE(checked, 6);
  // Between two poles a beam passes the line and reaches the hall barrier 1 m further out.
  const double gap_x = 0.35;  // poles stand at x = ±0.15, ±0.55, ...
  const double a = std::atan2(2.55 - 1.5, gap_x - 0.3) - kPi / 2;
  const auto i = static_cast<std::size_t>(std::lround((a - scan.angle_min) / scan.angle_increment));
  EXPECT_GT(scan.ranges[i], 1.9);  // the barrier at y = 3.5
}

TEST(SensorLaser, MatchesABruteForceRayCastOnBothFields) {
  for (const WorldConfig& base : {field_2001(), field_2002()}) {
    WorldConfig config = base;
    config.ball_position = {0.0, 0.0};
    for (int i = 0; i < 8; ++i) {
      const bool own = i < 4;
      csf::sim::RobotConfig rc;
      rc.team = own ? csf::sim::Team::own : csf::sim::Team::opponent;
      rc.pose = {(own ? -1.0 : 1.0) * (1.2 + 0.8 * (i % 4)), -1.5 + (i % 4), own ? 0.0 : kPi};
      config.robots.push_back(rc);
    }
    World world(config);
    SensorConfig s = SensorConfig::noise_free();
    s.laser.max_range = 20.0;
    s.mounts = {{0.1, 0.05, 0.3}, csf::sim::kGoalkeeperMount};
    SensorSuite suite(world, s, 3);
    for (int cycle = 0; cycle < 40; ++cycle) {
      for (int r = 0; r < 8; ++r) {
        world.set_command(r, {.v = std::sin(0.1 * cycle + r), .omega = std::cos(0.07 * cycle + r)});
      }
      world.step_cycle();
      if (cycle % 8 != 0) continue;
      for (int r = 0; r < 8; ++r) {
        const auto scan = suite.laser(r, kNow);
        const auto ref = reference_scan(world, r, suite.mount(r), s.laser);
        ASSERT_EQ(scan.ranges.size(), ref.size());
        for (std::size_t i = 0; i < ref.size(); ++i) {
          EXPECT_NEAR(scan.ranges[i], ref[i], 1e-5 * std::max(1.0, ref[i]))
              << "robot " << r << " beam " << i << " cycle " << cycle;
        }
      }
    }
  }
}

TEST(SensorLaser, AFullCircleScanSeesAllAround) {
  World world(field_2001());
  world.add_robot(robot_at("a", 1.0, 0.0, 0.0));
  SensorConfig s = SensorConfig::noise_free();
  s.laser.fov = 2 * kPi;
  s.laser.max_range = 20.0;
  s.laser.beams = 721;
  SensorSuite suite(world, s, 1);
  const auto scan = suite.laser(0, kNow);
  const auto ref = reference_scan(world, 0, suite.mount(0), s.laser);
  for (std::size_t i = 0; i < ref.size(); ++i) EXPECT_NEAR(scan.ranges[i], ref[i], 1e-5) << i;
  EXPECT_FLOAT_EQ(scan.ranges[0], 6.0f);  // behind: the own goal's back wall at x = -5
}

// --- Goalkeeper mount --------------------------------------------------------------------------

TEST(SensorMount, GoalkeeperSeesSideways) {
  World world(field_2001());
  world.add_robot(robot_at("keeper", -4.0, 0.0, 0.0));  // facing the field, parallel to the line
  SensorConfig s = SensorConfig::noise_free();
  s.mounts = {csf::sim::kGoalkeeperMount};
  SensorSuite suite(world, s, 1);
  EXPECT_DOUBLE_EQ(suite.mount(0).theta, kPi / 2);
  const auto scan = suite.laser(0, kNow);
  EXPECT_DOUBLE_EQ(scan.mount.theta, kPi / 2);
  EXPECT_FLOAT_EQ(scan.ranges[middle(scan)], 2.5f);  // the +y side wall, to its left
  // Along its heading (the laser's -90° beam) lies the far goal's back wall, 9 m: beyond range.
  EXPECT_EQ(scan.ranges[0], 0.0f);
  EXPECT_FLOAT_EQ(scan.ranges[360], 1.0f);  // behind it: the own goal's back wall at x = -5
  world.place_ball(-4.0, 1.5);              // to its left
  auto p = suite.ball(0, kNow);
  ASSERT_TRUE(p.seen);
  EXPECT_NEAR(p.heading, kPi / 2, 1e-6);  // in the robot frame
  EXPECT_NEAR(p.range, 1.5, 1e-6);
  world.place_ball(-2.5, 0.0);  // straight ahead of the robot, 90° off the camera
  EXPECT_FALSE(suite.ball(0, kNow).seen);
}

}  // namespace
