// TurnBall through the test kit, in a closed kinematic loop with the ball held while the
// flippers are closed: it ends facing the opponent goal without ever pulling the ball out of
// the mouth, keeps the ball off the wall it starts facing, and keeps still without the ball.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <csf/error.hpp>
#include <csf/skills/ball_play/test/closed_loop.hpp>
#include <csf/testing/harness.hpp>

namespace {

namespace bp = csf::skills::ball_play;
using bp::test::ClosedLoop;
using bp::test::kPeriod;
using bp::test::ScriptedBall;
using csf::model::MotionCommand;
using csf::model::Pose2D;
using csf::testing::ComponentHarness;
using csf::testing::PluginUnderTest;

const PluginUnderTest& plugin() {
  static const PluginUnderTest p(CSF_TURN_BALL_PLUGIN);
  return p;
}

// The test's own figure for when the ball leaves the mouth: pulled forwards harder than
// 1.5 m/s² by the turn (ω² · 0.335 m, the held ball's centre ahead of the robot's) plus the
// braking.
constexpr double kBallAhead = 0.335;
constexpr double kHoldAcceleration = 1.5;

double largest_pull(const std::vector<MotionCommand>& commands) {
  double largest = 0.0;
  double v = 0.0;
  for (const MotionCommand& c : commands) {
    largest =
        std::max(largest, c.omega * c.omega * kBallAhead + std::max(0.0, (v - c.v) / kPeriod));
    v = c.v;
  }
  return largest;
}

double goal_error(const Pose2D& p) {
  return csf::model::normalize_angle(std::atan2(-p.y, 4.5 - p.x) - p.theta);
}

TEST(TurnBall, TurnsFromTheOwnGoalToTheOpponentGoalKeepingTheBall) {
  ComponentHarness skill(plugin().registry(), "TurnBall");
  const Pose2D start{-1.0, 0.5, std::numbers::pi};  // facing the own goal
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start)};
  loop.run(60);
  EXPECT_LT(std::abs(goal_error(loop.pose)), 0.1);
  EXPECT_TRUE(loop.ball->held());
  EXPECT_EQ(loop.kicks(), 0u);
  EXPECT_LE(largest_pull(loop.commands), kHoldAcceleration + 1e-9);
  double fastest = 0.0, slowest_while_turning = 1e9;
  int turning = 0;
  for (const MotionCommand& c : loop.commands) {
    EXPECT_EQ(c.flippers, csf::model::Flippers::closed);
    fastest = std::max(fastest, std::abs(c.omega));
    if (std::abs(c.omega) > 0.5) {
      ++turning;
      slowest_while_turning = std::min(slowest_while_turning, c.v);
    }
  }
  RecordProperty("largest_pull", std::to_string(largest_pull(loop.commands)));
  RecordProperty("cycles_turning", turning);
  RecordProperty("slowest_while_turning", std::to_string(slowest_while_turning));
  RecordProperty("moved", std::to_string(std::hypot(loop.pose.x - start.x, loop.pose.y - start.y)));
  EXPECT_LE(fastest, 1.5 + 1e-9);
  EXPECT_GT(fastest, 1.0);                 // it does turn briskly,
  EXPECT_GT(slowest_while_turning, 0.05);  // on a curve, moving on while it turns
  EXPECT_LT(turning, 30);                  // about half a turn in 2-3 s
  // Once facing the goal it stops and stays.
  EXPECT_LT(std::abs(loop.commands.back().omega), 1e-9);
  EXPECT_LT(std::abs(loop.commands.back().v), 1e-9);
}

TEST(TurnBall, KeepsTheBallOffTheWallItStartsFacing) {
  ComponentHarness skill(plugin().registry(), "TurnBall");
  const Pose2D start{0.0, 2.0, std::numbers::pi / 2};  // ball 0.165 m from the +y wall
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start)};
  double closest = 1e9;
  loop.script = [&](int, ClosedLoop& l) {
    closest = std::min(closest, 2.5 - l.ball->position().y());
  };
  loop.run(50);
  EXPECT_LT(std::abs(goal_error(loop.pose)), 0.1);
  EXPECT_TRUE(loop.ball->held());
  RecordProperty("closest_ball_to_wall", std::to_string(closest));
  EXPECT_GT(closest, 0.11 + 0.03);              // the ball's edge never touches the wall
  EXPECT_LT(loop.commands.front().omega, 0.0);  // clockwise: the short way, away from the wall
  EXPECT_LE(largest_pull(loop.commands), kHoldAcceleration + 1e-9);
}

TEST(TurnBall, ALargerTurnRateIsStillBoundedByTheBall) {
  // Asked for 3 rad/s it turns only as fast as keeps the ball (ω² · 0.335 m ≤ 1.5 m/s²).
  ComponentHarness skill(plugin().registry(), "TurnBall", {{"max_omega", 3.0}});
  const Pose2D start{1.0, -1.0, -2.5};
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start)};
  loop.run(50);
  EXPECT_LT(std::abs(goal_error(loop.pose)), 0.1);
  EXPECT_LE(largest_pull(loop.commands), kHoldAcceleration + 1e-9);
  double fastest = 0.0;
  for (const MotionCommand& c : loop.commands) fastest = std::max(fastest, std::abs(c.omega));
  RecordProperty("fastest_turn", std::to_string(fastest));
  EXPECT_LT(fastest, 2.2);  // sqrt(1.5 / 0.335) = 2.12 rad/s
}

TEST(TurnBall, FacingTheGoalAlreadyItKeepsStill) {
  ComponentHarness skill(plugin().registry(), "TurnBall");
  const Pose2D start{1.0, 0.0, 0.05};
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start)};
  loop.run(10);
  EXPECT_LT(std::hypot(loop.pose.x - start.x, loop.pose.y - start.y), 1e-9);
  EXPECT_NEAR(loop.pose.theta, start.theta, 1e-9);
}

TEST(TurnBall, WithoutTheBallInItsMouthItKeepsStill) {
  ComponentHarness skill(plugin().registry(), "TurnBall");
  const Pose2D start{1.0, 0.0, std::numbers::pi};
  ClosedLoop away{skill, start, ScriptedBall({0.0, 0.0})};  // a metre ahead
  away.run(10);
  ComponentHarness blind(plugin().registry(), "TurnBall");
  ClosedLoop none{blind, start};  // the ball is not known
  EXPECT_NO_THROW(none.run(10));
  for (const ClosedLoop* l : {&away, &none}) {
    EXPECT_LT(std::hypot(l->pose.x - start.x, l->pose.y - start.y), 1e-9);
    EXPECT_NEAR(l->pose.theta, start.theta, 1e-9);
  }
}

TEST(TurnBall, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "TurnBall", {{"max_omega", 0.0}}), csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "TurnBall", {{"forward_speed", 1.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "TurnBall", {{"heading_tolerance", 2.0}}),
               csf::Error);
}

}  // namespace
