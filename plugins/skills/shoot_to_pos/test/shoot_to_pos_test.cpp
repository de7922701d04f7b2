// ShootToPos through the test kit, in a closed kinematic loop with a scripted ball: with the way
// to the goal open it kicks directly to the goal area; with a row of opponents across it, it
// plays the ball off the side wall (traced with the same reflection coefficient) past them;
// on the 2002 field, with no walls, it keeps the ball; it never kicks a ball it does not hold.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <csf/error.hpp>
#include <csf/fields/geometry_rebound.hpp>
#include <csf/fields/geometry_sight.hpp>
#include <csf/sim/world.hpp>
#include <csf/skills/ball_play/field_lines.hpp>
#include <csf/skills/ball_play/situation.hpp>
#include <csf/skills/ball_play/test/closed_loop.hpp>
#include <csf/testing/harness.hpp>

namespace {

namespace bp = csf::skills::ball_play;
using bp::test::ClosedLoop;
using bp::test::KickEvent;
using bp::test::ScriptedBall;
using csf::model::MotionCommand;
using csf::model::Pose2D;
using csf::testing::ComponentHarness;
using csf::testing::PluginUnderTest;

const PluginUnderTest& plugin() {
  static const PluginUnderTest p(CSF_SHOOT_TO_POS_PLUGIN);
  return p;
}

const Eigen::Vector2d kGoalCentre{4.5, 0.0};

// The kicked ball's way: straight, off the 2001 walls with k = 0.9 (the skill's default), as
// far as the kick rolls it (v² / 2 a_b).
csf::fields::ShotTrace trace(const KickEvent& kick) {
  const auto walls = bp::rebound_walls(csf::sim::Field::rules_2001());
  const double speed = kick.velocity.norm();
  return csf::fields::trace_shot(kick.from, kick.velocity, walls,
                                 speed * speed / (2 * ScriptedBall::kDeceleration), 1, 0.9);
}

double closest_to_goal(const csf::fields::ShotTrace& t) {
  double closest = std::numeric_limits<double>::infinity();
  for (const auto& leg : t.legs) {
    closest = std::min(closest, csf::fields::distance_to_segment(kGoalCentre, leg));
  }
  return closest;
}

bool passes(const csf::fields::ShotTrace& t, const std::vector<Pose2D>& opponents) {
  std::vector<csf::fields::Disc> discs;
  for (const Pose2D& o : opponents) discs.push_back({o.position(), bp::kRobotRadius});
  for (const auto& leg : t.legs) {
    if (!csf::fields::line_of_sight(leg.a, leg.b, discs, {}, 0.11).free) return false;
  }
  return true;
}

TEST(ShootToPos, WithTheWayOpenItKicksStraightToTheGoalArea) {
  ComponentHarness skill(plugin().registry(), "ShootToPos");
  const Pose2D start{1.0, 0.5, 0.2};
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start)};
  loop.run(40, true);
  ASSERT_EQ(loop.kicks(), 1u);
  const auto t = trace(loop.ball->kicks().front());
  RecordProperty("closest_to_goal", std::to_string(closest_to_goal(t)));
  EXPECT_LE(closest_to_goal(t), 1.0 + 0.2);
  // Straight there: the first leg, before any wall, passes the goal area.
  EXPECT_LE(csf::fields::distance_to_segment(kGoalCentre, t.legs.front()), 1.0 + 0.2);
}

TEST(ShootToPos, PlaysOffTheWallWhenTheDirectLinesAreBlocked) {
  ComponentHarness skill(plugin().registry(), "ShootToPos");
  const Pose2D start{0.0, 0.0, 0.0};
  const std::vector<Pose2D> row{
      {2.2, -1.6, 0.0}, {2.2, -0.95, 0.0}, {2.2, -0.3, 0.0}, {2.2, 0.35, 0.0}, {2.2, 1.0, 0.0}};
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start), row};
  loop.run(60, true);
  ASSERT_EQ(loop.kicks(), 1u);
  const KickEvent& kick = loop.ball->kicks().front();
  // Every direct line into the goal area is blocked: the test checks that first.
  std::vector<csf::fields::Disc> discs;
  for (const Pose2D& o : row) discs.push_back({o.position(), bp::kRobotRadius});
  for (double y = -1.0; y <= 1.0; y += 0.1) {
    ASSERT_FALSE(csf::fields::line_of_sight(kick.from, {3.5, y}, discs, {}, 0.11).free);
  }
  const auto t = trace(kick);
  RecordProperty("closest_to_goal", std::to_string(closest_to_goal(t)));
  RecordProperty("bounce_x", std::to_string(t.legs.front().b.x()));
  RecordProperty("bounce_y", std::to_string(t.legs.front().b.y()));
  RecordProperty("kick_cycle", kick.cycle);
  ASSERT_EQ(t.walls.size(), 1u);                           // off a wall
  EXPECT_NEAR(std::abs(t.legs.front().b.y()), 2.5, 1e-6);  // the side wall
  EXPECT_TRUE(passes(t, row));
  EXPECT_LE(closest_to_goal(t), 1.0 + 0.3);
  EXPECT_EQ(kick.strength, csf::model::Kick::strong);  // a long way for the ball
}

