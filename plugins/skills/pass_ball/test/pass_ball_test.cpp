// PassBall through the test kit, in a closed kinematic loop with a scripted ball: it turns to
// the teammate nearest the opponent goal (never the goalkeeper) and passes with a normal kick
// once aligned; with an opponent on the line it keeps the ball; it never kicks a ball it does
// not hold.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <csf/error.hpp>
#include <csf/fields/geometry.hpp>
#include <csf/model/team_message.hpp>
#include <csf/skills/ball_play/test/closed_loop.hpp>
#include <csf/testing/harness.hpp>

namespace {

namespace bp = csf::skills::ball_play;
using bp::test::ClosedLoop;
using bp::test::KickEvent;
using bp::test::ScriptedBall;
using csf::model::MotionCommand;
using csf::model::Pose2D;
using csf::skills::test::Robot;
using csf::testing::ComponentHarness;
using csf::testing::PluginUnderTest;

const PluginUnderTest& plugin() {
  static const PluginUnderTest p(CSF_PASS_BALL_PLUGIN);
  return p;
}

// How far the kicked ball's line passes from a point.
double miss(const KickEvent& kick, const Eigen::Vector2d& p) {
  return csf::fields::distance_to_segment(p, {kick.from, kick.from + 10.0 * kick.velocity});
}

TEST(PassBall, PassesToTheTeammateNearestTheOpponentGoal) {
  ComponentHarness skill(plugin().registry(), "PassBall");
  const Pose2D start{0.0, 0.0, 0.0};
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start)};
  const Eigen::Vector2d receiver{2.0, -1.0};            // number 4: 2.69 m from the goal centre
  loop.teammates = {{{4.2, 0.0, std::numbers::pi}, 1},  // the goalkeeper: never the receiver
                    {{1.0, 1.0, 0.0}, 3},               // 3.64 m from the goal centre
                    {{receiver.x(), receiver.y(), 2.0}, 4}};
  loop.run(40, true);
  ASSERT_EQ(loop.kicks(), 1u);
  const KickEvent& kick = loop.ball->kicks().front();
  RecordProperty("kick_cycle", kick.cycle);
  RecordProperty("miss", std::to_string(miss(kick, receiver)));
  EXPECT_LT(miss(kick, receiver), 0.15);
  EXPECT_EQ(kick.strength, csf::model::Kick::normal);
  EXPECT_LT(loop.commands.front().omega, 0.0);  // turned right, to number 4
  EXPECT_GT(kick.cycle, 2);                     // not before it was aligned
  for (std::size_t k = 0; k + 1 < loop.commands.size(); ++k) {
    EXPECT_EQ(loop.commands[k].kick, csf::model::Kick::none);
  }
}

TEST(PassBall, PassesToTheTeammateThatSignalsItWaits) {
  ComponentHarness skill(plugin().registry(), "PassBall");
  const Pose2D start{0.0, 0.0, 0.0};
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start)};
  const Eigen::Vector2d waiting{1.0, 1.5};  // number 3, farther from the goal than number 4
  loop.teammates = {{{waiting.x(), waiting.y(), 0.0}, 3}, {{2.0, -1.0, 2.0}, 4}};
  csf::model::TeamInbox inbox;
  csf::model::TeamMessage request;
  request.header.sender = 3;
  request.pass_request = csf::model::PassRequest{waiting};
  inbox.messages.push_back(request);
  skill.put(inbox);
  loop.run(40, true);
  ASSERT_EQ(loop.kicks(), 1u);
  EXPECT_LT(miss(loop.ball->kicks().front(), waiting), 0.15);
  EXPECT_GT(loop.commands.front().omega, 0.0);  // turned left, to number 3
}

TEST(PassBall, KeepsTheBallWhileAnOpponentBlocksTheLine) {
  ComponentHarness skill(plugin().registry(), "PassBall");
  const Pose2D start{0.0, 0.0, 0.0};
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start), {{1.2, 0.05, std::numbers::pi}}};
  loop.teammates = {{{2.5, 0.0, std::numbers::pi}, 3}};
  loop.run(30);
  EXPECT_EQ(loop.kicks(), 0u);
  EXPECT_TRUE(loop.ball->held());
  // The opponent steps aside: now it passes.
  loop.opponents[0].y = 1.0;
  loop.run(10, true);
  EXPECT_EQ(loop.kicks(), 1u);
}

TEST(PassBall, WithoutATeammateOrTheBallItDoesNotKick) {
  ComponentHarness alone(plugin().registry(), "PassBall");
  const Pose2D start{0.0, 0.0, 0.0};
  ClosedLoop nobody{alone, start, ScriptedBall::held_by(start)};
  nobody.teammates = {{{4.2, 0.0, 0.0}, 1}};  // only the goalkeeper
  nobody.run(10);
  ComponentHarness loose(plugin().registry(), "PassBall");
  ClosedLoop away{loose, start, ScriptedBall({1.0, 0.0})};
  away.teammates = {{{2.5, 0.0, 0.0}, 3}};
  away.run(10);
  ComponentHarness blind(plugin().registry(), "PassBall");
  ClosedLoop none{blind, start};
  none.teammates = {{{2.5, 0.0, 0.0}, 3}};
  EXPECT_NO_THROW(none.run(5));
  for (const ClosedLoop* l : {&nobody, &away, &none}) {
    for (const MotionCommand& c : l->commands) EXPECT_EQ(c.kick, csf::model::Kick::none);
  }
  EXPECT_TRUE(nobody.ball->held());
}

TEST(PassBall, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "PassBall", {{"aim_error", 0.0}}), csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "PassBall", {{"kick", "soft"}}), csf::Error);
}

}  // namespace
