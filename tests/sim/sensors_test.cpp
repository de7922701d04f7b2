// The sensor models against the geometry and the statistics they promise: the laser sees walls,
// poles and robots at the true distance but never the ball; the ball percept's field of view,
// range, occlusion, misses, false balls and eq. 7 noise; the goal percept's colours, bearings,
// field of view and noise; odometry against the true motion; one seed gives identical outputs;
// bad figures are named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <csf/error.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

#include "sim/sim_test_support.hpp"

namespace {

using csf::model::Pose2D;
using csf::sim::SensorConfig;
using csf::sim::SensorSuite;
using csf::sim::World;
using csf::sim::WorldConfig;
using sim_test::robot_at;
using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;
const csf::TimePoint kNow{std::chrono::milliseconds(1500)};

// The 2001 field with the ball out of the way in a corner.
WorldConfig field_2001() {
  WorldConfig c;
  c.ball_position = {-4.0, -2.2};
  return c;
}

WorldConfig field_2002() {
  WorldConfig c;
  c.field = csf::sim::Field::rules_2002();
  c.ball_position = {-4.0, -2.2};
  return c;
}

// A noise-free laser and ball sensor, no misses, no drift.
SensorConfig exact() {
  SensorConfig s;
  s.laser.range_sigma = 0.0;
  s.ball.heading_sigma = 0.0;
  s.ball.range_variance_per_m = 0.0;
  s.ball.miss_probability = 0.0;
  s.odometry.translation_sigma = 0.0;
  s.odometry.rotation_sigma = 0.0;
  s.odometry.heading_drift = 0.0;
  s.goals.heading_sigma = 0.0;
  s.goals.miss_probability = 0.0;
  return s;
}

std::size_t middle(const csf::model::LaserScan& scan) {
  return scan.ranges.size() / 2;
}

double beam_angle(const csf::model::LaserScan& scan, std::size_t i) {
  return scan.angle_min + static_cast<double>(i) * scan.angle_increment;
}

struct Stats {
  double mean = 0.0, variance = 0.0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.variance += (x - s.mean) * (x - s.mean);
  s.variance /= static_cast<double>(v.size() - 1);
  return s;
}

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
  SensorSuite suite(world, exact(), 1);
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
  SensorSuite suite(world, exact(), 1);
  const auto scan = suite.laser(0, kNow);
  EXPECT_FLOAT_EQ(scan.ranges[middle(scan)], 2.5f);
}

TEST(SensorLaser, SeesAnotherRobotsBody) {
  World world(field_2001());
  world.add_robot(robot_at("a", 1.0, 0.0, kPi / 2));
  world.add_robot(robot_at("b", 1.0, 1.5, 0.0));  // 0.45 long along x, 0.42 wide along y
  SensorSuite suite(world, exact(), 1);
  EXPECT_FLOAT_EQ(suite.laser(0, kNow).ranges[180], static_cast<float>(1.5 - 0.21));
  world.place_robot(1, {1.0, 1.5, kPi / 2});  // now its back faces us
  EXPECT_FLOAT_EQ(suite.laser(0, kNow).ranges[180], static_cast<float>(1.5 - 0.225));
  // Robot b does not see itself: its own scan ahead (+y) reaches the wall, 1 m away.
  EXPECT_FLOAT_EQ(suite.laser(1, kNow).ranges[180], 1.0f);
}

TEST(SensorLaser, BeamsBeyondMaxRangeReturnNoEcho) {
  World world(field_2001());
  world.add_robot(robot_at("a", 1.0, 0.0, kPi / 2));
  SensorConfig s = exact();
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
  SensorSuite suite(world, exact(), 1);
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
    SensorConfig s = exact();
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
  SensorConfig s = exact();
  s.laser.fov = 2 * kPi;
  s.laser.max_range = 20.0;
  s.laser.beams = 721;
  SensorSuite suite(world, s, 1);
  const auto scan = suite.laser(0, kNow);
  const auto ref = reference_scan(world, 0, suite.mount(0), s.laser);
  for (std::size_t i = 0; i < ref.size(); ++i) EXPECT_NEAR(scan.ranges[i], ref[i], 1e-5) << i;
  EXPECT_FLOAT_EQ(scan.ranges[0], 6.0f);  // behind: the own goal's back wall at x = -5
}

// --- Ball sensor --------------------------------------------------------------------------------

