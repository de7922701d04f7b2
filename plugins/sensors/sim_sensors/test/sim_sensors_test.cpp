// Tests of the csf_sim_sensors plugin, loaded from its file as the kernel loads it, each
// component run through the test kit against a real World and SensorSuite: what a component
// provides must be exactly what the suite gives for the same world, seed and robot.
#include <gtest/gtest.h>
#include <csf/error.hpp>
#include <csf/model/sensors.hpp>
#include <csf/sim/sensor_link.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>
#include <csf/testing/harness.hpp>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>

namespace {

using csf::model::BallPercept;
using csf::model::GoalColour;
using csf::model::GoalPercept;
using csf::model::LaserScan;
using csf::model::Odometry;
using csf::sim::SensorConfig;
using csf::sim::SensorSuite;
using csf::sim::SimulatedRobot;
using csf::sim::SuiteSensorSource;
using csf::sim::World;
using csf::sim::WorldConfig;
using csf::testing::ComponentHarness;
using csf::testing::PluginUnderTest;

const PluginUnderTest& plugin() {
  static const PluginUnderTest loaded(CSF_SIM_SENSORS_PLUGIN);
  return loaded;
}

// Two robots on the 2001 field, the ball in front of robot 0 (1.5 m ahead) and behind robot 1.
WorldConfig two_robots() {
  WorldConfig config;
  config.ball_position = {0.0, 0.0};
  csf::sim::RobotConfig a;
  a.name = "a";
  a.pose = {-1.5, 0.0, 0.0};
  csf::sim::RobotConfig b;
  b.name = "b";
  b.pose = {2.0, 1.0, 0.0};
  config.robots = {a, b};
  return config;
}

TEST(SimSensorsPlugin, DeclaresFourSensorsReadingTheSimulatedRobot) {
  EXPECT_EQ(plugin().plugin().name, "csf_sim_sensors");
  const std::pair<const char*, csf::RepresentationId> expected[] = {
      {"SimLaser", csf::representation_id<LaserScan>()},
      {"SimBallSensor", csf::representation_id<BallPercept>()},
      {"SimGoalSensor", csf::representation_id<GoalPercept>()},
      {"SimOdometry", csf::representation_id<Odometry>()},
  };
  for (const auto& [name, provided] : expected) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(plugin().has_component(name));
    const auto& spec = plugin().spec(name);
    EXPECT_EQ(spec.kind(), csf::ComponentKind::sensor);
    ASSERT_EQ(spec.required().size(), 1u);
    EXPECT_EQ(spec.required()[0].id, csf::representation_id<SimulatedRobot>());
    ASSERT_EQ(spec.provided().size(), 1u);
    EXPECT_EQ(spec.provided()[0].id, provided);
  }
}

TEST(SimLaser, GivesTheSuitesScanBitForBitForTheSameSeed) {
  // The plugin reads world `a`; the reference suite reads the identical world `b` with the same
  // seed. The suite draws per (seed, robot, kind), so robot 1's scans must match exactly.
  World world(two_robots()), reference_world(two_robots());
  SensorSuite suite(world, SensorConfig{}, 42), reference(reference_world, SensorConfig{}, 42);
  SuiteSensorSource source(suite, 1);

  ComponentHarness laser(plugin().registry(), "SimLaser");
  for (int cycle = 0; cycle < 3; ++cycle) {
    const csf::TimePoint now = laser.clock().now();
    laser.put(SimulatedRobot{&source, 1});
    laser.tick();
    ASSERT_TRUE(laser.provided<LaserScan>());
    const LaserScan expected = reference.laser(1, now);
    const LaserScan& got = laser.get<LaserScan>();
    EXPECT_EQ(got.stamp, now);
    EXPECT_EQ(got.ranges.size(), 361u);
    EXPECT_EQ(got.ranges, expected.ranges);  // bit-identical, noise included
    EXPECT_EQ(got.angle_min, expected.angle_min);
    EXPECT_EQ(got.angle_increment, expected.angle_increment);
    EXPECT_EQ(got.mount.theta, expected.mount.theta);
  }
  // Not the scan of the other robot: the link's source decides whose sensors are read.
  EXPECT_NE(laser.get<LaserScan>().ranges, reference.laser(0, laser.clock().now()).ranges);
}

