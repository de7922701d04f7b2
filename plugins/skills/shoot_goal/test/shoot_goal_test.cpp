// ShootGoal through the test kit, in a closed kinematic loop with a scripted ball: with the
// goalkeeper covering one side it turns to the other and kicks there, only once aligned; it
// does not kick a ball that is not in its mouth, into a blocked goal, or without a ball.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <csf/error.hpp>
#include <csf/fields/geometry_goal.hpp>
#include <csf/fields/geometry_sight.hpp>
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

constexpr double kBallRadius = 0.11;

const PluginUnderTest& plugin() {
  static const PluginUnderTest p(CSF_SHOOT_GOAL_PLUGIN);
  return p;
}

const csf::fields::GoalMouth kGoal{{4.5, -1.0}, {4.5, 1.0}};

// Where the kicked ball crosses the goal line (x = 4.5), from its start and velocity.
double goal_line_y(const KickEvent& kick) {
  const double t = (4.5 - kick.from.x()) / kick.velocity.x();
  return kick.from.y() + t * kick.velocity.y();
}

TEST(ShootGoal, KicksIntoTheSideTheGoalkeeperLeavesFree) {
  ComponentHarness skill(plugin().registry(), "ShootGoal");
  const Pose2D start{2.8, 0.2, 0.1};
  const Pose2D keeper{4.1, 0.45, std::numbers::pi};  // covers the left half of the mouth
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start), {keeper}};
  loop.run(60, true);
  ASSERT_EQ(loop.kicks(), 1u);
  const KickEvent& kick = loop.ball->kicks().front();
  // The free part as the ball saw it when kicked: the right side, past the goalkeeper.
  const std::vector<csf::fields::Disc> discs{{keeper.position(), bp::kRobotRadius}};
  const auto view = csf::fields::free_goal_intervals(kick.from, kGoal, discs, kBallRadius);
  ASSERT_TRUE(view.widest);
  const double y = goal_line_y(kick);
  EXPECT_LT(y, view.widest->end_point.y() - 0.05);  // inside the free part with room to spare
  EXPECT_GT(y, view.widest->start_point.y() + 0.05);
  EXPECT_NEAR(y, view.widest->centre_point.y(), 0.1);
  RecordProperty("kick_cycle", kick.cycle);
  RecordProperty("goal_line_y", std::to_string(y));
  RecordProperty("free_from", std::to_string(view.widest->start_point.y()));
  RecordProperty("free_to", std::to_string(view.widest->end_point.y()));
  EXPECT_LT(y, 0.0);  // the right side: the goalkeeper stands left
  // The ball's whole body passes the goalkeeper.
  const auto sight = csf::fields::line_of_sight(kick.from, {4.5, y}, discs, {}, kBallRadius);
  EXPECT_TRUE(sight.free);
  EXPECT_EQ(kick.strength, csf::model::Kick::strong);
  EXPECT_LT(std::abs(kick.omega), 1e-9);  // it stopped turning for the kick
  // It had to turn first: right, towards the free side, and no kick until then.
  EXPECT_GT(kick.cycle, 2);
  EXPECT_LT(loop.commands.front().omega, 0.0);
  for (std::size_t k = 0; k + 1 < loop.commands.size(); ++k) {
    EXPECT_EQ(loop.commands[k].kick, csf::model::Kick::none) << "cycle " << k;
    EXPECT_LE(std::abs(loop.commands[k].omega), 1.5 + 1e-9);
    EXPECT_EQ(loop.commands[k].flippers, csf::model::Flippers::closed);
  }
}

TEST(ShootGoal, NeverKicksWhileMisaligned) {
  ComponentHarness skill(plugin().registry(), "ShootGoal", {{"aim_tolerance", 0.03}});
  const Pose2D start{3.0, -0.6, 0.9};  // 40 degrees off to the left of the goal
  const Pose2D keeper{4.2, -0.3, std::numbers::pi};
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start), {keeper}};
  loop.run(80, true);
  ASSERT_EQ(loop.kicks(), 1u);
  const KickEvent& kick = loop.ball->kicks().front();
  const std::vector<csf::fields::Disc> discs{{keeper.position(), bp::kRobotRadius}};
  const auto view = csf::fields::free_goal_intervals(kick.from, kGoal, discs, kBallRadius);
  ASSERT_TRUE(view.widest);
  const double aim = std::atan2(view.widest->centre_point.y() - kick.robot.y,
                                view.widest->centre_point.x() - kick.robot.x);
  EXPECT_LE(std::abs(csf::model::normalize_angle(kick.robot.theta - aim)), 0.03 + 1e-9);
  const double y = goal_line_y(kick);
  EXPECT_GT(y, view.widest->start_point.y());
  EXPECT_LT(y, view.widest->end_point.y());
}

TEST(ShootGoal, DoesNotKickABallThatIsNotInItsMouth) {
  ComponentHarness skill(plugin().registry(), "ShootGoal");
  const Pose2D start{2.8, 0.0, 0.0};
  ClosedLoop loop{skill, start, ScriptedBall({3.6, 0.0})};  // 0.8 m ahead, free
  loop.run(30);
  for (const MotionCommand& c : loop.commands) EXPECT_EQ(c.kick, csf::model::Kick::none);
  EXPECT_EQ(loop.kicks(), 0u);
}

TEST(ShootGoal, HoldsTheBallWhenTheGoalIsBlocked) {
  ComponentHarness skill(plugin().registry(), "ShootGoal");
  const Pose2D start{2.5, 0.0, 0.0};
  const std::vector<Pose2D> wall{{3.5, -0.55, 0.0}, {3.5, 0.0, 0.0}, {3.5, 0.55, 0.0}};
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start), wall};
  loop.run(30);
  EXPECT_EQ(loop.kicks(), 0u);
  EXPECT_TRUE(loop.ball->held());
  EXPECT_NEAR(loop.pose.theta, 0.0, 1e-9);  // it waits: no turning to nowhere
}

TEST(ShootGoal, WithoutABallItStandsStill) {
  ComponentHarness skill(plugin().registry(), "ShootGoal");
  ClosedLoop loop{skill, {2.8, 0.0, 0.0}};
  EXPECT_NO_THROW(loop.run(10));
  for (const MotionCommand& c : loop.commands) {
    EXPECT_EQ(c.v, 0.0);
    EXPECT_EQ(c.omega, 0.0);
    EXPECT_EQ(c.kick, csf::model::Kick::none);
  }
}

TEST(ShootGoal, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "ShootGoal", {{"max_omega", 9.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "ShootGoal", {{"aim_tolerance", 0.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "ShootGoal", {{"kick", "weak"}}), csf::Error);
}

}  // namespace
