// BumpShootOffense and BumpShootDefense through the test kit, in a closed kinematic loop with a
// scripted ball that a robot's front knocks forwards: lined up, the robot hits the ball at speed
// (flippers open, no stop to capture it) into the free side of the goal; from the wrong side of
// the ball it goes round it first and never knocks it towards its own goal; in defence the ball
// goes away from the own goal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <csf/error.hpp>
#include <csf/fields/geometry_sight.hpp>
#include <csf/sim/field.hpp>
#include <csf/skills/ball_play/situation.hpp>
#include <csf/skills/ball_play/test/closed_loop.hpp>
#include <csf/testing/harness.hpp>

namespace {

namespace bp = csf::skills::ball_play;
using bp::test::ClosedLoop;
using bp::test::ScriptedBall;
using csf::model::MotionCommand;
using csf::model::Pose2D;
using csf::testing::ComponentHarness;
using csf::testing::PluginUnderTest;

const PluginUnderTest& plugin() {
  static const PluginUnderTest p(CSF_BUMP_SHOOT_PLUGIN);
  return p;
}

struct Hit {
  int cycle = -1;            // when the ball first moved
  double robot_speed = 0.0;  // m/s commanded then
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // the ball's, a cycle after
  bool pushed_backwards = false;  // the ball ever moved towards the own goal (−x)
};

Hit race(ClosedLoop& loop, int cycles) {
  Hit h;
  for (int k = 0; k < cycles; ++k) {
    loop.run(1);
    const Eigen::Vector2d v = loop.ball->velocity();
    if (v.x() < -1e-9) h.pushed_backwards = true;
    if (h.cycle < 0 && v.norm() > 1e-9) {
      h.cycle = k;
      h.robot_speed = loop.commands.back().v;
      h.from = loop.ball->position();
      h.velocity = v;
    }
    EXPECT_EQ(loop.commands.back().flippers, csf::model::Flippers::open) << "cycle " << k;
  }
  return h;
}

double goal_line_y(const Hit& h) {
  return h.from.y() + (4.5 - h.from.x()) / h.velocity.x() * h.velocity.y();
}

TEST(BumpShootOffense, RushesAtTheBallAndHitsItPastTheGoalkeeper) {
  ComponentHarness skill(plugin().registry(), "BumpShootOffense");
  const Pose2D keeper{4.15, 0.45, std::numbers::pi};
  const Pose2D racer{3.3, 0.95, -2.0};  // the opponent racing for the ball
  ClosedLoop loop{skill, {1.8, 0.0, 0.0}, ScriptedBall({3.0, 0.1}), {keeper, racer}};
  const Hit h = race(loop, 30);
  ASSERT_GE(h.cycle, 0);
  RecordProperty("hit_cycle", h.cycle);
  RecordProperty("robot_speed_at_hit", std::to_string(h.robot_speed));
  RecordProperty("ball_speed", std::to_string(h.velocity.norm()));
  RecordProperty("goal_line_y", std::to_string(goal_line_y(h)));
  EXPECT_LT(h.cycle, 15);                       // 1.2 m to the ball in under 1.5 s
  EXPECT_GT(h.robot_speed, 0.8);                // hit at speed: no stop to capture it
  EXPECT_GT(h.velocity.norm(), h.robot_speed);  // knocked away, faster than the robot: not carried
  EXPECT_GT(h.velocity.x(), 0.0);
  const double y = goal_line_y(h);
  EXPECT_GT(y, -1.0 + 0.11);  // into the goal,
  EXPECT_LT(y, 1.0 - 0.11);
  const std::vector<csf::fields::Disc> discs{{keeper.position(), bp::kRobotRadius}};
  EXPECT_TRUE(csf::fields::line_of_sight(h.from, {4.5, y}, discs, {}, 0.11).free);  // past it
  EXPECT_FALSE(loop.ball->held());
}

TEST(BumpShootOffense, FromTheWrongSideItGoesRoundTheBallFirst) {
  ComponentHarness skill(plugin().registry(), "BumpShootOffense");
  ClosedLoop loop{skill, {3.4, 0.05, std::numbers::pi}, ScriptedBall({2.5, 0.0})};
  const Hit h = race(loop, 80);
  ASSERT_GE(h.cycle, 0);
  RecordProperty("hit_cycle", h.cycle);
  EXPECT_FALSE(h.pushed_backwards);
  EXPECT_GT(h.velocity.x(), 0.5);
  EXPECT_LT(std::abs(goal_line_y(h)), 1.0 - 0.11);
}

TEST(BumpShootDefense, HitsTheBallAwayFromTheOwnGoal) {
  ComponentHarness skill(plugin().registry(), "BumpShootDefense");
  const Eigen::Vector2d own_goal{-4.5, 0.0};
  const Eigen::Vector2d ball{-3.0, 0.8};
  ClosedLoop loop{skill, {-3.9, 0.2, 0.5}, ScriptedBall(ball), {{-2.6, 1.3, -2.5}}};
  const Hit h = race(loop, 40);
  ASSERT_GE(h.cycle, 0);
  RecordProperty("hit_cycle", h.cycle);
  RecordProperty("ball_vx", std::to_string(h.velocity.x()));
  RecordProperty("ball_vy", std::to_string(h.velocity.y()));
  EXPECT_GT(h.velocity.x(), 0.5);  // towards the opponent half
  EXPECT_GT(h.velocity.dot(ball - own_goal), 0.0);
  EXPECT_GT((loop.ball->position() - own_goal).norm(), (ball - own_goal).norm() + 1.0);
}

TEST(BumpShootDefense, ABallAtTheOwnGoalLineDoesNotDrawItIntoTheGoal) {
  // Behind a ball lying at the goal line, on the way to clear it, the staging point is inside
  // the goal. In matches a player drove there and stuck. It must stay on the playing area.
  ComponentHarness skill(plugin().registry(), "BumpShootDefense");
  ClosedLoop loop{skill, {-3.2, 1.4, -2.6}, ScriptedBall({-4.35, 0.6})};
  loop.run(60);
  double x_min = 1e9;
  for (const Pose2D& p : loop.poses) x_min = std::min(x_min, p.x);
  RecordProperty("x_min", std::to_string(x_min));
  EXPECT_GT(x_min, -4.5 + 0.25);  // its centre a body radius (0.31) clear, less the approach
}

TEST(BumpShootDefense, ABallInTheOwnPenaltyAreaIsLeftToTheKeeper) {
  // The defender waits outside the area (x = -3.5 + 0.31 + 0.3), level with the ball,
  // instead of boxing itself in between keeper, goal and opponents for 10 s.
  ComponentHarness skill(plugin().registry(), "BumpShootDefense");
  ClosedLoop loop{skill, {-2.4, 1.0, 3.0}, ScriptedBall({-4.0, 0.3})};
  loop.run(80);
  const csf::sim::Rect area = csf::sim::Field::rules_2001().penalty_area(csf::sim::End::own);
  for (const Pose2D& p : loop.poses) {
    EXPECT_FALSE(area.contains(p.position(), 0.31)) << p.x << ", " << p.y;  // no part in it
  }
  EXPECT_NEAR(loop.pose.x, -2.89, 0.1);
  EXPECT_NEAR(loop.pose.y, 0.3, 0.3);
  EXPECT_LT(loop.ball->velocity().norm(), 1e-9);  // never touched
}

TEST(BumpShootDefense, BehindABallJustOutsideTheOwnPenaltyAreaItStaysOutOfTheArea) {
  // The staging point behind a ball 0.4 m in front of the own area lies in the area; there
  // opponents pushed the defender deeper in and it broke the 10-seconds rule (match logs). It
  // keeps its body out of the area and does not push the ball towards its goal.
  ComponentHarness skill(plugin().registry(), "BumpShootDefense");
  ClosedLoop loop{skill, {-1.8, 0.4, 3.0}, ScriptedBall({-3.1, 0.6})};
  loop.run(80);
  const csf::sim::Rect area = csf::sim::Field::rules_2001().penalty_area(csf::sim::End::own);
  double closest = 1e9;
  for (const Pose2D& p : loop.poses) {
    EXPECT_FALSE(area.contains(p.position(), 0.31)) << p.x << ", " << p.y;  // no part in it
    closest = std::min(closest, std::hypot(p.x + 3.1, p.y - 0.6));
  }
  EXPECT_GE(loop.ball->velocity().x(), 0.0);  // not pushed towards the own goal
  EXPECT_LT(closest, 0.8);                    // it did come to the ball, beside it
}

TEST(BumpShootDefense, ToABallInTheCornerByTheOwnGoalLineItGoesRoundThePenaltyArea) {
  // The ball beside the area (|y| > 1.5) at the goal line: the staging point is beside the area
  // too, and the straight way there from in front of the goal crosses the area.
  ComponentHarness skill(plugin().registry(), "BumpShootDefense");
  ClosedLoop loop{skill, {-2.9, 0.0, 3.0}, ScriptedBall({-4.35, 2.3})};
  loop.run(100);
  const csf::sim::Rect area = csf::sim::Field::rules_2001().penalty_area(csf::sim::End::own);
  double closest = 1e9;
  for (const Pose2D& p : loop.poses) {
    EXPECT_FALSE(area.contains(p.position(), 0.31)) << p.x << ", " << p.y;  // no part in it
    closest = std::min(closest, std::hypot(p.x + 4.35, p.y - 2.3));
  }
  EXPECT_LT(closest, 0.6);  // it got to the ball
}

TEST(BumpShootDefense, OverlappingTheOwnPenaltyAreasEdgeItGetsOutRatherThanIn) {
  // Centre outside the area, the body over its edge (often pushed there): the staging point
  // behind the ball lies in the area, but it moves out, beside the ball.
  ComponentHarness skill(plugin().registry(), "BumpShootDefense");
  ClosedLoop loop{skill, {-3.35, 0.3, -1.57}, ScriptedBall({-3.0, -0.6})};
  loop.run(30);
  const csf::sim::Rect area = csf::sim::Field::rules_2001().penalty_area(csf::sim::End::own);
  for (const Pose2D& p : loop.poses)
    EXPECT_FALSE(area.contains(p.position())) << p.x << ", " << p.y;
  EXPECT_FALSE(area.contains(loop.pose.position(), 0.31)) << loop.pose.x << ", " << loop.pose.y;
}

TEST(BumpShootDefense, WithoutABallItStops) {
  for (const char* name : {"BumpShootOffense", "BumpShootDefense"}) {
    ComponentHarness skill(plugin().registry(), name);
    ClosedLoop loop{skill, {0.0, 0.0, 0.0}};
    EXPECT_NO_THROW(loop.run(5));
    for (const MotionCommand& c : loop.commands) {
      EXPECT_EQ(c.v, 0.0);
      EXPECT_EQ(c.omega, 0.0);
      EXPECT_EQ(c.kick, csf::model::Kick::none);
    }
  }
}

TEST(BumpShootOffense, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "BumpShootOffense", {{"max_speed", 5.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "BumpShootDefense", {{"align_angle", 2.0}}),
               csf::Error);
}

}  // namespace
