#include <gtest/gtest.h>

#include <csf/planning/replanner.hpp>

#include "planning_test_util.hpp"

namespace csf::planning {
namespace {

using test::field_scene;
using test::wall_of_robots_scene;

PlannerConfig roomy() {
  PlannerConfig c;
  c.time_budget_s = 0.2;
  return c;
}

const Eigen::Vector2d kStart{-2.0, 0.0};
const Eigen::Vector2d kTarget{2.0, 0.0};

TEST(Replanner, FreeStraightSegmentIsTakenWithoutSampling) {
  Replanner r;
  const ReplanOutcome o = r.update(field_scene(), kStart, kTarget);
  EXPECT_EQ(o.update, Update::straight);
  EXPECT_EQ(r.path().size(), 2u);
  EXPECT_EQ(r.planner().stats().sampling_runs, 0u);
}

TEST(Replanner, KeepsThePathWhileNothingChanges) {
  test::seed();
  const Scene scene = wall_of_robots_scene();
  Replanner r(roomy());
  ASSERT_EQ(r.update(scene, kStart, kTarget).update, Update::planned);
  const Polyline first = r.path();
  // A few steps along the path, target jittering within the tolerance.
  for (int i = 1; i <= 5; ++i) {
    const Eigen::Vector2d p = point_at(first, 0.1 * i);
    const ReplanOutcome o = r.update(scene, p, kTarget + Eigen::Vector2d(0.0, 0.01 * i));
    EXPECT_EQ(o.update, Update::kept) << "step " << i;
    EXPECT_TRUE(r.path().front().isApprox(p));
    EXPECT_TRUE(r.path().back().isApprox(first.back()));
  }
  EXPECT_EQ(r.planner().stats().sampling_runs, 1u);
}

TEST(Replanner, ReplansWhenAnObstacleBlocksThePath) {
  test::seed();
  Scene scene = wall_of_robots_scene();
  Replanner r(roomy());
  ASSERT_EQ(r.update(scene, kStart, kTarget).update, Update::planned);
  // A robot steps onto the path 1.5 m ahead (far from the robot, the target and the others).
  const Eigen::Vector2d blocker = point_at(r.path(), 1.5);
  scene.obstacles.push_back({blocker, 0.31});
  ASSERT_FALSE(r.planner().path_free(scene, r.path()));
  const ReplanOutcome o = r.update(scene, kStart, kTarget);
  ASSERT_EQ(o.update, Update::planned) << (o.error ? to_string(*o.error) : "");
  EXPECT_EQ(r.planner().stats().sampling_runs, 2u);
  EXPECT_TRUE(r.planner().path_free(scene, r.path()));
}

TEST(Replanner, ReplansOnlyWhenTheTargetMovesBeyondTheTolerance) {
  test::seed();
  const Scene scene = wall_of_robots_scene();
  Replanner r(roomy());
  ASSERT_EQ(r.update(scene, kStart, kTarget).update, Update::planned);
  EXPECT_EQ(r.update(scene, kStart, kTarget + Eigen::Vector2d(0.15, 0.0)).update, Update::kept);
  const Eigen::Vector2d moved = kTarget + Eigen::Vector2d(0.0, -0.5);
  EXPECT_EQ(r.update(scene, kStart, moved).update, Update::planned);
  EXPECT_TRUE(r.path().back().isApprox(moved));
  EXPECT_EQ(r.planner().stats().sampling_runs, 2u);
}

TEST(Replanner, TakesTheStraightSegmentOnceTheWayClears) {
  test::seed();
  Replanner r(roomy());
  ASSERT_EQ(r.update(wall_of_robots_scene(), kStart, kTarget).update, Update::planned);
  EXPECT_EQ(r.update(field_scene(), kStart, kTarget).update, Update::straight);
  EXPECT_EQ(r.path().size(), 2u);
  EXPECT_EQ(r.planner().stats().sampling_runs, 1u);
}

TEST(Replanner, ReplansWhenTheRobotLeftItsPath) {
  test::seed();
  const Scene scene = wall_of_robots_scene();
  Replanner r(roomy());
  ASSERT_EQ(r.update(scene, kStart, kTarget).update, Update::planned);
  EXPECT_EQ(r.update(scene, kStart + Eigen::Vector2d(-0.5, -0.5), kTarget).update, Update::planned);
}

TEST(Replanner, FailureClearsThePathAndSaysWhy) {
  test::seed();
  Replanner r;
  const ReplanOutcome o = r.update(test::ring_scene(kTarget), kStart, kTarget);
  EXPECT_EQ(o.update, Update::failed);
  ASSERT_TRUE(o.error);
  EXPECT_EQ(*o.error, PlanError::unreachable);
  EXPECT_TRUE(r.path().empty());
}

}  // namespace
}  // namespace csf::planning