TEST(SensorBall, ReportsHeadingAndRangeFromTheRobotCentre) {
  World world(field_2001());
  world.add_robot(robot_at("a", -2.0, -1.0, 0.3));
  world.place_ball(0.0, 0.0);
  SensorConfig s = exact();
  s.mounts = {{0.15, 0.0, 0.0}};  // the camera ahead of the centre
  SensorSuite suite(world, s, 1);
  const auto p = suite.ball(0, kNow);
  ASSERT_TRUE(p.seen);
  EXPECT_EQ(p.stamp, kNow);
  EXPECT_NEAR(p.range, std::hypot(2.0, 1.0), 1e-6);
  EXPECT_NEAR(p.heading, std::atan2(1.0, 2.0) - 0.3, 1e-6);
  EXPECT_DOUBLE_EQ(p.range_variance, 0.0);
  EXPECT_DOUBLE_EQ(p.heading_variance, 0.0);
}

TEST(SensorBall, HeadingIsAccurateWithTheConfiguredNoise) {
  World world(field_2001());
  world.add_robot(robot_at("a", -2.0, -1.0, 0.0));
  world.place_ball(0.0, 0.0);
  SensorConfig s;
  s.ball.miss_probability = 0.0;
  SensorSuite suite(world, s, 11);
  std::vector<double> headings;
  for (int k = 0; k < 4000; ++k) {
    const auto p = suite.ball(0, kNow);
    ASSERT_TRUE(p.seen);
    EXPECT_DOUBLE_EQ(p.heading_variance, 0.0175 * 0.0175);
    headings.push_back(p.heading);
  }
  const Stats st = stats(headings);
  EXPECT_NEAR(st.mean, std::atan2(1.0, 2.0), 4 * 0.0175 / std::sqrt(4000.0));
  EXPECT_NEAR(std::sqrt(st.variance), 0.0175, 0.0175 * 0.05);
}

struct VarianceCase {
  double base, per_m, per_m2;
};
class SensorBallVariance : public ::testing::TestWithParam<VarianceCase> {};

TEST_P(SensorBallVariance, RangeNoiseGrowsWithRangeAsConfigured) {
  const VarianceCase v = GetParam();
  World world(field_2001());
  world.add_robot(robot_at("a", -3.0, 0.0, 0.0));
  SensorConfig s;
  s.ball.miss_probability = 0.0;
  s.ball.range_variance_base = v.base;
  s.ball.range_variance_per_m = v.per_m;
  s.ball.range_variance_per_m2 = v.per_m2;
  SensorSuite suite(world, s, 5);
  constexpr int kSamples = 5000;
  for (double r : {1.0, 4.0}) {
    world.place_ball(-3.0 + r, 0.0);
    const double expected = v.base + v.per_m * r + v.per_m2 * r * r;
    std::vector<double> ranges;
    for (int k = 0; k < kSamples; ++k) {
      const auto p = suite.ball(0, kNow);
      ASSERT_TRUE(p.seen);
      EXPECT_NEAR(p.range_variance, expected, 1e-6);
      ranges.push_back(p.range);
    }
    const Stats st = stats(ranges);
    // The sample variance's standard error is variance·sqrt(2/(n-1)) ≈ 2%; allow 5 of them.
    EXPECT_NEAR(st.variance, expected, 5 * expected * std::sqrt(2.0 / (kSamples - 1)))
        << "at " << r << " m";
    EXPECT_NEAR(st.mean, r, 5 * std::sqrt(expected / kSamples)) << "at " << r << " m";
  }
}

INSTANTIATE_TEST_SUITE_P(SensorModels, SensorBallVariance,
                         ::testing::Values(VarianceCase{0.0, 0.01, 0.0},  // eq. 7, the default
                                           VarianceCase{0.001, 0.0, 0.004},
                                           VarianceCase{0.002, 0.005, 0.001}));

TEST(SensorBall, NotSeenOutOfViewOutOfRangeOrBehindARobot) {
  World world(field_2001());
  world.add_robot(robot_at("a", -4.0, 0.0, 0.0));
  SensorSuite suite(world, exact(), 1);
  auto seen_at = [&](double x, double y) {
    world.place_ball(x, y);
    return suite.ball(0, kNow).seen;
  };
  // Field of view ±45° around the heading.
  EXPECT_TRUE(seen_at(-2.0, 2.0 * std::tan(0.24 * kPi)));
  EXPECT_FALSE(seen_at(-2.0, 2.0 * std::tan(0.26 * kPi)));
  EXPECT_FALSE(seen_at(-2.0, -2.0 * std::tan(0.26 * kPi)));
  // Range 5 m from the robot centre.
  EXPECT_TRUE(seen_at(0.9, 0.0));
  EXPECT_FALSE(seen_at(1.1, 0.0));
  // Behind another robot's body.
  world.place_ball(-1.0, 0.0);
  world.add_robot(robot_at("b", -2.5, 0.0, 0.5));
  EXPECT_FALSE(suite.ball(0, kNow).seen);
  world.place_robot(1, {-2.5, 0.6, 0.5});  // out of the line of sight
  EXPECT_TRUE(suite.ball(0, kNow).seen);
  // The occluding robot itself sees the ball.
  world.place_robot(1, {-2.5, 0.0, 0.0});
  EXPECT_TRUE(suite.ball(1, kNow).seen);
  EXPECT_FALSE(suite.ball(0, kNow).seen);
}

