// FreeFromStall through the test kit, in a closed kinematic loop: stuck at an opponent, a
// teammate or a wall, the robot first backs straight away from it at back_off_speed, then after
// random_after tries random moves that vary, are the same for the same seed and differ for
// another, and never drive into the obstacle it touches; start() starts the backing off again.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include <csf/error.hpp>
#include <csf/skills/test/scripted_world.hpp>
#include <csf/testing/harness.hpp>

namespace {

using csf::model::MotionCommand;
using csf::model::Pose2D;
using csf::skills::test::drive;
using csf::skills::test::Robot;
using csf::skills::test::world_of;
using csf::testing::ComponentHarness;
using csf::testing::ParameterList;
using csf::testing::PluginUnderTest;

constexpr double kPeriod = 0.1;
constexpr double kPi = std::numbers::pi;

const PluginUnderTest& plugin() {
  static const PluginUnderTest p(CSF_FREE_FROM_STALL_PLUGIN);
  return p;
}

struct Escape {
  Pose2D pose;
  std::vector<MotionCommand> commands;
};

Escape escape(ComponentHarness& skill, Pose2D pose, const std::vector<Pose2D>& opponents,
              const std::vector<Robot>& teammates, int cycles) {
  Escape run{pose, {}};
  for (int k = 0; k < cycles; ++k) {
    skill.put(world_of(run.pose, 2, teammates, opponents));
    skill.tick();
    run.commands.push_back(skill.get<MotionCommand>());
    run.pose = drive(run.pose, run.commands.back(), kPeriod);
  }
  return run;
}

double distance(const Pose2D& a, const Pose2D& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

TEST(FreeFromStall, BacksSlowlyAwayFromAnOpponentAhead) {
  ComponentHarness skill(plugin().registry(), "FreeFromStall");
  const Pose2D opponent{0.62, 0.0, kPi};  // touching the robot's front
  const Escape run = escape(skill, {0.0, 0.0, 0.0}, {opponent}, {}, 20);  // 2 s: backing off
  for (const MotionCommand& c : run.commands) EXPECT_DOUBLE_EQ(c.v, -0.2);
  EXPECT_NEAR(distance(run.pose, opponent), 0.62 + 0.2 * 2.0, 0.01);
  EXPECT_NEAR(run.pose.theta, 0.0, 1e-6);  // straight away: no turn needed
}

TEST(FreeFromStall, DrivesForwardsAwayFromATeammateBehind) {
  ComponentHarness skill(plugin().registry(), "FreeFromStall", {{"back_off_speed", 0.1}});
  const Pose2D teammate{-0.6, 0.2, 0.0};
  const Escape run = escape(skill, {0.0, 0.0, 0.0}, {}, {{teammate, 3}}, 20);
  for (const MotionCommand& c : run.commands) EXPECT_DOUBLE_EQ(c.v, 0.1);
  EXPECT_GT(distance(run.pose, teammate), distance({0.0, 0.0, 0.0}, teammate) + 0.15);
}

TEST(FreeFromStall, TurnsSoThatItLeavesAnOpponentAtAnAngleStraightAway) {
  ComponentHarness skill(plugin().registry(), "FreeFromStall");
  // Front-left: it backs off turning left, so that its tail points away from the opponent.
  const Pose2D opponent{0.45, 0.45, 0.0};
  const Escape run = escape(skill, {0.0, 0.0, 0.0}, {opponent}, {}, 20);
  EXPECT_GT(run.commands.front().omega, 0.0);
  EXPECT_LT(run.commands.front().v, 0.0);
  EXPECT_GT(distance(run.pose, opponent), distance({0.0, 0.0, 0.0}, opponent) + 0.35);
  // Heading now points at the opponent: it backs straight away.
  const Eigen::Vector2d local = run.pose.to_local({opponent.x, opponent.y});
  EXPECT_LT(std::abs(std::atan2(local.y(), local.x())), 0.1);
}

TEST(FreeFromStall, BacksAwayFromAWallItFaces) {
  // Facing the +y side wall (2001 field: its face at y = 2.5), the plate touching it.
  ComponentHarness skill(plugin().registry(), "FreeFromStall");
  const Escape run = escape(skill, {0.0, 2.5 - 0.23, kPi / 2}, {}, {}, 20);
  EXPECT_LT(run.pose.y, 2.5 - 0.23 - 0.35);
}

TEST(FreeFromStall, WithNothingNearItBacksStraightUp) {
  ComponentHarness skill(plugin().registry(), "FreeFromStall");
  const Escape run = escape(skill, {0.0, 0.0, 0.5}, {}, {}, 10);
  for (const MotionCommand& c : run.commands) {
    EXPECT_DOUBLE_EQ(c.v, -0.2);
    EXPECT_EQ(c.omega, 0.0);
  }
}

std::vector<MotionCommand> random_phase(std::int64_t seed) {
  ComponentHarness skill(plugin().registry(), "FreeFromStall", {{"seed", seed}});
  const Escape run = escape(skill, {0.0, 0.0, 0.0}, {}, {}, 80);  // 2 s back, 6 s random
  return {run.commands.begin() + 20, run.commands.end()};
}

TEST(FreeFromStall, AfterRandomAfterItTriesVaryingRandomMoves) {
  const auto moves = random_phase(7);
  std::set<std::pair<double, double>> distinct;
  for (const MotionCommand& c : moves) {
    EXPECT_LE(std::abs(c.v), 0.3);
    EXPECT_LE(std::abs(c.omega), 1.5);
    distinct.insert({c.v, c.omega});
  }
  // 6 s of moves of 0.8 s each: 8 moves.
  EXPECT_EQ(distinct.size(), 8u);
  // Each held for its move time.
  EXPECT_DOUBLE_EQ(moves[0].v, moves[7].v);
  EXPECT_NE(moves[0].v, moves[8].v);
}

TEST(FreeFromStall, RandomMovesAreRepeatableBySeed) {
  const auto a = random_phase(7), b = random_phase(7), c = random_phase(8);
  bool differ = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].v, b[i].v);
    EXPECT_EQ(a[i].omega, b[i].omega);
    differ = differ || a[i].v != c[i].v;
  }
  EXPECT_TRUE(differ);
}