TEST(SimBallSensor, SeesTheBallAheadWithTheSuitesNoise) {
  World world(two_robots()), reference_world(two_robots());
  SensorConfig s;
  s.ball.miss_probability = 0.0;
  SensorSuite suite(world, s, 9), reference(reference_world, s, 9);
  SuiteSensorSource source(suite, 0);

  ComponentHarness ball(plugin().registry(), "SimBallSensor");
  const csf::TimePoint now = ball.clock().now();
  ball.put(SimulatedRobot{&source, 0});
  ball.tick();
  ASSERT_TRUE(ball.provided<BallPercept>());
  const BallPercept& got = ball.get<BallPercept>();
  const BallPercept expected = reference.ball(0, now);
  ASSERT_TRUE(got.seen);
  EXPECT_EQ(got.stamp, now);
  EXPECT_EQ(got.heading, expected.heading);
  EXPECT_EQ(got.range, expected.range);
  EXPECT_EQ(got.range_variance, expected.range_variance);
  EXPECT_NEAR(got.range, 1.5, 0.5);  // the ball is 1.5 m ahead; noise σ ≈ 12 cm
  EXPECT_NEAR(got.heading, 0.0, 0.1);
}

TEST(SimBallSensor, ReportsNotSeenForABallBehindTheRobot) {
  World world(two_robots());
  SensorSuite suite(world, SensorConfig::noise_free(), 9);
  SuiteSensorSource behind(suite, 1);  // robot 1 faces +x, the ball is 2.2 m behind it
  ComponentHarness ball(plugin().registry(), "SimBallSensor");
  ball.put(SimulatedRobot{&behind, 1});
  ball.tick();
  ASSERT_TRUE(ball.provided<BallPercept>());
  EXPECT_FALSE(ball.get<BallPercept>().seen);

  // The same component, now linked to robot 0, sees it at the true range (no noise).
  SuiteSensorSource ahead(suite, 0);
  ball.put(SimulatedRobot{&ahead, 0});
  ball.tick();
  ASSERT_TRUE(ball.get<BallPercept>().seen);
  EXPECT_NEAR(ball.get<BallPercept>().range, 1.5, 1e-6);
}

TEST(SimGoalSensor, GivesTheSuitesGoalPerceptBitForBitForTheSameSeed) {
  World world(two_robots()), reference_world(two_robots());
  SensorSuite suite(world, SensorConfig{}, 17), reference(reference_world, SensorConfig{}, 17);
  SuiteSensorSource source(suite, 0);
  ComponentHarness goals(plugin().registry(), "SimGoalSensor");
  int sightings = 0;
  for (int cycle = 0; cycle < 10; ++cycle) {
    const csf::TimePoint now = goals.clock().now();
    goals.put(SimulatedRobot{&source, 0});
    goals.tick();
    ASSERT_TRUE(goals.provided<GoalPercept>());
    const GoalPercept expected = reference.goals(0, now);
    const GoalPercept& got = goals.get<GoalPercept>();
    EXPECT_EQ(got.stamp, now);
    ASSERT_EQ(got.goals.size(), expected.goals.size());
    for (std::size_t i = 0; i < got.goals.size(); ++i) {
      EXPECT_EQ(got.goals[i].colour, expected.goals[i].colour);
      EXPECT_EQ(got.goals[i].bearing, expected.goals[i].bearing);  // bit-identical, noise included
      EXPECT_EQ(got.goals[i].bearing_variance, expected.goals[i].bearing_variance);
    }
    sightings += static_cast<int>(got.goals.size());
  }
  EXPECT_GT(sightings, 5);  // robot 0 faces the blue goal: seen in most cycles (5% misses)
}

TEST(SimGoalSensor, TellsTheEndsApartByColour) {
  WorldConfig config = two_robots();
  config.robots[0].pose = {-2.0, 0.0, 0.0};  // facing +x, the opponent (blue) goal
  World world(config);
  SensorSuite suite(world, SensorConfig::noise_free(), 2);
  SuiteSensorSource source(suite, 0);
  ComponentHarness goals(plugin().registry(), "SimGoalSensor");
  goals.put(SimulatedRobot{&source, 0});
  goals.tick();
  ASSERT_TRUE(goals.provided<GoalPercept>());
  {
    const GoalPercept& got = goals.get<GoalPercept>();
    ASSERT_EQ(got.goals.size(), 1u);  // not the yellow goal behind it
    EXPECT_EQ(got.goals[0].colour, GoalColour::blue);
    EXPECT_NEAR(got.goals[0].bearing, 0.0, 1e-6);
  }
  world.place_robot(0, {-2.0, 0.0, std::numbers::pi});  // facing −x, the own (yellow) goal
  goals.put(SimulatedRobot{&source, 0});
  goals.tick();
  const GoalPercept& got = goals.get<GoalPercept>();
  ASSERT_EQ(got.goals.size(), 1u);
  EXPECT_EQ(got.goals[0].colour, GoalColour::yellow);
  EXPECT_NEAR(got.goals[0].bearing, 0.0, 1e-6);
}

