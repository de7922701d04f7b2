// GoToBall through the test kit, in a closed kinematic loop with a scripted ball: it reaches the
// spot behind the ball facing it, goes around the ball (never touching it) when it starts on the
// wrong side, plans around opponents, and stops when it has no ball or no pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <csf/error.hpp>
#include <csf/model/role.hpp>
#include <csf/model/team_message.hpp>
#include <csf/skills/body.hpp>
#include <csf/skills/test/scripted_world.hpp>
#include <csf/testing/harness.hpp>

namespace {

using csf::model::MotionCommand;
using csf::model::Pose2D;
using csf::model::Role;
using csf::model::RoleState;
using csf::model::SkillOutbox;
using csf::model::TeamPaths;
using csf::skills::test::drive;
using csf::skills::test::world_of;
using csf::testing::ComponentHarness;
using csf::testing::ParameterList;
using csf::testing::PluginUnderTest;

constexpr double kPeriod = 0.1;
constexpr double kRobotRadius = 0.31;
const Eigen::Vector2d kOpponentGoal{4.5, 0.0};

const PluginUnderTest& plugin() {
  static const PluginUnderTest p(CSF_GO_TO_BALL_PLUGIN);
  return p;
}

// How far the ball centre is from the robot's body rectangle (0 inside it).
double ball_to_body(const Pose2D& robot, const Eigen::Vector2d& ball) {
  const csf::skills::Body body;
  const Eigen::Vector2d b = robot.to_local(ball);
  const double dx = std::max(0.0, std::abs(b.x()) - body.length / 2);
  const double dy = std::max(0.0, std::abs(b.y()) - body.width / 2);
  return std::hypot(dx, dy);
}

// The spot the skill should reach: `behind` metres behind the ball, away from the goal.
Eigen::Vector2d spot_behind(const Eigen::Vector2d& ball, double behind) {
  return ball - behind * (kOpponentGoal - ball).normalized();
}

double heading_to(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  return std::atan2(to.y() - from.y(), to.x() - from.x());
}

struct Approach {
  Pose2D pose;
  double closest_ball_gap = 1e9;  // ball centre to body rectangle, minus the ball radius
  double closest_opponent = 1e9;  // centre to centre
  int announced_cycles = 0;
  int cycles_to_arrive = -1;  // first cycle within 6 cm of the spot
};

Approach run_to_ball(Pose2D start, Eigen::Vector2d ball, const std::vector<Pose2D>& opponents,
                     int cycles, const ParameterList& parameters = {}, double behind = 0.4) {
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "GoToBall", parameters);
  RoleState role;
  role.role = Role::active;
  skill.put(role);
  skill.put(TeamPaths{});
  Approach run{start};
  const csf::skills::Body body;
  for (int k = 0; k < cycles; ++k) {
    skill.put(world_of(run.pose, 2, {}, opponents, ball));
    skill.tick();
    if (!skill.get<SkillOutbox>().messages.empty()) ++run.announced_cycles;
    run.pose = drive(run.pose, skill.get<MotionCommand>(), kPeriod);
    run.closest_ball_gap =
        std::min(run.closest_ball_gap, ball_to_body(run.pose, ball) - body.ball_radius);
    for (const auto& o : opponents) {
      run.closest_opponent =
          std::min(run.closest_opponent, std::hypot(run.pose.x - o.x, run.pose.y - o.y));
    }
    if (run.cycles_to_arrive < 0 &&
        (run.pose.position() - spot_behind(ball, behind)).norm() < 0.06) {
      run.cycles_to_arrive = k + 1;
    }
  }
  return run;
}

void expect_behind_ball_facing_it(const Approach& run, const Eigen::Vector2d& ball, double behind) {
  EXPECT_LT((run.pose.position() - spot_behind(ball, behind)).norm(), 0.06);
  const double error =
      csf::model::normalize_angle(run.pose.theta - heading_to(run.pose.position(), ball));
  EXPECT_LT(std::abs(error), 0.12);
}

TEST(GoToBall, ReachesTheSpotBehindTheBallFacingIt) {
  const Eigen::Vector2d ball{1.0, 1.0};
  const Approach run = run_to_ball({-2.0, -1.0, 0.0}, ball, {}, 120);
  expect_behind_ball_facing_it(run, ball, 0.4);
  EXPECT_GT(run.closest_ball_gap, 0.0);
  EXPECT_GT(run.announced_cycles, 10);
  EXPECT_GT(run.cycles_to_arrive, 0);
}