TEST(SensorBall, MissesAsOftenAsConfigured) {
  World world(field_2001());
  world.add_robot(robot_at("a", -2.0, 0.0, 0.0));
  world.place_ball(0.0, 0.0);
  SensorConfig s;
  s.ball.miss_probability = 0.3;
  SensorSuite suite(world, s, 2);
  constexpr int kCalls = 10000;
  int missed = 0;
  for (int k = 0; k < kCalls; ++k) missed += suite.ball(0, kNow).seen ? 0 : 1;
  EXPECT_NEAR(missed / double{kCalls}, 0.3, 4 * std::sqrt(0.3 * 0.7 / kCalls));
}

TEST(SensorBall, FalseBallOnlyForTheConfiguredRobotAtTheConfiguredSpot) {
  World world(field_2001());
  world.add_robot(robot_at("a", -2.0, 0.0, 0.0));
  world.add_robot(robot_at("b", 0.0, -1.5, kPi / 2));  // looks at (0, 1) on the centre line
  world.place_ball(1.0, -1.5);                         // beside b: out of its view
  SensorConfig s = exact();
  s.false_balls.push_back({.robot = 1, .position = {0.0, 1.0}, .probability = 0.4});
  SensorSuite suite(world, s, 9);
  constexpr int kCalls = 5000;
  int false_seen = 0;
  for (int k = 0; k < kCalls; ++k) {
    const auto b = suite.ball(1, kNow);
    if (b.seen) {
      ++false_seen;
      EXPECT_NEAR(b.range, 2.5, 1e-6);
      EXPECT_NEAR(b.heading, 0.0, 1e-6);
    }
    // Robot a sees the true ball, always.
    const auto a = suite.ball(0, kNow);
    ASSERT_TRUE(a.seen);
    EXPECT_NEAR(a.range, std::hypot(3.0, 1.5), 1e-6);
  }
  EXPECT_NEAR(false_seen / double{kCalls}, 0.4, 4 * std::sqrt(0.4 * 0.6 / kCalls));

  // When it fires, it is reported instead of a true ball in view.
  world.place_ball(0.0, -0.5);
  int at_false_spot = 0;
  for (int k = 0; k < kCalls; ++k) {
    const auto b = suite.ball(1, kNow);
    ASSERT_TRUE(b.seen);
    if (std::abs(b.range - 2.5) < 1e-9)
      ++at_false_spot;
    else
      EXPECT_NEAR(b.range, 1.0, 1e-6);
  }
  EXPECT_NEAR(at_false_spot / double{kCalls}, 0.4, 4 * std::sqrt(0.4 * 0.6 / kCalls));

  // Out of view (b turned away), the spot is never reported.
  world.place_robot(1, {0.0, -1.5, -kPi / 2});
  world.place_ball(1.0, 0.0);
  for (int k = 0; k < 200; ++k) EXPECT_FALSE(suite.ball(1, kNow).seen);
}

TEST(SensorBall, FalseBallHasTheSameNoise) {
  World world(field_2001());
  world.add_robot(robot_at("b", 0.0, -2.0, kPi / 2));
  SensorConfig s;
  s.ball.miss_probability = 0.0;
  s.false_balls.push_back({.robot = 0, .position = {0.0, 2.0}, .probability = 1.0});
  SensorSuite suite(world, s, 4);
  std::vector<double> ranges;
  for (int k = 0; k < 4000; ++k) {
    const auto p = suite.ball(0, kNow);
    ASSERT_TRUE(p.seen);
    EXPECT_DOUBLE_EQ(p.range_variance, 0.04);
    ranges.push_back(p.range);
  }
  EXPECT_NEAR(stats(ranges).variance, 0.04, 5 * 0.04 * std::sqrt(2.0 / 3999));
}

// --- Goalkeeper mount --------------------------------------------------------------------------

