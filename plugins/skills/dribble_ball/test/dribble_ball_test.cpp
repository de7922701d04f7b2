// DribbleBall through the test kit, in a closed kinematic loop with the ball held while the
// flippers are closed: it dribbles around an opponent standing in its way and through an S of
// two, keeping clear of them and making progress towards the goal, at most at max_speed and
// never pulling the ball out of the mouth; with no room it stops; without the ball it keeps
// still.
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
  static const PluginUnderTest p(CSF_DRIBBLE_BALL_PLUGIN);
  return p;
}

constexpr double kRobotRadius = 0.31;  // every robot's disc, as the planning scenes have it

struct Dribble {
  double closest_robot = 1e9;  // centre to centre
  double closest_ball = 1e9;   // ball centre to an opponent centre
  double fastest = 0.0;
  double largest_pull = 0.0;  // ω² · 0.335 m + braking: > 1.5 m/s² would lose the ball
  int cycles = 0;             // until in shooting range (x > 2.5) or the end
  bool kept_ball = true;
};

Dribble dribble(ClosedLoop& loop, int cycles) {
  Dribble d;
  double v = 0.0;
  loop.script = [&](int, ClosedLoop& l) {
    for (const Pose2D& o : l.opponents) {
      d.closest_robot = std::min(d.closest_robot, std::hypot(l.pose.x - o.x, l.pose.y - o.y));
      d.closest_ball = std::min(d.closest_ball, (l.ball->position() - o.position()).norm());
    }
  };
  for (int k = 0; k < cycles && loop.pose.x < 2.5; ++k) {
    loop.run(1);
    const MotionCommand& c = loop.commands.back();
    d.fastest = std::max(d.fastest, c.v);
    d.largest_pull =
        std::max(d.largest_pull, c.omega * c.omega * 0.335 + std::max(0.0, (v - c.v) / kPeriod));
    v = c.v;
    d.kept_ball = d.kept_ball && loop.ball->held();
    d.cycles = k + 1;
  }
  return d;
}

TEST(DribbleBall, DeclaresItsParametersAsTheNetworkWritesThem) {
  // field_player.ebn: max_speed = 0.8 m/s; max_turn = 45 deg.
  const auto& spec = plugin().spec("DribbleBall");
  EXPECT_EQ(spec.find_parameter("max_speed")->unit, "m/s");
  EXPECT_DOUBLE_EQ(std::get<double>(spec.find_parameter("max_speed")->default_value), 0.8);
  EXPECT_EQ(spec.find_parameter("max_turn")->unit, "rad");
  EXPECT_NEAR(std::get<double>(spec.find_parameter("max_turn")->default_value),
              std::numbers::pi / 4, 1e-12);
}

TEST(DribbleBall, DribblesAroundAnOpponentInItsWay) {
  ComponentHarness skill(plugin().registry(), "DribbleBall");
  const Pose2D start{-2.0, 0.0, 0.0};
  ClosedLoop loop{skill, start, ScriptedBall::held_by(start), {{0.0, 0.05, std::numbers::pi}}};
  const Dribble d = dribble(loop, 120);
  RecordProperty("closest_robot", std::to_string(d.closest_robot));
  RecordProperty("closest_ball", std::to_string(d.closest_ball));
  RecordProperty("cycles", d.cycles);
  EXPECT_GT(loop.pose.x, 2.5);  // in shooting range
  EXPECT_LT(d.cycles, 100);     // 4.5 m in under 10 s
  EXPECT_GT(d.closest_robot, 2 * kRobotRadius);
  EXPECT_GT(d.closest_ball, kRobotRadius + 0.11);
  EXPECT_LE(d.fastest, 0.8 + 1e-9);
  EXPECT_GT(d.fastest, 0.7);
  EXPECT_LE(d.largest_pull, 1.5 + 1e-9);
  EXPECT_TRUE(d.kept_ball);
  EXPECT_LT(std::abs(loop.pose.y), 1.5);  // back towards the goal centre, not off to the side
}

TEST(DribbleBall, DribblesAnSAroundTwoOpponents) {
  ComponentHarness skill(plugin().registry(), "DribbleBall");
  const Pose2D start{-2.5, 0.0, 0.0};
  ClosedLoop loop{
      skill, start, ScriptedBall::held_by(start), {{-1.0, 0.15, 0.0}, {1.0, -1.5, 0.0}}};
  const Dribble d = dribble(loop, 150);
  RecordProperty("closest_robot", std::to_string(d.closest_robot));
  // An S: right of the first, then left of the second (too little room between it and the
  // wall to pass it on the right).
  auto y_at = [&](double x) {
    const auto p = std::min_element(loop.poses.begin(), loop.poses.end(), [&](auto& a, auto& b) {
      return std::abs(a.x - x) < std::abs(b.x - x);
    });
    return p->y;
  };
  RecordProperty("y_passing_first", std::to_string(y_at(-1.0)));
  RecordProperty("y_passing_second", std::to_string(y_at(1.0)));
  EXPECT_LT(y_at(-1.0), 0.15 - 2 * kRobotRadius);
  EXPECT_GT(y_at(1.0), -1.5 + 2 * kRobotRadius);
  RecordProperty("cycles", d.cycles);
  EXPECT_GT(loop.pose.x, 2.5);
  EXPECT_GT(d.closest_robot, 2 * kRobotRadius);
  EXPECT_LE(d.largest_pull, 1.5 + 1e-9);
  EXPECT_TRUE(d.kept_ball);
}

TEST(DribbleBall, WithNoRoomAheadItStopsWithTheBall) {
  ComponentHarness skill(plugin().registry(), "DribbleBall");
  const Pose2D start{0.0, 2.0, 0.0};  // along the +y wall, opponents across the way
  ClosedLoop loop{skill,
                  start,
                  ScriptedBall::held_by(start),
                  {{0.9, 2.1, 0.0}, {0.9, 1.5, 0.0}, {0.9, 0.9, 0.0}}};
  const Dribble d = dribble(loop, 60);
  RecordProperty("closest_robot", std::to_string(d.closest_robot));
  EXPECT_GT(d.closest_robot, 2 * kRobotRadius);
  EXPECT_LT(std::abs(loop.commands.back().v), 1e-6);
  EXPECT_TRUE(d.kept_ball);
  EXPECT_LE(d.largest_pull, 1.5 + 1e-9);
}

TEST(DribbleBall, WithoutTheBallItKeepsStill) {
  ComponentHarness skill(plugin().registry(), "DribbleBall");
  const Pose2D start{-2.0, 0.0, 0.0};
  ClosedLoop none{skill, start};
  EXPECT_NO_THROW(none.run(5));
  ComponentHarness other(plugin().registry(), "DribbleBall");
  ClosedLoop away{other, start, ScriptedBall({-1.0, 0.5})};
  away.run(5);
  for (const ClosedLoop* l : {&none, &away}) {
    EXPECT_LT(std::hypot(l->pose.x - start.x, l->pose.y - start.y), 1e-9);
  }
}

TEST(DribbleBall, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "DribbleBall", {{"max_turn", 3.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "DribbleBall", {{"max_speed", 0.0}}),
               csf::Error);
}

}  // namespace
