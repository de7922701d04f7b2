// MoveShootFeint through the test kit, in a closed kinematic loop with a scripted ball and a
// scripted goalkeeper that moves into the line of the robot's heading (as goalkeepers
// intercepting by the attacker's heading do, paper Fig. 13e): the robot heads for the clear
// side, the goalkeeper follows, and the robot turns sharply and kicks into the side it left. A
// goalkeeper that stays put gets the straight kick. It never kicks without the ball.
#include <gtest/gtest.h>

#include <algorithm>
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
  static const PluginUnderTest p(CSF_MOVE_SHOOT_FEINT_PLUGIN);
  return p;
}

constexpr double kKeeperX = 4.15;
constexpr double kKeeperSpeed = 0.5;  // m/s

double goal_line_y(const KickEvent& kick) {
  const double t = (4.5 - kick.from.x()) / kick.velocity.x();
  return kick.from.y() + t * kick.velocity.y();
}

// Moves the goalkeeper (opponent 0) towards where the robot's heading crosses its line.
void keeper_follows_heading(int, ClosedLoop& l) {
  Pose2D& keeper = l.opponents[0];
  const double c = std::cos(l.pose.theta);
  if (c <= 0.1) return;
  const double wanted =
      std::clamp(l.pose.y + (kKeeperX - l.pose.x) * std::tan(l.pose.theta), -0.7, 0.7);
  keeper.y += std::clamp(wanted - keeper.y, -kKeeperSpeed * 0.1, kKeeperSpeed * 0.1);
}

struct Feint {
  double approach_goal_y = 0.0;  // where the heading pointed just before the feint
  double fastest_turn = 0.0;     // rad/s, over the last few cycles before the kick
  KickEvent kick;
};

Feint run(ClosedLoop& loop) {
  loop.run(80, true);
  Feint f;
  EXPECT_EQ(loop.kicks(), 1u);
  if (loop.kicks() != 1u) return f;
  f.kick = loop.ball->kicks().front();
  const std::size_t n = loop.commands.size();
  for (std::size_t k = n >= 5 ? n - 5 : 0; k < n; ++k) {
    f.fastest_turn = std::max(f.fastest_turn, std::abs(loop.commands[k].omega));
  }
  const Pose2D& p = loop.poses[n >= 6 ? n - 6 : 0];
  f.approach_goal_y = p.y + (4.5 - p.x) * std::tan(p.theta);
  return f;
}

TEST(MoveShootFeint, TurnsSharplyPastAGoalkeeperThatFollowedItsHeading) {
  ComponentHarness skill(plugin().registry(), "MoveShootFeint");
  const Pose2D start{1.8, 0.2, 0.0};
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start), {{kKeeperX, -0.3, std::numbers::pi}}};
  loop.script = keeper_follows_heading;
  const Feint f = run(loop);
  RecordProperty("approach_goal_y", std::to_string(f.approach_goal_y));
  RecordProperty("kick_goal_y", std::to_string(goal_line_y(f.kick)));
  RecordProperty("keeper_y", std::to_string(loop.opponents[0].y));
  RecordProperty("fastest_turn", std::to_string(f.fastest_turn));
  RecordProperty("kick_cycle", f.kick.cycle);
  EXPECT_GT(f.approach_goal_y, 0.2);    // it headed for the left, the clear side at the start
  EXPECT_GT(loop.opponents[0].y, 0.2);  // the goalkeeper followed to the left
  const double y = goal_line_y(f.kick);
  EXPECT_LT(y, 0.0);               // and the kick went right, past it
  EXPECT_GT(y, -1.0 + 0.11);       // inside the post
  EXPECT_GT(f.fastest_turn, 2.0);  // a sharp turn, faster than with the ball on the move
  const std::vector<csf::fields::Disc> keeper{{loop.opponents[0].position(), bp::kRobotRadius}};
  EXPECT_TRUE(csf::fields::line_of_sight(f.kick.from, {4.5, y}, keeper, {}, 0.11).free);
  EXPECT_LT(std::abs(f.kick.omega), 0.4 + 1e-9);  // the turn had settled when it kicked
}

TEST(MoveShootFeint, KicksStraightOnWhenTheGoalkeeperStaysPut) {
  ComponentHarness skill(plugin().registry(), "MoveShootFeint");
  const Pose2D start{1.8, 0.2, 0.0};
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start), {{kKeeperX, -0.3, std::numbers::pi}}};
  const Feint f = run(loop);
  RecordProperty("fastest_turn", std::to_string(f.fastest_turn));
  const double y = goal_line_y(f.kick);
  EXPECT_GT(y, 0.1);  // the side it headed for
  EXPECT_LT(y, 1.0 - 0.11);
  EXPECT_LT(f.fastest_turn, 1.5 + 1e-9);  // no sharp turn
}

TEST(MoveShootFeint, WithoutTheBallItNeitherMovesNorKicks) {
  ComponentHarness skill(plugin().registry(), "MoveShootFeint");
  ClosedLoop none{skill, {2.5, 0.0, 0.0}};
  EXPECT_NO_THROW(none.run(5));
  ComponentHarness other(plugin().registry(), "MoveShootFeint");
  ClosedLoop away{other, {2.5, 0.0, 0.0}, ScriptedBall({3.3, 0.0})};
  away.run(5);
  for (const ClosedLoop* l : {&none, &away}) {
    for (const MotionCommand& c : l->commands) {
      EXPECT_EQ(c.v, 0.0);
      EXPECT_EQ(c.kick, csf::model::Kick::none);
    }
  }
}

TEST(MoveShootFeint, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "MoveShootFeint", {{"feint_omega", 10.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "MoveShootFeint", {{"feint_distance", 0.0}}),
               csf::Error);
}

}  // namespace