TEST(SensorMount, GoalkeeperSeesSideways) {
  World world(field_2001());
  world.add_robot(robot_at("keeper", -4.0, 0.0, 0.0));  // facing the field, parallel to the line
  SensorConfig s = exact();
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

// --- Goal sensor --------------------------------------------------------------------------------

using csf::model::GoalColour;
using csf::model::GoalPercept;

// The sighting of the goal of that colour, or null.
const csf::model::GoalSighting* sighting(const GoalPercept& p, GoalColour colour) {
  for (const auto& g : p.goals) {
    if (g.colour == colour) return &g;
  }
  return nullptr;
}

TEST(SensorGoals, ReportsTheGoalInViewWithItsColourAndBearingFromTheRobotCentre) {
  World world(field_2001());
  world.add_robot(robot_at("a", -2.0, -1.0, 0.3));
  SensorConfig s = exact();
  s.mounts = {{0.15, 0.0, 0.0}};  // the camera ahead of the centre
  SensorSuite suite(world, s, 1);
  const GoalPercept p = suite.goals(0, kNow);
  EXPECT_EQ(p.stamp, kNow);
  ASSERT_EQ(p.goals.size(), 1u);  // the blue goal at +x; the yellow one is behind
  EXPECT_EQ(p.goals[0].colour, GoalColour::blue);
  EXPECT_NEAR(p.goals[0].bearing, std::atan2(1.0, 6.5) - 0.3, 1e-6);
  EXPECT_DOUBLE_EQ(p.goals[0].bearing_variance, 0.0);

  // Turned around it sees the yellow goal at −x (goal-line centre (−4.5, 0)) and not the blue.
  world.place_robot(0, {-2.0, -1.0, kPi});
  const GoalPercept back = suite.goals(0, kNow);
  ASSERT_EQ(back.goals.size(), 1u);
  EXPECT_EQ(back.goals[0].colour, GoalColour::yellow);
  EXPECT_NEAR(back.goals[0].bearing, csf::model::normalize_angle(std::atan2(1.0, -2.5) - kPi),
              1e-6);
}

TEST(SensorGoals, ColoursFollowTheField) {
  WorldConfig c = field_2001();
  c.field.opponent_goal_colour = csf::sim::GoalColour::yellow;
  World world(c);
  world.add_robot(robot_at("a", -2.0, 0.0, 0.0));
  SensorSuite suite(world, exact(), 1);
  const GoalPercept p = suite.goals(0, kNow);
  ASSERT_EQ(p.goals.size(), 1u);
  EXPECT_EQ(p.goals[0].colour, GoalColour::yellow);
}

TEST(SensorGoals, BothGoalsWithAWideFieldOfView) {
  World world(field_2001());
  world.add_robot(robot_at("a", 0.0, 1.0, -kPi / 2));  // on the half-way line, facing −y
  SensorConfig s = exact();
  s.ball.fov = 1.2 * kPi;  // the goals lie at ±(π/2 − atan(1/4.5)) ≈ ±78° off the heading
  SensorSuite suite(world, s, 1);
  const GoalPercept p = suite.goals(0, kNow);
  ASSERT_EQ(p.goals.size(), 2u);
  EXPECT_EQ(p.goals[0].colour, GoalColour::yellow);  // own first, then opponent
  EXPECT_EQ(p.goals[1].colour, GoalColour::blue);
  EXPECT_NEAR(p.goals[0].bearing, std::atan2(-1.0, -4.5) + kPi / 2, 1e-6);
  EXPECT_NEAR(p.goals[1].bearing, std::atan2(-1.0, 4.5) + kPi / 2, 1e-6);
}

TEST(SensorGoals, BearingNoiseIsGaussianWithTheConfiguredSigma) {
  World world(field_2001());
  world.add_robot(robot_at("a", -2.0, -1.0, 0.0));
  SensorConfig s;
  s.goals.miss_probability = 0.0;
  SensorSuite suite(world, s, 11);
  constexpr double kSigma = 0.035;  // the default
  std::vector<double> bearings;
  for (int k = 0; k < 4000; ++k) {
    const GoalPercept p = suite.goals(0, kNow);
    ASSERT_EQ(p.goals.size(), 1u);
    ASSERT_EQ(p.goals[0].colour, GoalColour::blue);
    EXPECT_DOUBLE_EQ(p.goals[0].bearing_variance, kSigma * kSigma);
    EXPECT_NEAR(p.goals[0].bearing, std::atan2(1.0, 6.5), 6 * kSigma);
    bearings.push_back(p.goals[0].bearing);
  }
  const Stats st = stats(bearings);
  EXPECT_NEAR(st.mean, std::atan2(1.0, 6.5), 4 * kSigma / std::sqrt(4000.0));
  EXPECT_NEAR(std::sqrt(st.variance), kSigma, kSigma * 0.05);
}

TEST(SensorGoals, MissesAsOftenAsConfigured) {
  World world(field_2001());
  world.add_robot(robot_at("a", -2.0, 0.0, 0.0));
  SensorConfig s = exact();
  s.goals.miss_probability = 0.3;
  SensorSuite suite(world, s, 4);
  constexpr int kDraws = 4000;
  int seen = 0;
  for (int k = 0; k < kDraws; ++k) seen += static_cast<int>(suite.goals(0, kNow).goals.size());
  // Binomial: mean 2800, σ ≈ 29.
  EXPECT_NEAR(seen, 0.7 * kDraws, 5 * std::sqrt(kDraws * 0.3 * 0.7));
}

TEST(SensorGoals, FieldOfViewEdgeIsJudgedAtTheMount) {
  World world(field_2001());
  world.add_robot(robot_at("a", -2.0, 0.0, 0.0));  // the blue goal's centre dead ahead, 6.5 m
  const double half = kPi / 4;                     // the default 90° camera
  auto seen_with_mount = [&](const Pose2D& mount) {
    SensorConfig s = exact();
    s.mounts = {mount};
    SensorSuite suite(world, s, 1);
    return sighting(suite.goals(0, kNow), GoalColour::blue) != nullptr;
  };
  EXPECT_TRUE(seen_with_mount({0.0, 0.0, half - 0.01}));
  EXPECT_FALSE(seen_with_mount({0.0, 0.0, half + 0.01}));
  EXPECT_TRUE(seen_with_mount({0.0, 0.0, -(half - 0.01)}));
  EXPECT_FALSE(seen_with_mount({0.0, 0.0, -(half + 0.01)}));
  // From a camera 0.2 m to the left the goal lies atan(0.2/6.5) ≈ 0.031 rad further right: a
  // mount turned 0.77 rad left still sees it from the centre, not from the camera.
  const double turned = half - 0.02;
  EXPECT_TRUE(seen_with_mount({0.0, 0.0, turned}));
  EXPECT_FALSE(seen_with_mount({0.0, 0.2, turned}));
  // No range limit: the far goal is 6.5 m away, beyond the ball sensor's 5 m.
  EXPECT_GT(6.5, csf::sim::BallSensorConfig{}.max_range);
}

TEST(SensorGoals, NotOccludedByRobots) {
  World world(field_2001());
  world.add_robot(robot_at("a", -2.0, 0.0, 0.0));
  world.add_robot(robot_at("b", -1.0, 0.0, 0.0));  // right in the line of sight
  SensorSuite suite(world, exact(), 1);
  EXPECT_NE(sighting(suite.goals(0, kNow), GoalColour::blue), nullptr);
}

TEST(SensorGoals, GoalkeeperMountSeesTheGoalAtItsLeft) {
  World world(field_2001());
  world.add_robot(robot_at("keeper", -2.0, 0.0, -kPi / 2));  // facing −y: +x is to its left
  SensorConfig s = exact();
  s.mounts = {csf::sim::kGoalkeeperMount};
  SensorSuite suite(world, s, 1);
  const GoalPercept p = suite.goals(0, kNow);
  ASSERT_EQ(p.goals.size(), 1u);
  EXPECT_EQ(p.goals[0].colour, GoalColour::blue);
  EXPECT_NEAR(p.goals[0].bearing, kPi / 2, 1e-6);  // in the robot frame
  // Facing +x, its camera looks along +y: neither goal (at 0 and π off the heading) is in view.
  world.place_robot(0, {-2.0, 0.0, 0.0});
  EXPECT_TRUE(suite.goals(0, kNow).goals.empty());
}

// --- Odometry ----------------------------------------------------------------------------------

void drive(World& world, int cycle) {
  world.set_command(
      0, {.v = 0.6 * std::sin(0.05 * cycle + 0.5), .omega = 1.5 * std::cos(0.04 * cycle)});
  world.step_cycle();
}

TEST(SensorOdometry, WithoutNoiseItIsTheTrueMotion) {
  World world(field_2001());
  world.add_robot(robot_at("a", -1.0, 0.5, 0.4));
  SensorSuite suite(world, exact(), 1);
  SensorConfig at_origin = exact();
  at_origin.odometry.start_at_origin = true;
  SensorSuite origin_suite(world, at_origin, 1);
  const Pose2D start = world.robot(0).pose;
  for (int cycle = 0; cycle < 100; ++cycle) {
    drive(world, cycle);
    const auto truth = world.robot(0);
    const auto o = suite.odometry(0, kNow);
    EXPECT_EQ(o.stamp, kNow);
    EXPECT_NEAR(o.pose.x, truth.pose.x, 1e-9);
    EXPECT_NEAR(o.pose.y, truth.pose.y, 1e-9);
    EXPECT_NEAR(csf::model::normalize_angle(o.pose.theta - truth.pose.theta), 0.0, 1e-9);
    EXPECT_DOUBLE_EQ(o.velocity.vx, truth.velocity.vx);
    EXPECT_DOUBLE_EQ(o.velocity.omega, truth.velocity.omega);
    // From the origin: the true pose relative to the start pose.
    const auto z = origin_suite.odometry(0, kNow);
    const Eigen::Vector2d rel = start.to_local(truth.pose.position());
    EXPECT_NEAR(z.pose.x, rel.x(), 1e-9);
    EXPECT_NEAR(z.pose.y, rel.y(), 1e-9);
    EXPECT_NEAR(csf::model::normalize_angle(z.pose.theta - (truth.pose.theta - start.theta)), 0.0,
                1e-9);
  }
  // The robot did move and turn.
  EXPECT_GT((world.robot(0).pose.position() - start.position()).norm(), 0.5);
}

TEST(SensorOdometry, CallsLessOftenIntegrateTheSameMotion) {
  World world(field_2001());
  world.add_robot(robot_at("a", -1.0, 0.5, 0.4));
  SensorSuite suite(world, exact(), 1);
  for (int cycle = 0; cycle < 30; ++cycle) {
    drive(world, cycle);
    if (cycle % 3 == 2) (void)suite.odometry(0, kNow);
  }
  const auto o = suite.odometry(0, kNow);
  EXPECT_NEAR(o.pose.x, world.robot(0).pose.x, 1e-9);
  EXPECT_NEAR(o.pose.y, world.robot(0).pose.y, 1e-9);
}

TEST(SensorOdometry, HeadingDriftsAtTheConfiguredRate) {
  World world(field_2001());
  world.add_robot(robot_at("a", -1.0, 0.5, 0.4));
  SensorConfig s = exact();
  s.odometry.heading_drift = 0.01;
  SensorSuite suite(world, s, 1);
  for (int cycle = 0; cycle < 100; ++cycle) {
    world.step_cycle();  // standing still for 10 s
    const auto o = suite.odometry(0, kNow);
    EXPECT_NEAR(o.velocity.omega, 0.01, 1e-6);
  }
  const auto o = suite.odometry(0, kNow);
  const Pose2D truth = world.robot(0).pose;
  EXPECT_NEAR(o.pose.theta, truth.theta + 0.1, 1e-9);
  EXPECT_NEAR(o.pose.x, truth.x, 1e-9);
}

TEST(SensorOdometry, WithNoiseItDriftsButStaysClose) {
  World world(field_2001());
  world.add_robot(robot_at("a", -1.0, 0.5, 0.4));
  SensorSuite suite(world, SensorConfig{}, 13);  // default noise
  double travelled = 0.0;
  Pose2D previous = world.robot(0).pose;
  csf::model::Odometry o;
  for (int cycle = 0; cycle < 100; ++cycle) {
    drive(world, cycle);
    o = suite.odometry(0, kNow);
    travelled += (world.robot(0).pose.position() - previous.position()).norm();
    previous = world.robot(0).pose;
  }
  const Pose2D truth = world.robot(0).pose;
  const double position_error = (o.pose.position() - truth.position()).norm();
  const double heading_error = std::abs(csf::model::normalize_angle(o.pose.theta - truth.theta));
  // 2 % of ~6 cm per cycle and 5 % of the turn, over 100 cycles: a few cm and a few degrees
  // (seeds 1..10 give 3–14 cm and 0–4.5°).
  EXPECT_GT(position_error, 1e-3);
  EXPECT_GT(heading_error, 1e-3);
  EXPECT_LT(position_error, 0.1 * travelled);
  EXPECT_LT(heading_error, 0.2);
  EXPECT_GT(travelled, 2.0);
}

TEST(SensorOdometry, ARobotAddedLaterStartsAtItsFirstQuery) {
  World world(field_2001());
  world.add_robot(robot_at("a", -1.0, 0.5, 0.4));
  SensorSuite suite(world, exact(), 1);
  const int b = world.add_robot(robot_at("b", 2.0, -1.0, -0.5));
  world.step_cycle();
  const auto o = suite.odometry(b, kNow);
  EXPECT_NEAR(o.pose.x, 2.0, 1e-6);
  EXPECT_NEAR(o.pose.theta, -0.5, 1e-6);
}

// --- Determinism and independence --------------------------------------------------------------

struct Outputs {
  std::vector<float> ranges;
  std::vector<double> ball, odometry, goals;
  bool operator==(const Outputs&) const = default;
};

Outputs run(std::uint64_t seed, bool interleave_ball = true, bool interleave_goals = false) {
  World world(field_2001());
  world.add_robot(robot_at("a", -2.0, 0.0, 0.0));
  world.add_robot(robot_at("b", 2.0, 1.0, kPi));
  world.place_ball(0.0, 0.3);
  SensorConfig s;
  s.ball.miss_probability = 0.2;
  s.false_balls.push_back({.robot = 1, .position = {0.0, 1.0}, .probability = 0.3});
  SensorSuite suite(world, s, seed);
  Outputs out;
  for (int cycle = 0; cycle < 20; ++cycle) {
    world.set_command(0, {.v = 0.3, .omega = 0.2});
    world.set_command(1, {.v = 0.2, .omega = -0.1});
    world.step_cycle();
    for (int r = 0; r < 2; ++r) {
      const auto scan = suite.laser(r, kNow);
      out.ranges.insert(out.ranges.end(), scan.ranges.begin(), scan.ranges.end());
      if (interleave_ball) {
        const auto b = suite.ball(r, kNow);
        out.ball.insert(out.ball.end(), {b.seen ? 1.0 : 0.0, b.range, b.heading});
      }
      if (interleave_goals) {
        for (const auto& g : suite.goals(r, kNow).goals) {
          out.goals.insert(out.goals.end(), {static_cast<double>(g.colour), g.bearing});
        }
      }
      const auto o = suite.odometry(r, kNow);
      out.odometry.insert(out.odometry.end(), {o.pose.x, o.pose.y, o.pose.theta, o.velocity.vx});
    }
  }
  return out;
}

TEST(SensorSuiteDeterminism, SameSeedSameOutputsOtherSeedOtherOutputs) {
  const Outputs a = run(42), b = run(42), c = run(43);
  EXPECT_TRUE(a == b);
  EXPECT_NE(a.ranges, c.ranges);
  EXPECT_NE(a.ball, c.ball);
  EXPECT_NE(a.odometry, c.odometry);
}

TEST(SensorSuiteDeterminism, OneSensorsDrawsDoNotDependOnAnothers) {
  const Outputs with = run(42, true), without = run(42, false);
  EXPECT_EQ(with.ranges, without.ranges);
  EXPECT_EQ(with.odometry, without.odometry);
}

TEST(SensorSuiteDeterminism, TheGoalStreamLeavesTheOtherSensorsUnchanged) {
  const Outputs without = run(42, true, false), with = run(42, true, true);
  EXPECT_FALSE(with.goals.empty());
  EXPECT_EQ(with.ranges, without.ranges);
  EXPECT_EQ(with.ball, without.ball);
  EXPECT_EQ(with.odometry, without.odometry);
  // And the goal percepts themselves: the same seed gives the same, another seed others.
  EXPECT_EQ(run(42, false, true).goals, with.goals);
  EXPECT_NE(run(43, true, true).goals, with.goals);
}

TEST(SensorSuiteDeterminism, TheSuiteCanBeMoved) {
  World world(field_2001());
  world.add_robot(robot_at("a", -2.0, 0.0, 0.0));
  SensorSuite a(world, SensorConfig{}, 8), b(world, SensorConfig{}, 8);
  SensorSuite moved(std::move(b));
  EXPECT_EQ(a.laser(0, kNow).ranges, moved.laser(0, kNow).ranges);
  EXPECT_EQ(moved.config().laser.beams, 361);
}

// --- Validation ---------------------------------------------------------------------------------

std::string error_of(const World& world, const SensorConfig& s) {
  try {
    SensorSuite suite(world, s, 1);
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
    return e.what();
  }
  return "no error";
}

TEST(SensorSuiteValidation, NamesTheKeyTheValueAndTheRule) {
  World world(field_2001());
  world.add_robot(robot_at("a", -2.0, 0.0, 0.0));
  auto with = [](auto change) {
    SensorConfig s;
    change(s);
    return s;
  };
  EXPECT_EQ(error_of(world, with([](SensorConfig& s) { s.laser.beams = 1; })),
            "sensors.laser.beams = 1 must be at least 2");
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) { s.laser.beams = 1000000; })),
              HasSubstr("sensors.laser.beams = 1000000 must be at most"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) { s.laser.fov = 0.0; })),
              HasSubstr("sensors.laser.fov = 0 must lie in (0, 2π]"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) { s.laser.fov = 7.0; })),
              HasSubstr("sensors.laser.fov = 7 must lie in (0, 2π]"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) { s.laser.max_range = -1.0; })),
              HasSubstr("sensors.laser.max_range = -1 must be a positive"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) { s.laser.range_sigma = -0.01; })),
              HasSubstr("sensors.laser.range_sigma = -0.01 must be a non-negative"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) {
                         s.laser.range_sigma = std::numeric_limits<double>::quiet_NaN();
                       })),
              HasSubstr("sensors.laser.range_sigma = nan"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) { s.ball.fov = -1.0; })),
              HasSubstr("sensors.ball.fov = -1 must lie in (0, 2π]"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) { s.ball.max_range = 0.0; })),
              HasSubstr("sensors.ball.max_range = 0"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) { s.ball.heading_sigma = -1.0; })),
              HasSubstr("sensors.ball.heading_sigma = -1"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) { s.ball.range_variance_base = -1.0; })),
              HasSubstr("sensors.ball.range_variance_base = -1"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) { s.ball.range_variance_per_m = -1.0; })),
              HasSubstr("sensors.ball.range_variance_per_m = -1"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) { s.ball.range_variance_per_m2 = -1.0; })),
              HasSubstr("sensors.ball.range_variance_per_m2 = -1"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) { s.ball.miss_probability = 1.5; })),
              HasSubstr("sensors.ball.miss_probability = 1.5 must lie in [0, 1]"));
  EXPECT_EQ(error_of(world, with([](SensorConfig& s) { s.goals.heading_sigma = -0.5; })),
            "sensors.goals.heading_sigma = -0.5 must be a non-negative finite number");
  EXPECT_EQ(error_of(world, with([](SensorConfig& s) { s.goals.miss_probability = 1.5; })),
            "sensors.goals.miss_probability = 1.5 must lie in [0, 1]");
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) { s.odometry.translation_sigma = -0.1; })),
              HasSubstr("sensors.odometry.translation_sigma = -0.1"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) { s.odometry.rotation_sigma = -0.1; })),
              HasSubstr("sensors.odometry.rotation_sigma = -0.1"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) {
                         s.odometry.heading_drift = std::numeric_limits<double>::infinity();
                       })),
              HasSubstr("sensors.odometry.heading_drift = inf must be finite"));
  EXPECT_THAT(
      error_of(world, with([](SensorConfig& s) { s.false_balls.push_back({.robot = 3}); })),
      HasSubstr("sensors.false_balls[0].robot = 3 must index a robot of the world, in [0, 1)"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) {
                         s.false_balls.push_back({.robot = 0, .probability = 2.0});
                       })),
              HasSubstr("sensors.false_balls[0].probability = 2 must lie in [0, 1]"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) {
                         s.mounts = {{0.5, 0.0, 0.0}};
                       })),
              HasSubstr("sensors.mounts[0] = (0.5, 0) must lie inside the footprint of a"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) {
                         s.default_mount = {0.0, -0.3, 0.0};
                       })),
              HasSubstr("sensors.default_mount = (0, -0.3) must lie inside the footprint"));
  EXPECT_THAT(error_of(world, with([](SensorConfig& s) {
                         s.mounts = {{0.0, 0.0, std::numeric_limits<double>::quiet_NaN()}};
                       })),
              HasSubstr("sensors.mounts[0].theta = nan must be finite"));
  // A mount for a robot that does not exist (yet) is not checked against a footprint.
  EXPECT_EQ(error_of(world, with([](SensorConfig& s) {
                       s.mounts = {{}, {0.0, 0.0, 1.0}};
                     })),
            "no error");
}

