// GetBall through the test kit, in a closed kinematic loop with a scripted ball that lies still
// until it is in the mouth and then moves with the robot: from several start poses the ball ends
// between the closed flippers without the body touching it anywhere else, robots in the way are
// driven around, and without a ball the robot stands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <csf/error.hpp>
#include <csf/sim/field.hpp>
#include <csf/skills/body.hpp>
#include <csf/skills/test/scripted_world.hpp>
#include <csf/testing/harness.hpp>

namespace {

using csf::model::Flippers;
using csf::model::MotionCommand;
using csf::model::Pose2D;
using csf::skills::Body;
using csf::skills::test::drive;
using csf::skills::test::Robot;
using csf::skills::test::world_of;
using csf::testing::ComponentHarness;
using csf::testing::ParameterList;
using csf::testing::PluginUnderTest;

constexpr double kPeriod = 0.1;
constexpr double kRobotRadius = 0.31;
constexpr double kPi = std::numbers::pi;

const PluginUnderTest& plugin() {
  static const PluginUnderTest p(CSF_GET_BALL_PLUGIN);
  return p;
}

// Whether the ball touches the body anywhere but in the mouth.
bool touches_body(const Pose2D& robot, const Eigen::Vector2d& ball) {
  const Body body;
  if (csf::skills::ball_in_mouth(body, robot, ball)) return false;
  const Eigen::Vector2d b = robot.to_local(ball);
  const double dx = std::max(0.0, std::abs(b.x()) - body.length / 2);
  const double dy = std::max(0.0, std::abs(b.y()) - body.width / 2);
  return std::hypot(dx, dy) < body.ball_radius;
}

struct Capture {
  int cycles_to_mouth = -1;    // the first cycle that ended with the ball in the mouth
  bool held_at_end = false;    // ball in the mouth and flippers closed after the last cycle
  bool touched = false;        // the ball touched the body outside the mouth
  bool closed_early = false;   // flippers closed while the ball was not in the mouth
  double closest_robot = 1e9;  // centre to centre
  Pose2D pose;
};

Capture capture(Pose2D start, Eigen::Vector2d ball, const std::vector<Pose2D>& opponents = {},
                const std::vector<Robot>& teammates = {}, int cycles = 150,
                const ParameterList& parameters = {}) {
  ComponentHarness skill(plugin().registry(), "GetBall", parameters);
  Capture run{.pose = start};
  const Body body;
  std::optional<Eigen::Vector2d> held;  // the ball in the robot's frame once it is in the mouth
  for (int k = 0; k < cycles; ++k) {
    skill.put(world_of(run.pose, 2, teammates, opponents, ball));
    skill.tick();
    const MotionCommand& command = skill.get<MotionCommand>();
    const bool in_mouth = csf::skills::ball_in_mouth(body, run.pose, ball);
    if (command.flippers == Flippers::closed && !in_mouth) run.closed_early = true;
    if (command.flippers == Flippers::closed && in_mouth && !held) held = run.pose.to_local(ball);
    run.pose = drive(run.pose, command, kPeriod);
    if (held) {
      const Pose2D at = run.pose * Pose2D{held->x(), held->y(), 0.0};
      ball = at.position();
    }
    run.touched = run.touched || touches_body(run.pose, ball);
    if (run.cycles_to_mouth < 0 && csf::skills::ball_in_mouth(body, run.pose, ball)) {
      run.cycles_to_mouth = k + 1;
    }
    for (const auto& o : opponents) {
      run.closest_robot =
          std::min(run.closest_robot, std::hypot(run.pose.x - o.x, run.pose.y - o.y));
    }
    for (const auto& t : teammates) {
      run.closest_robot =
          std::min(run.closest_robot, std::hypot(run.pose.x - t.pose.x, run.pose.y - t.pose.y));
    }
  }
  run.held_at_end = csf::skills::ball_in_mouth(body, run.pose, ball) &&
                    skill.get<MotionCommand>().flippers == Flippers::closed;
  return run;
}

void expect_caught(const Capture& run, int within_cycles) {
  EXPECT_TRUE(run.held_at_end);
  EXPECT_GT(run.cycles_to_mouth, 0);
  EXPECT_LE(run.cycles_to_mouth, within_cycles);
  EXPECT_FALSE(run.touched);
  EXPECT_FALSE(run.closed_early);
}

TEST(GetBall, CatchesTheBallStraightAhead) {
  expect_caught(capture({-1.0, 0.0, 0.0}, {0.5, 0.0}), 40);
}

TEST(GetBall, CatchesTheBallFromTheSide) {
  expect_caught(capture({0.0, 1.0, 0.0}, {0.6, 0.0}), 50);
}

TEST(GetBall, CatchesTheBallBehindIt) {
  expect_caught(capture({0.0, 0.0, 0.0}, {-1.0, -0.3}), 60);
}

TEST(GetBall, BacksOffFromABallRightBesideItBeforeTurning) {
  // The ball 0.35 m to the left: a turn on the spot would hit it with a front corner.
  expect_caught(capture({0.0, 0.0, 0.0}, {0.0, 0.35}), 60);
}

TEST(GetBall, CatchesABallJustOutsideTheMouth) {
  // In front of the plate but beside the flippers' opening.
  expect_caught(capture({0.0, 0.0, 0.0}, {0.33, 0.2}), 60);
}

TEST(GetBall, ABallInTheOwnPenaltyAreaIsTheKeepersItWaitsAtTheEdge) {
  // Own area: x in [−4.5, −3.5]; the circle keeps 0.15 m clear of its front.
  const Capture from_outside = capture({-2.6, 0.2, kPi}, {-3.8, 0.2}, {}, {}, 60);
  EXPECT_LT(from_outside.cycles_to_mouth, 0);
  EXPECT_GE(from_outside.pose.x, -3.5 + 0.15 + kRobotRadius - 0.02);
  EXPECT_LT(from_outside.pose.x, -3.5 + 0.15 + kRobotRadius + 0.25);  // it did come to the edge
  // One already in the area (its centre) takes the ball.
  const Capture from_inside = capture({-3.55, 0.2, kPi}, {-4.0, 0.2}, {}, {}, 60);
  EXPECT_GT(from_inside.cycles_to_mouth, 0);
  // A ball outside the area it takes as ever.
  expect_caught(capture({-1.8, 0.2, kPi}, {-3.0, 0.2}), 60);
}

TEST(GetBall, WaitingForTheKeepersBallWithItsBodyInTheAreaItBacksOut) {
  // Its centre just outside the area (x > −3.5), a front corner inside, the ball in the area
  // ahead: it does not stand there (the 10-second rule) but backs out facing the ball.
  const Capture run = capture({-3.4, 0.9, kPi - 0.3}, {-3.9, 0.7}, {}, {}, 30);
  EXPECT_LT(run.cycles_to_mouth, 0);
  const csf::sim::Rect area = csf::sim::Field::rules_2001().penalty_area(csf::sim::End::own);
  EXPECT_FALSE(area.contains(run.pose.position(), Body{}.radius()));  // wholly out
  EXPECT_LT(run.pose.x, -3.5 + Body{}.radius() + 0.15);  // and no farther than the edge
}

TEST(GetBall, DrivesAroundAnOpponentInTheWay) {
  const std::vector<Pose2D> opponent{{0.0, 0.05, kPi}};
  const Capture run = capture({-1.5, 0.0, 0.0}, {1.2, 0.0}, opponent);
  expect_caught(run, 100);
  EXPECT_GT(run.closest_robot, 2 * kRobotRadius);
}

TEST(GetBall, DrivesAroundATeammateBesideTheWay) {
  const std::vector<Robot> teammate{{{0.2, -0.4, 0.0}, 3}};
  const Capture run = capture({-1.2, -0.5, 0.3}, {1.0, 0.2}, {}, teammate);
  expect_caught(run, 100);
  EXPECT_GT(run.closest_robot, 2 * kRobotRadius);
}

TEST(GetBall, GetsABallAnOpponentStandsBehind) {
  // The opponent touches the ball from the far side: it is beyond the ball, not in the way.
  const std::vector<Pose2D> opponent{{1.0 + 0.11 + 0.23, 0.0, kPi}};
  const Capture run = capture({-0.5, 0.0, 0.0}, {1.0, 0.0}, opponent);
  expect_caught(run, 60);
  EXPECT_GT(run.closest_robot, 0.45 + 0.11 * 2 - 0.01);  // front to front across the ball
}

TEST(GetBall, WithoutTheBallItStandsWithOpenFlippers) {
  ComponentHarness skill(plugin().registry(), "GetBall");
  skill.put(world_of({0.0, 0.0, 0.0}, 2));
  EXPECT_NO_THROW(skill.tick(5));
  const MotionCommand& command = skill.get<MotionCommand>();
  EXPECT_EQ(command.v, 0.0);
  EXPECT_EQ(command.omega, 0.0);
  EXPECT_EQ(command.flippers, Flippers::open);
}

TEST(GetBall, SlowsDownNearTheBall) {
  ComponentHarness skill(plugin().registry(), "GetBall", {{"approach_speed", 1.0}});
  skill.put(world_of({0.0, 0.0, 0.0}, 2, {}, {}, Eigen::Vector2d{3.0, 0.0}));
  skill.tick(10);  // up to speed
  const double far = skill.get<MotionCommand>().v;
  skill.put(world_of({0.0, 0.0, 0.0}, 2, {}, {}, Eigen::Vector2d{0.45, 0.0}));
  skill.tick(10);
  const double near = skill.get<MotionCommand>().v;
  EXPECT_NEAR(far, 1.0, 1e-9);
  EXPECT_GT(near, 0.0);
  EXPECT_LT(near, 0.4);
}

TEST(GetBall, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "GetBall", {{"approach_speed", 5.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "GetBall", {{"avoid_distance", -1.0}}),
               csf::Error);
}

}  // namespace