TEST(SimOdometry, FollowsADrivenRobot) {
  World world(two_robots());
  SensorSuite suite(world, SensorConfig::noise_free(), 3);
  SuiteSensorSource source(suite, 0);
  ComponentHarness odometry(plugin().registry(), "SimOdometry");
  world.set_command(0, {.v = 0.4, .omega = 0.3});
  for (int cycle = 0; cycle < 20; ++cycle) {
    world.step_cycle();
    odometry.put(SimulatedRobot{&source, 0});
    odometry.tick();
    ASSERT_TRUE(odometry.provided<Odometry>());
  }
  // Without noise the odometry frame is the world frame (it starts at the robot's pose).
  const auto truth = world.robot(0);
  const Odometry& got = odometry.get<Odometry>();
  EXPECT_GT(std::hypot(truth.pose.x + 1.5, truth.pose.y), 0.5);  // it did move
  EXPECT_NEAR(got.pose.x, truth.pose.x, 1e-3);
  EXPECT_NEAR(got.pose.y, truth.pose.y, 1e-3);
  EXPECT_NEAR(got.pose.theta, truth.pose.theta, 1e-3);
  EXPECT_NEAR(got.velocity.vx, truth.velocity.vx, 0.02);
  EXPECT_NEAR(got.velocity.omega, truth.velocity.omega, 0.02);
}

TEST(SimOdometry, GivesTheSuitesNoisyDeadReckoningBitForBit) {
  World world(two_robots()), reference_world(two_robots());
  SensorSuite suite(world, SensorConfig{}, 5), reference(reference_world, SensorConfig{}, 5);
  SuiteSensorSource source(suite, 0);
  ComponentHarness odometry(plugin().registry(), "SimOdometry");
  for (World* w : {&world, &reference_world}) w->set_command(0, {.v = 0.5, .omega = -0.2});
  for (int cycle = 0; cycle < 10; ++cycle) {
    world.step_cycle();
    reference_world.step_cycle();
    const csf::TimePoint now = odometry.clock().now();
    odometry.put(SimulatedRobot{&source, 0});
    odometry.tick();
    const Odometry expected = reference.odometry(0, now);
    const Odometry& got = odometry.get<Odometry>();
    EXPECT_EQ(got.stamp, now);
    EXPECT_EQ(got.pose.x, expected.pose.x);
    EXPECT_EQ(got.pose.y, expected.pose.y);
    EXPECT_EQ(got.pose.theta, expected.pose.theta);
    EXPECT_EQ(got.velocity.vx, expected.velocity.vx);
  }
}

TEST(SimSensors, WithoutALinkEachComponentThrowsAnErrorNamingItAndTheMissingInput) {
  for (const char* name : {"SimLaser", "SimBallSensor", "SimGoalSensor", "SimOdometry"}) {
    SCOPED_TRACE(name);
    ComponentHarness harness(plugin().registry(), name);
    harness.put(SimulatedRobot{});  // what a player sees when no host wrote the link
    try {
      harness.tick();
      FAIL() << "expected csf::Error";
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
      const std::string message = e.what();
      EXPECT_NE(message.find(std::string("'") + name + "'"), std::string::npos) << message;
      EXPECT_NE(message.find("csf.sim.SimulatedRobot"), std::string::npos) << message;
      EXPECT_NE(message.find("host"), std::string::npos) << message;
    }
    // Nothing half-written is left as this cycle's output.
    for (bool provided : {harness.provided<LaserScan>(), harness.provided<BallPercept>(),
                          harness.provided<GoalPercept>(), harness.provided<Odometry>()}) {
      EXPECT_FALSE(provided);
    }
  }
}

}  // namespace