TEST(SensorSuiteValidation, UnknownRobotsAreNamed) {
  World world(field_2001());
  world.add_robot(robot_at("a", -2.0, 0.0, 0.0));
  SensorSuite suite(world, SensorConfig{}, 1);
  auto message = [](auto call) {
    try {
      call();
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message([&] { suite.laser(3, kNow); }),
              HasSubstr("sensors.laser: robot 3 does not exist (the world has 1 robots"));
  EXPECT_THAT(message([&] { suite.ball(-1, kNow); }), HasSubstr("sensors.ball: robot -1"));
  EXPECT_THAT(message([&] { suite.odometry(1, kNow); }), HasSubstr("sensors.odometry: robot 1"));
  EXPECT_THAT(message([&] { suite.goals(2, kNow); }), HasSubstr("sensors.goals: robot 2"));
  EXPECT_THAT(message([&] { suite.mount(2); }), HasSubstr("robot 2 does not exist"));
}

TEST(SensorSuiteValidation, MountsOfRobotsAddedLaterAreCheckedAtFirstUse) {
  World world(field_2001());
  world.add_robot(robot_at("a", -2.0, 0.0, 0.0));
  SensorConfig s;
  s.mounts = {{}, {0.4, 0.0, 0.0}};
  SensorSuite suite(world, s, 1);
  world.add_robot(robot_at("late", 2.0, 0.0, 0.0));
  try {
    suite.laser(1, kNow);
    ADD_FAILURE() << "no error";
  } catch (const csf::Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("sensors.mounts[1] = (0.4, 0) must lie inside the footprint "
                                    "of late"));
  }
}

}  // namespace
