// TurnAwayBall through the test kit, in a closed kinematic loop with a scripted ball: pressed by
// an opponent or a wall it spins away at its turn speed, the way that swings the ball away from
// the threat, and releases the ball away from it and not towards the own goal.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <csf/error.hpp>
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

const PluginUnderTest& plugin() {
  static const PluginUnderTest p(CSF_TURN_AWAY_BALL_PLUGIN);
  return p;
}

TEST(TurnAwayBall, DeclaresItsTurnSpeedAsTheNetworkWritesIt) {
  // field_player.ebn: turn_speed = 360 deg/s, which csf lint matches against an angular speed.
  const csf::ParameterSpec* p = plugin().spec("TurnAwayBall").find_parameter("turn_speed");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->unit, "rad/s");
  EXPECT_NEAR(std::get<double>(p->default_value), 2 * std::numbers::pi, 1e-12);
  EXPECT_NO_THROW(ComponentHarness(plugin().registry(), "TurnAwayBall",
                                   {{"turn_speed", 2 * std::numbers::pi}}));
}

TEST(TurnAwayBall, SpinsAwayFromAnOpponentInFrontLeftAndReleasesTheBall) {
  ComponentHarness skill(plugin().registry(), "TurnAwayBall");
  const Pose2D start{1.0, 0.0, 0.0};
  const Pose2D opponent{1.5, 0.45, std::numbers::pi};  // 0.67 m away, front left
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start), {opponent}};
  loop.run(10);
  ASSERT_EQ(loop.kicks(), 1u);
  const KickEvent& kick = loop.ball->kicks().front();
  RecordProperty("kick_cycle", kick.cycle);
  RecordProperty("turned", std::to_string(kick.robot.theta));
  EXPECT_LE(kick.cycle, 3);  // a quick turn: a quarter turn and more in a few cycles
  EXPECT_NEAR(loop.commands.front().omega, -2 * std::numbers::pi, 1e-9);  // clockwise, full speed
  // Released away from the opponent, past it, and not backwards into the own half's goal.
  EXPECT_GT(kick.velocity.dot(kick.from - opponent.position()), 0.0);
  const std::vector<csf::fields::Disc> discs{{opponent.position(), bp::kRobotRadius}};
  EXPECT_TRUE(
      csf::fields::line_of_sight(kick.from, kick.from + 2.0 * kick.velocity, discs, {}, 0.11).free);
  EXPECT_LT(kick.velocity.y(), 0.0);
  EXPECT_EQ(loop.commands[static_cast<std::size_t>(kick.cycle)].flippers,
            csf::model::Flippers::open);
  // Afterwards it stands with the flippers open: the ball is not caught again.
  for (std::size_t k = static_cast<std::size_t>(kick.cycle) + 1; k < loop.commands.size(); ++k) {
    EXPECT_EQ(loop.commands[k].kick, csf::model::Kick::none);
    EXPECT_EQ(loop.commands[k].omega, 0.0);
    EXPECT_EQ(loop.commands[k].flippers, csf::model::Flippers::open);
  }
}

TEST(TurnAwayBall, TurnsAwayFromTheWallItFacesTowardsTheOpponentHalf) {
  ComponentHarness skill(plugin().registry(), "TurnAwayBall");
  const Pose2D start{0.0, 2.1, std::numbers::pi / 2 - 0.3};  // 0.4 m from the +y wall, facing it
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start)};
  loop.run(10);
  ASSERT_EQ(loop.kicks(), 1u);
  const KickEvent& kick = loop.ball->kicks().front();
  EXPECT_LT(loop.commands.front().omega, 0.0);  // clockwise: the ball swings off the wall
  EXPECT_LT(kick.velocity.y(), 0.0);            // away from the wall
  EXPECT_GT(kick.velocity.x(), 0.0);            // and forwards
}

TEST(TurnAwayBall, InTheOwnCornerTheBallGoesForwardsNotIntoTheOwnGoal) {
  ComponentHarness skill(plugin().registry(), "TurnAwayBall");
  const Pose2D start{-4.1, -1.4, -2.4};  // facing the own goal line beside the own goal
  const Pose2D opponent{-4.0, -0.75, 0.0};
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start), {opponent}};
  loop.run(10);
  ASSERT_EQ(loop.kicks(), 1u);
  const KickEvent& kick = loop.ball->kicks().front();
  EXPECT_GT(kick.velocity.x(), 0.0);
  EXPECT_GT(kick.velocity.dot(kick.from - opponent.position()), 0.0);
}

TEST(TurnAwayBall, WithoutTheBallItNeitherTurnsNorKicks) {
  ComponentHarness skill(plugin().registry(), "TurnAwayBall");
  const Pose2D start{0.0, 2.1, std::numbers::pi / 2};
  ClosedLoop none{skill, start};
  EXPECT_NO_THROW(none.run(5));
  ComponentHarness other(plugin().registry(), "TurnAwayBall");
  ClosedLoop away{other, start, ScriptedBall({-1.0, 0.0})};
  away.run(5);
  for (const ClosedLoop* l : {&none, &away}) {
    for (const MotionCommand& c : l->commands) {
      EXPECT_EQ(c.omega, 0.0);
      EXPECT_EQ(c.kick, csf::model::Kick::none);
    }
  }
}

TEST(TurnAwayBall, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "TurnAwayBall", {{"turn_speed", 20.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "TurnAwayBall", {{"border_range", 0.0}}),
               csf::Error);
}

}  // namespace
