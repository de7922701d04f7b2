// The sensor suite as a whole: one seed gives identical outputs and each sensor's noise stream is
// independent of the others'; bad figures, unknown robots and bad mounts are named with the key,
// the value and the rule.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <csf/error.hpp>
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
using sim_test::robot_at;
using ::testing::HasSubstr;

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
