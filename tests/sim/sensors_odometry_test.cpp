// Odometry against the true motion: exact without noise (in the world's or the start's frame),
// independent of the call rate, the configured heading drift, bounded error with noise, and robots
// added to the world later.
#include <gtest/gtest.h>

#include <cmath>

#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

#include "sim/sensor_test_support.hpp"
#include "sim/sim_test_support.hpp"

namespace {

using csf::model::Pose2D;
using csf::sim::SensorConfig;
using csf::sim::SensorSuite;
using csf::sim::World;
using sensor_test::field_2001;
using sensor_test::kNow;
using sim_test::robot_at;

void drive(World& world, int cycle) {
  world.set_command(
      0, {.v = 0.6 * std::sin(0.05 * cycle + 0.5), .omega = 1.5 * std::cos(0.04 * cycle)});
  world.step_cycle();
}

TEST(SensorOdometry, WithoutNoiseItIsTheTrueMotion) {
  World world(field_2001());
  world.add_robot(robot_at("a", -1.0, 0.5, 0.4));
  SensorSuite suite(world, SensorConfig::noise_free(), 1);
  SensorConfig at_origin = SensorConfig::noise_free();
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
  SensorSuite suite(world, SensorConfig::noise_free(), 1);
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
  SensorConfig s = SensorConfig::noise_free();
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

TEST(SensorOdometry, APlacementByHandReachesThePoseExactlyAndMotionStaysNoisy) {
  // The referee puts a robot at its kick-off spot, 3 m away and turned by 2.5 rad: the wheels
  // did not do that, the robot is told where it was put. Its odometry moves by exactly that
  // (with default noise, a drive that far would be off by centimetres and degrees); ordinary
  // motion afterwards keeps its noise.
  World world(field_2001());
  world.add_robot(robot_at("a", 1.5, 0.5, 2.5));
  SensorSuite suite(world, SensorConfig{}, 13);  // default noise
  const Pose2D before = suite.odometry(0, kNow).pose;
  const Pose2D from = world.robot(0).pose;
  const Pose2D to{-1.2, 1.5, 0.0};
  world.place_robot(0, to);
  EXPECT_EQ(world.robot(0).placements, 1u);
  const Pose2D after = suite.odometry(0, kNow).pose;
  // The odometry frame starts at the true pose, so the displacement composes exactly.
  const Eigen::Vector2d d = from.to_local(to.position());
  const Pose2D expected = before * Pose2D{d.x(), d.y(), to.theta - from.theta};
  EXPECT_NEAR(after.x, expected.x, 1e-6);
  EXPECT_NEAR(after.y, expected.y, 1e-6);
  EXPECT_NEAR(csf::model::normalize_angle(after.theta - expected.theta), 0.0, 1e-6);
  // Then driving: noise again (the drift alone moves the heading off the truth).
  for (int cycle = 0; cycle < 30; ++cycle) drive(world, cycle);
  const Pose2D driven = suite.odometry(0, kNow).pose;
  const Pose2D truth = world.robot(0).pose;
  EXPECT_GT(std::abs(csf::model::normalize_angle(driven.theta - truth.theta)), 1e-4);
}

TEST(SensorOdometry, ARobotAddedLaterStartsAtItsFirstQuery) {
  World world(field_2001());
  world.add_robot(robot_at("a", -1.0, 0.5, 0.4));
  SensorSuite suite(world, SensorConfig::noise_free(), 1);
  const int b = world.add_robot(robot_at("b", 2.0, -1.0, -0.5));
  world.step_cycle();
  const auto o = suite.odometry(b, kNow);
  EXPECT_NEAR(o.pose.x, 2.0, 1e-6);
  EXPECT_NEAR(o.pose.theta, -0.5, 1e-6);
}

}  // namespace