TEST(ShootToPos, WithoutWallsItKeepsTheBallWhenEveryLineIsBlocked) {
  ComponentHarness skill(plugin().registry(), "ShootToPos", {{"field", "2002"}});
  const Pose2D start{0.0, 0.0, 0.0};
  const std::vector<Pose2D> row{{2.2, -2.3, 0.0},  {2.2, -1.65, 0.0}, {2.2, -1.0, 0.0},
                                {2.2, -0.35, 0.0}, {2.2, 0.3, 0.0},   {2.2, 0.95, 0.0},
                                {2.2, 1.6, 0.0},   {2.2, 2.25, 0.0}};
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start), row};
  loop.run(30);
  EXPECT_EQ(loop.kicks(), 0u);
  EXPECT_TRUE(loop.ball->held());
}

TEST(ShootToPos, WithEveryLineBlockedItKicksAlongTheLeastBlockedOneWhenAsked) {
  ComponentHarness skill(plugin().registry(), "ShootToPos",
                         {{"field", "2002"}, {"when_blocked", "least_blocked"}});
  const Pose2D start{0.0, 0.0, 0.0};
  // A row as above, with a wider gap between the robots at y = -0.2 and y = 0.6 (0.8 m apart:
  // still too narrow for a free line, 0.84 m, but the least blocked).
  const std::vector<Pose2D> row{{2.2, -2.15, 0.0}, {2.2, -1.5, 0.0}, {2.2, -0.85, 0.0},
                                {2.2, -0.2, 0.0},  {2.2, 0.6, 0.0},  {2.2, 1.25, 0.0},
                                {2.2, 1.9, 0.0}};
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start), row};
  loop.run(30, true);
  ASSERT_EQ(loop.kicks(), 1u);
  const KickEvent& kick = loop.ball->kicks().front();
  // Forwards, through the widest gap: where the ball crosses the row, between -0.2 and 0.6.
  ASSERT_GT(kick.velocity.x(), 0.0);
  const double y = kick.from.y() + (2.2 - kick.from.x()) * kick.velocity.y() / kick.velocity.x();
  RecordProperty("crosses_row_at", std::to_string(y));
  EXPECT_GT(y, -0.2);
  EXPECT_LT(y, 0.6);
}

TEST(ShootToPos, NeverKicksABallItDoesNotHold) {
  ComponentHarness skill(plugin().registry(), "ShootToPos");
  ClosedLoop loop{skill, {0.0, 0.0, 0.0}, ScriptedBall({0.9, 0.0})};
  loop.run(20);
  for (const MotionCommand& c : loop.commands) EXPECT_EQ(c.kick, csf::model::Kick::none);
  ComponentHarness blind(plugin().registry(), "ShootToPos");
  ClosedLoop none{blind, {0.0, 0.0, 0.0}};
  EXPECT_NO_THROW(none.run(5));
  for (const MotionCommand& c : none.commands) {
    EXPECT_EQ(c.omega, 0.0);
    EXPECT_EQ(c.kick, csf::model::Kick::none);
  }
}

// The default rebound_k is the simulator's walls, measured: a ball rolling at 3 m/s into the
// side wall at grazing angles of 20 to 40 degrees leaves at angles that k = 0.9 predicts within
// 5 degrees. (The simulated wall's friction makes the true ratio grow with the angle, from 0.74
// at 20 degrees to 1.0 at 40: a linear k is the calibration, not billiard-perfect, and not exact.)
TEST(ShootToPos, ItsReflectionCoefficientIsTheSimulatedWalls) {
  for (double degrees : {20.0, 25.0, 30.0, 35.0, 40.0}) {
    const double in = degrees * std::numbers::pi / 180;
    csf::sim::World world(csf::sim::WorldConfig{});
    world.place_ball(-3.0, 1.5, 3.0 * std::cos(in), 3.0 * std::sin(in));
    double out = 0.0;
    for (int step = 0; step < 300 && out == 0.0; ++step) {
      world.step_once();
      if (world.ball().vy < 0.0) {  // rebounded: let the contact end, then read the direction
        for (int k = 0; k < 5; ++k) world.step_once();
        out = std::atan2(-world.ball().vy, world.ball().vx);
      }
    }
    RecordProperty("k_at_" + std::to_string(static_cast<int>(degrees)), std::to_string(out / in));
    EXPECT_NEAR(0.9 * in, out, 5.0 * std::numbers::pi / 180) << degrees << " degrees in";
  }
}

TEST(ShootToPos, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "ShootToPos", {{"target_distance", 0.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "ShootToPos", {{"rebound_k", 3.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "ShootToPos", {{"when_blocked", "push"}}),
               csf::Error);
}

}  // namespace
