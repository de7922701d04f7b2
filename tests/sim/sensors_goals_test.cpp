// The goal percept against the geometry and the statistics it promises: colours from the field,
// bearings from the robot centre, the camera's field of view judged at the mount, no occlusion,
// bearing noise and misses.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

#include "sim/sensor_test_support.hpp"
#include "sim/sim_test_support.hpp"

namespace {

using csf::model::GoalColour;
using csf::model::GoalPercept;
using csf::model::Pose2D;
using csf::sim::SensorConfig;
using csf::sim::SensorSuite;
using csf::sim::World;
using csf::sim::WorldConfig;
using sensor_test::field_2001;
using sensor_test::kNow;
using sensor_test::kPi;
using sensor_test::Stats;
using sensor_test::stats;
using sim_test::robot_at;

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
  SensorConfig s = SensorConfig::noise_free();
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
  SensorSuite suite(world, SensorConfig::noise_free(), 1);
  const GoalPercept p = suite.goals(0, kNow);
  ASSERT_EQ(p.goals.size(), 1u);
  EXPECT_EQ(p.goals[0].colour, GoalColour::yellow);
}

TEST(SensorGoals, BothGoalsWithAWideFieldOfView) {
  World world(field_2001());
  world.add_robot(robot_at("a", 0.0, 1.0, -kPi / 2));  // on the half-way line, facing −y
  SensorConfig s = SensorConfig::noise_free();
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
  SensorConfig s = SensorConfig::noise_free();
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
    SensorConfig s = SensorConfig::noise_free();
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
  SensorSuite suite(world, SensorConfig::noise_free(), 1);
  EXPECT_NE(sighting(suite.goals(0, kNow), GoalColour::blue), nullptr);
}

TEST(SensorGoals, GoalkeeperMountSeesTheGoalAtItsLeft) {
  World world(field_2001());
  world.add_robot(robot_at("keeper", -2.0, 0.0, -kPi / 2));  // facing −y: +x is to its left
  SensorConfig s = SensorConfig::noise_free();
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

}  // namespace
