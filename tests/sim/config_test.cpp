// Bad configurations and calls get one clear csf::Error(config_invalid) that names the robot or
// key and the value — never a crash, never a silently clamped figure.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include <csf/error.hpp>
#include <csf/sim/world.hpp>

#include "sim/sim_test_support.hpp"

namespace {

using csf::sim::World;
using csf::sim::WorldConfig;
using sim_test::robot_at;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid) << e.what();
    return e.what();
  }
  return "no error";
}

WorldConfig with_robots(std::initializer_list<csf::sim::RobotConfig> robots) {
  WorldConfig c;
  c.robots = robots;
  return c;
}

TEST(Config, ARobotOutsideTheFieldIsNamedWithItsPose) {
  EXPECT_EQ(error_of([] { World w(with_robots({robot_at("own-1", 6.0, 0.5, 0.0)})); }),
            "robot 0 'own-1': pose (6, 0.5) is outside the field (x in [-4.5, 4.5], y in [-2.5, "
            "2.5] m, or inside a goal)");
  EXPECT_EQ(error_of([] { World w(with_robots({robot_at("own-1", 0.0, 2.4, 0.0)})); }),
            "robot 0 'own-1': pose (0, 2.4, 0) puts its footprint into a wall");
  csf::sim::WorldConfig poles;
  poles.field = csf::sim::Field::rules_2002();
  poles.robots = {robot_at("keeper", 4.55, 2.55, 0.0)};
  EXPECT_EQ(error_of([&] { World w(poles); }),
            "robot 0 'keeper': pose (4.55, 2.55, 0) puts its footprint into a pole");
}

TEST(Config, OverlappingRobotsNameBoth) {
  EXPECT_EQ(error_of([] {
              World w(with_robots(
                  {robot_at("own-1", -2.0, 0.0, 0.0), robot_at("own-2", -1.7, 0.2, 0.0)}));
            }),
            "robot 1 'own-2': pose (-1.7, 0.2, 0) overlaps robot 0 'own-1' at (-2, 0)");
  World w(with_robots({robot_at("", -2.0, 0.0, 0.0), robot_at("", 2.0, 0.0, 0.0)}));
  EXPECT_EQ(error_of([&] {
              w.place_robot(1, {-2.2, 0.3, 1.0});
            }),
            "robot 1: pose (-2.2, 0.3, 1) overlaps robot 0 at (-2, 0)");
  EXPECT_EQ(error_of([&] {
              w.place_robot(0, {0.1, 0.0, 0.0});
            }),
            "robot 0: pose (0.1, 0, 0) overlaps the ball at (0, 0)");
  EXPECT_EQ(w.robot(1).pose.x, 2.0f);  // a refused placement changes nothing
}

TEST(Config, BadRobotFiguresNameTheKeyAndTheValue) {
  auto robot_error = [](const std::function<void(csf::sim::RobotConfig&)>& edit) {
    csf::sim::RobotConfig rc = robot_at("opp-3", 2.0, 0.0, 3.14);
    edit(rc);
    return error_of([&] { World w(with_robots({rc})); });
  };
  EXPECT_EQ(robot_error([](auto& r) { r.limits.max_speed = -1.0; }),
            "robot 0 'opp-3': limits.max_speed = -1 must be a positive finite number");
  EXPECT_EQ(robot_error([](auto& r) { r.pose.theta = std::nan(""); }),
            "robot 0 'opp-3': pose.theta = nan must be finite");
  EXPECT_EQ(robot_error([](auto& r) { r.length = 0.5, r.width = 0.5; }),
            "robot 0 'opp-3': footprint (body and lowered flippers, m²) = 0.256 exceeds the rules' "
            "2000 cm² "
            "(0.2 m²)");
  EXPECT_EQ(robot_error([](auto& r) { r.flippers.mouth_width = 0.2; }),
            "robot 0 'opp-3': flippers.mouth_width = 0.2 must exceed the ball diameter 0.22 m");
  EXPECT_EQ(robot_error([](auto& r) { r.ball_contact.restitution = 1.5; }),
            "robot 0 'opp-3': ball_contact.restitution = 1.5 must lie in [0, 1]");
  EXPECT_EQ(
      robot_error([](auto& r) { r.kicker.strong_speed = INFINITY; }),
      "robot 0 'opp-3': kicker.strong_speed = inf must be a non-negative finite number (m/s)");
}

TEST(Config, BadWorldFiguresNameTheKeyAndTheValue) {
  auto world_error = [](const std::function<void(WorldConfig&)>& edit) {
    WorldConfig c;
    edit(c);
    return error_of([&] { World w(c); });
  };
  EXPECT_EQ(world_error([](auto& c) { c.physics_step_s = 0.0; }),
            "physics_step_s = 0 must lie in (0, 0.05] s");
  EXPECT_EQ(world_error([](auto& c) { c.control_period_s = 0.105; }),
            "control_period_s = 0.105 must be a whole number of physics steps of 0.01 s");
  EXPECT_EQ(world_error([](auto& c) { c.walls.restitution = -0.1; }),
            "walls.restitution = -0.1 must lie in [0, 1]");
  EXPECT_EQ(world_error([](auto& c) { c.ball.mass = 0.0; }),
            "ball.mass = 0 must be a positive finite number");
  EXPECT_EQ(world_error([](auto& c) { c.field.goal_width = 6.0; }),
            "field.goal_width = 6 must be less than field.width = 5");
  EXPECT_EQ(world_error([](auto& c) {
              c.ball_position = {0.0, 2.45};
            }),
            "ball position (0, 2.45) is inside a wall or pole");
  EXPECT_EQ(world_error([](auto& c) {
              c.ball_position = {9.0, 0.0};
            }),
            "ball position (9, 0) is outside the field");
}

TEST(Config, BadCallsAreRefused) {
  World w(with_robots({robot_at("own-1", -2.0, 0.0, 0.0)}));
  EXPECT_EQ(error_of([&] { w.set_command(0, {.v = std::nan("")}); }),
            "robot 0 'own-1': command v = nan must be finite");
  EXPECT_EQ(error_of([&] { w.set_command(3, {}); }),
            "robot 3 does not exist (the world has 1 robots)");
  EXPECT_EQ(error_of([&] { w.step(0.015); }),
            "step(0.015 s) must be a non-negative whole number of physics steps of 0.01 s");
  EXPECT_EQ(error_of([&] { w.place_ball(-2.0, 0.1); }),
            "ball position (-2, 0.1) is inside robot 0 'own-1'");
  EXPECT_EQ(error_of([&] { w.place_ball(1.0, 0.0, INFINITY, 0.0); }),
            "ball velocity (inf, 0) must be finite");
  EXPECT_EQ(w.steps(), 0);
}

}  // namespace