TEST(GoToBall, GoesAroundTheBallFromTheWrongSideWithoutTouchingIt) {
  // The robot starts between ball and opponent goal, facing its own goal: the straight way to
  // the spot runs through the ball.
  const Eigen::Vector2d ball{1.0, 0.0};
  const Approach run = run_to_ball({2.2, 0.05, std::numbers::pi}, ball, {}, 150);
  expect_behind_ball_facing_it(run, ball, 0.4);
  EXPECT_GT(run.closest_ball_gap, 0.0);
}

TEST(GoToBall, StartingRightBesideTheBallItBacksOffBeforeGoingAround) {
  const Eigen::Vector2d ball{0.0, 0.0};
  const Approach run = run_to_ball({0.0, 0.42, -std::numbers::pi / 2}, ball, {}, 150);
  expect_behind_ball_facing_it(run, ball, 0.4);
  EXPECT_GT(run.closest_ball_gap, 0.0);
}

TEST(GoToBall, HonoursBehindBall) {
  const Eigen::Vector2d ball{-1.0, -1.0};
  const Approach run = run_to_ball({-3.0, 1.0, 0.0}, ball, {}, 120, {{"behind_ball", 1.0}}, 1.0);
  expect_behind_ball_facing_it(run, ball, 1.0);
}

TEST(GoToBall, BehindABallAtTheOwnPenaltyAreaItStopsOutsideTheArea) {
  // The spot behind the ball (towards the own goal) is in the own penalty area, the keeper's:
  // a field player that went in was pushed deeper in by opponents and broke the 10-seconds
  // rule (match logs). It waits by the ball, its circle clear of the area.
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "GoToBall");
  RoleState role;
  role.role = Role::active;
  skill.put(role);
  skill.put(TeamPaths{});
  const Eigen::Vector2d ball{-3.1, 0.3};
  Pose2D pose{-1.5, 1.2, std::numbers::pi};
  for (int k = 0; k < 120; ++k) {
    skill.put(world_of(pose, 2, {}, {}, ball));
    skill.tick();
    pose = drive(pose, skill.get<MotionCommand>(), kPeriod);
    const double dx = std::max(pose.x - -3.5, 0.0), dy = std::max(std::abs(pose.y) - 1.5, 0.0);
    ASSERT_GE(std::hypot(dx, dy), 0.31) << "cycle " << k << " at " << pose.x << ", " << pose.y;
  }
  EXPECT_LT((pose.position() - ball).norm(), 0.7) << pose.x << ", " << pose.y;  // it waits by it
}

TEST(GoToBall, PlansAroundOpponentsOnTheWay) {
  std::vector<Pose2D> wall;
  for (double y = -1.8; y < 1.3; y += 0.6) wall.push_back({-0.5, y, 0.0});
  const Eigen::Vector2d ball{1.5, 0.0};
  const Approach run = run_to_ball({-2.5, 0.0, 0.0}, ball, wall, 200);
  expect_behind_ball_facing_it(run, ball, 0.4);
  EXPECT_GT(run.closest_opponent, 2 * kRobotRadius);
  EXPECT_GT(run.closest_ball_gap, 0.0);
}

TEST(GoToBall, WithoutTheBallItStopsAndAnnouncesNothing) {
  ComponentHarness skill(plugin().registry(), "GoToBall");
  skill.put(RoleState{});
  skill.put(TeamPaths{});
  skill.put(world_of({0.0, 0.0, 0.0}, 2));
  EXPECT_NO_THROW(skill.tick(5));
  const auto& command = skill.get<MotionCommand>();
  EXPECT_EQ(command.v, 0.0);
  EXPECT_EQ(command.omega, 0.0);
  EXPECT_TRUE(skill.get<SkillOutbox>().messages.empty());
}

TEST(GoToBall, NotLocalizedItStops) {
  ComponentHarness skill(plugin().registry(), "GoToBall");
  skill.put(RoleState{});
  skill.put(TeamPaths{});
  auto world = world_of({0.0, 0.0, 0.0}, 2, {}, {}, Eigen::Vector2d{2.0, 0.0});
  world.localized = false;
  skill.put(world);
  EXPECT_NO_THROW(skill.tick(3));
  EXPECT_EQ(skill.get<MotionCommand>().v, 0.0);
  EXPECT_EQ(skill.get<MotionCommand>().omega, 0.0);
}

TEST(GoToBall, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "GoToBall", {{"behind_ball", 0.1}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "GoToBall", {{"max_speed", 9.0}}), csf::Error);
}

}  // namespace
