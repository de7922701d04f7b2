// WaitAndBlock through the test kit, in a closed kinematic loop where an opponent pushes the
// robot back through the ball: the robot keeps its flippers closed, pushes back and holds its
// ground (without the hold law it is pushed away), never turns away from the ball, and without
// a ball still does not give way.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include <csf/error.hpp>
#include <csf/skills/test/scripted_world.hpp>
#include <csf/testing/harness.hpp>

namespace {

using csf::model::Flippers;
using csf::model::MotionCommand;
using csf::model::Pose2D;
using csf::skills::test::drive;
using csf::skills::test::world_of;
using csf::testing::ComponentHarness;
using csf::testing::ParameterList;
using csf::testing::PluginUnderTest;

constexpr double kPeriod = 0.1;
constexpr double kPi = std::numbers::pi;
constexpr double kBallAhead = 0.335;  // ball centre against the plate

const PluginUnderTest& plugin() {
  static const PluginUnderTest p(CSF_WAIT_AND_BLOCK_PLUGIN);
  return p;
}

struct Block {
  Pose2D pose;
  double given_way = 0.0;      // m, the most it was pushed back from where it started
  double most_turned = 0.0;    // rad, the largest heading change from the start
  double fastest = 0.0;        // m/s, the largest forward command
  bool flippers_open = false;  // in any cycle
  bool reversed = false;       // commanded backwards in any cycle
};

// The robot at `start` (facing +x) with the ball against its plate, shoved back by an opponent
// at `shove` m/s along −x (the robot's own motion adds to that), for `cycles` cycles.
Block block(Pose2D start, double shove, int cycles, const ParameterList& parameters = {},
            double ball_offset = 0.0, bool with_ball = true) {
  ComponentHarness skill(plugin().registry(), "WaitAndBlock", parameters);
  Block run{start};
  for (int k = 0; k < cycles; ++k) {
    const Pose2D ball_at = run.pose * Pose2D{kBallAhead, ball_offset, 0.0};
    const Pose2D opponent{ball_at.x + 0.11 + 0.23, ball_at.y, kPi};
    std::optional<Eigen::Vector2d> ball;
    if (with_ball) ball = ball_at.position();
    skill.put(world_of(run.pose, 2, {}, {opponent}, ball));
    skill.tick();
    const MotionCommand& c = skill.get<MotionCommand>();
    run.flippers_open = run.flippers_open || c.flippers != Flippers::closed;
    run.reversed = run.reversed || c.v < 0.0;
    run.fastest = std::max(run.fastest, c.v);
    run.pose = drive(run.pose, c, kPeriod);
    run.pose.x -= shove * kPeriod;
    run.given_way = std::max(run.given_way, start.x - run.pose.x);
    run.most_turned = std::max(run.most_turned,
                               std::abs(csf::model::normalize_angle(run.pose.theta - start.theta)));
  }
  return run;
}

TEST(WaitAndBlock, HoldsItsGroundAgainstAPushingOpponent) {
  // The opponent shoves at 0.3 m/s for 10 s: 3 m if the robot gave way.
  const Block run = block({-1.0, 0.0, 0.0}, 0.3, 100);
  EXPECT_LT(run.given_way, 0.15);
  EXPECT_FALSE(run.flippers_open);
  EXPECT_FALSE(run.reversed);
  EXPECT_LT(run.most_turned, 1e-9);  // ball centred: no turn at all
  EXPECT_LE(run.fastest, 0.4 + 1e-12);
}

TEST(WaitAndBlock, WithoutTheHoldLawItIsPushedAway) {
  const Block run = block({-1.0, 0.0, 0.0}, 0.3, 100, {{"hold_gain", 0.0}});
  EXPECT_GT(run.given_way, 1.5);  // 0.3 − 0.1 m/s for 10 s = 2 m
}

TEST(WaitAndBlock, PushesGentlyWhenNotShoved) {
  ComponentHarness skill(plugin().registry(), "WaitAndBlock");
  skill.put(world_of({0.0, 0.0, 0.0}, 2, {}, {{0.67, 0.0, kPi}}, Eigen::Vector2d{kBallAhead, 0.0}));
  skill.tick(3);
  const MotionCommand& c = skill.get<MotionCommand>();
  EXPECT_DOUBLE_EQ(c.v, 0.1);
  EXPECT_EQ(c.omega, 0.0);
  EXPECT_EQ(c.flippers, Flippers::closed);
}

TEST(WaitAndBlock, TurnsOnlySlowlyTowardsTheBallNeverAway) {
  // The ball has slipped 5 cm to the left in the mouth.
  const Block run = block({0.0, 0.0, 0.0}, 0.2, 30, {}, 0.05);
  EXPECT_GT(run.pose.theta, 0.0);  // towards the ball
  EXPECT_LT(run.pose.theta, 0.3 * 3.0 + 1e-9);
  EXPECT_LT(run.given_way, 0.15);
}

TEST(WaitAndBlock, WithoutABallItStillDoesNotGiveWay) {
  const Block run = block({0.0, 0.0, 0.0}, 0.2, 50, {}, 0.0, false);
  EXPECT_LT(run.given_way, 0.15);
  EXPECT_FALSE(run.flippers_open);
  EXPECT_LT(run.most_turned, 1e-9);
}

TEST(WaitAndBlock, ItsGroundIsWhereItStartedBlocking) {
  ComponentHarness skill(plugin().registry(), "WaitAndBlock", {{"push_speed", 0.0}});
  skill.put(world_of({0.0, 0.0, 0.0}, 2));
  skill.tick();
  skill.put(world_of({-0.1, 0.0, 0.0}, 2));  // pushed back 10 cm
  skill.tick();
  EXPECT_NEAR(skill.get<MotionCommand>().v, 0.2, 1e-12);  // 2 /s × 0.1 m
  skill.stop();
  skill.start();  // a new block: here is its ground now
  skill.tick();
  EXPECT_EQ(skill.get<MotionCommand>().v, 0.0);
}

TEST(WaitAndBlock, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "WaitAndBlock", {{"push_speed", 1.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "WaitAndBlock", {{"hold_gain", -1.0}}),
               csf::Error);
}

}  // namespace
