// The ball percept against the geometry and the statistics it promises: heading and range from
// the robot centre, field of view, range, occlusion by robots, misses, false balls (Fig. 7) and
// the range noise of eq. 7.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

#include "sim/sensor_test_support.hpp"
#include "sim/sim_test_support.hpp"

namespace {

using csf::sim::SensorConfig;
using csf::sim::SensorSuite;
using csf::sim::World;
using sensor_test::field_2001;
using sensor_test::kNow;
using sensor_test::kPi;
using sensor_test::Stats;
using sensor_test::stats;
using sim_test::robot_at;

TEST(SensorBall, ReportsHeadingAndRangeFromTheRobotCentre) {
  World world(field_2001());
  world.add_robot(robot_at("a", -2.0, -1.0, 0.3));
  world.place_ball(0.0, 0.0);
  SensorConfig s = SensorConfig::noise_free();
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
  SensorSuite suite(world, SensorConfig::noise_free(), 1);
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
  SensorConfig s = SensorConfig::noise_free();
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

}  // namespace