TEST(FreeFromStall, RandomMovesNeverDriveIntoTheObstacleItTouches) {
  for (std::int64_t seed = 1; seed <= 5; ++seed) {
    ComponentHarness skill(plugin().registry(), "FreeFromStall",
                           {{"seed", seed}, {"random_after", 0.0}});
    // Touching an opponent ahead, which stays there whatever the robot does (it is held).
    const Pose2D opponent{0.62, 0.0, kPi};
    for (int k = 0; k < 30; ++k) {
      skill.put(world_of({0.0, 0.0, 0.0}, 2, {}, {opponent}));
      skill.tick();
      EXPECT_LE(skill.get<MotionCommand>().v, 0.0) << "seed " << seed << " cycle " << k;
    }
  }
}

TEST(FreeFromStall, StartBeginsWithBackingOffAgain) {
  ComponentHarness skill(plugin().registry(), "FreeFromStall", {{"random_after", 1.0}});
  escape(skill, {0.0, 0.0, 0.0}, {}, {}, 30);  // into the random moves
  skill.stop();
  skill.start();
  const Escape run = escape(skill, {0.0, 0.0, 0.0}, {{0.62, 0.0, kPi}}, {}, 10);
  for (const MotionCommand& c : run.commands) EXPECT_DOUBLE_EQ(c.v, -0.2);
}

TEST(FreeFromStall, NotLocalizedItDoesNotThrow) {
  ComponentHarness skill(plugin().registry(), "FreeFromStall");
  auto world = world_of({0.0, 0.0, 0.0}, 2);
  world.localized = false;
  skill.put(world);
  EXPECT_NO_THROW(skill.tick(40));
}

TEST(FreeFromStall, RefusesParametersOutOfRange) {
  for (const ParameterList& bad :
       {ParameterList{{"back_off_speed", 0.0}}, ParameterList{{"random_after", -1.0}},
        ParameterList{{"seed", std::int64_t{-1}}}, ParameterList{{"field", "1999"}}}) {
    EXPECT_THROW(ComponentHarness(plugin().registry(), "FreeFromStall", bad), csf::Error);
  }
}

}  // namespace
