#include <gtest/gtest.h>

#include <cmath>
#include <csf/planning/follower.hpp>
#include <csf/planning/planner.hpp>

#include "planning_test_util.hpp"

namespace csf::planning {
namespace {

using csf::model::MotionCommand;
using csf::model::Pose2D;

struct FollowRun {
  Pose2D end;
  int steps = 0;
  bool arrived = false;
  double min_clearance = 1e9;  // from the robot's body to the scene, over the run
};

// Follows `path` in a kinematic simulation for up to `max_s`, checking every command against
// the drive's limits.
FollowRun follow(const Scene& scene, const Polyline& path, Pose2D pose, double max_s = 30.0) {
  PathFollower follower;
  const FollowerConfig& c = follower.config();
  const DriveLimits& l = c.limits;
  MotionCommand prev;
  FollowRun run;
  for (; run.steps * c.period_s < max_s; ++run.steps) {
    const MotionCommand cmd = follower.step(pose, path);
    if (follower.arrived() && cmd.v == 0.0 && cmd.omega == 0.0) {
      run.arrived = true;
      break;
    }
    EXPECT_LE(std::abs(cmd.v), l.max_speed + 1e-12);
    EXPECT_LE(std::abs(cmd.omega), l.max_omega + 1e-12);
    EXPECT_LE(std::abs(cmd.v - prev.v), l.max_acceleration * c.period_s + 1e-12);
    EXPECT_LE(std::abs(cmd.omega - prev.omega), l.max_angular_acceleration * c.period_s + 1e-12);
    EXPECT_EQ(cmd.vy, 0.0);
    prev = cmd;
    pose = test::drive(pose, cmd, c.period_s);
    for (const Disc& d : scene.obstacles)
      run.min_clearance =
          std::min(run.min_clearance, (pose.position() - d.centre).norm() - d.radius);
  }
  run.end = pose;
  return run;
}

TEST(PathFollower, ReachesTheEndOfAStraightPath) {
  const FollowRun run = follow(test::field_scene(), {{-2.0, 0.0}, {2.0, 1.0}}, {-2.0, 0.0, 0.0});
  ASSERT_TRUE(run.arrived);
  EXPECT_LT((run.end.position() - Eigen::Vector2d(2.0, 1.0)).norm(), 0.05);
}

TEST(PathFollower, FollowsAPlannedPathAroundAWallOfRobotsWithoutTouchingThem) {
  test::seed();
  const Scene scene = test::wall_of_robots_scene();
  PlannerConfig pc;
  pc.time_budget_s = 0.2;
  PathPlanner planner(pc);
  const PlanResult r = planner.plan(scene, {-2.0, 0.0}, {2.0, 0.0});
  ASSERT_TRUE(r) << to_string(r.error());
  const FollowRun run = follow(scene, r->waypoints, {-2.0, 0.0, -1.0});  // facing away a little
  ASSERT_TRUE(run.arrived);
  EXPECT_LT((run.end.position() - Eigen::Vector2d(2.0, 0.0)).norm(), 0.05);
  // Tracking stays within the safety margin: the body (0.31) never reaches another robot.
  EXPECT_GT(run.min_clearance, 0.31);
}

TEST(PathFollower, TurnsOnTheSpotBeforeDrivingWhenFacingAway) {
  PathFollower follower;
  const MotionCommand cmd = follower.step({0.0, 0.0, std::numbers::pi}, {{0.0, 0.0}, {2.0, 0.0}});
  EXPECT_EQ(cmd.v, 0.0);
  EXPECT_NE(cmd.omega, 0.0);
}

TEST(PathFollower, ZeroSpeedScaleWaitsAndAnEmptyPathStopsWithinTheLimits) {
  PathFollower follower;
  const Polyline path{{0.0, 0.0}, {3.0, 0.0}};
  MotionCommand cmd;
  for (int i = 0; i < 20; ++i) cmd = follower.step({0.0, 0.0, 0.0}, path);
  EXPECT_DOUBLE_EQ(cmd.v, 1.0);
  cmd = follower.step({0.0, 0.0, 0.0}, path, 0.0);
  EXPECT_NEAR(cmd.v, 1.0 - 0.15, 1e-12);  // decelerating at 1.5 m/s² over 0.1 s
  for (int i = 0; i < 10; ++i) cmd = follower.step({0.0, 0.0, 0.0}, path, 0.0);
  EXPECT_EQ(cmd.v, 0.0);
  follower.reset({.v = 1.0});
  cmd = follower.step({0.0, 0.0, 0.0}, {});
  EXPECT_NEAR(cmd.v, 0.85, 1e-12);
}

TEST(PathFollower, RejectsBadLimits) {
  FollowerConfig c;
  c.limits.max_speed = 0.0;
  EXPECT_THROW(PathFollower{c}, std::invalid_argument);
}

}  // namespace
}  // namespace csf::planning
