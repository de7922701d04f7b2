#include <gtest/gtest.h>

#include <csf/planning/planner.hpp>

#include "planning_test_util.hpp"

namespace csf::planning {
namespace {

using test::clearance;
using test::field_scene;
using test::ring_scene;
using test::wall_of_robots_scene;

// Budget for tests that must find a path: generous, so the result does not depend on the
// machine's load or on sanitizers (the benchmark measures the real time).
PlannerConfig roomy(PlannerKind kind = PlannerKind::rrt_connect) {
  PlannerConfig c;
  c.time_budget_s = 0.2;
  c.planner = kind;
  return c;
}

TEST(PathPlanner, FreeStraightSegmentNeedsNoSampling) {
  PathPlanner planner;
  const PlanResult r = planner.plan(field_scene(), {-3.0, 1.0}, {3.0, -1.0});
  ASSERT_TRUE(r) << to_string(r.error());
  EXPECT_EQ(r->kind, PathKind::straight);
  ASSERT_EQ(r->waypoints.size(), 2u);
  EXPECT_TRUE(r->waypoints.front().isApprox(Eigen::Vector2d(-3.0, 1.0)));
  EXPECT_TRUE(r->waypoints.back().isApprox(Eigen::Vector2d(3.0, -1.0)));
  EXPECT_EQ(planner.stats().sampling_runs, 0u);
  EXPECT_EQ(planner.stats().straight, 1u);
}

TEST(PathPlanner, StraightSegmentGrazingAnObstacleWithinTheMarginIsNotFree) {
  // Passing a robot at 0.65 m centre to centre: clear of the bodies (0.62), inside the margin.
  Scene scene = field_scene();
  scene.obstacles.push_back({{0.0, 0.65}, 0.31});
  test::seed();
  PathPlanner planner(roomy());
  const PlanResult r = planner.plan(scene, {-2.0, 0.0}, {2.0, 0.0});
  ASSERT_TRUE(r) << to_string(r.error());
  EXPECT_EQ(r->kind, PathKind::sampled);
  EXPECT_GE(clearance(scene, r->waypoints), 0.31 + 0.05 - 1e-6);
}

TEST(PathPlanner, FindsAPathAroundAWallOfRobots) {
  test::seed();
  const Scene scene = wall_of_robots_scene();
  PathPlanner planner(roomy());
  for (int i = 0; i < 10; ++i) {  // many samples of the planner's randomness
    const PlanResult r = planner.plan(scene, {-2.0, 0.0}, {2.0, 0.0});
    ASSERT_TRUE(r) << "query " << i << ": " << to_string(r.error());
    EXPECT_EQ(r->kind, PathKind::sampled);
    const Polyline& path = r->waypoints;
    EXPECT_TRUE(path.front().isApprox(Eigen::Vector2d(-2.0, 0.0)));
    EXPECT_TRUE(path.back().isApprox(Eigen::Vector2d(2.0, 0.0)));
    // Every segment clears every robot and wall by the robot's radius plus the margin
    // (checked here without FCL).
    EXPECT_GE(clearance(scene, path), 0.31 + 0.05 - 1e-6) << "query " << i;
    // The only way is through the gap under the +y wall.
    double top = -10.0;
    for (const auto& p : path) top = std::max(top, p.y());
    EXPECT_GT(top, 1.11 + 0.36 - 1e-6);
    EXPECT_TRUE(planner.path_free(scene, path));
  }
  EXPECT_EQ(planner.stats().sampling_runs, 10u);
  EXPECT_EQ(planner.stats().failures, 0u);
}

class EveryPlanner : public ::testing::TestWithParam<PlannerKind> {};

TEST_P(EveryPlanner, FindsAPathAroundAWallOfRobots) {
  test::seed();
  const Scene scene = wall_of_robots_scene();
  PathPlanner planner(roomy(GetParam()));
  const PlanResult r = planner.plan(scene, {-2.0, 0.0}, {2.0, 0.0});
  ASSERT_TRUE(r) << to_string(r.error());
  EXPECT_GE(clearance(scene, r->waypoints), 0.31 + 0.05 - 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Kinds, EveryPlanner,
                         ::testing::Values(PlannerKind::rrt_connect, PlannerKind::prm,
                                           PlannerKind::rrt_star),
                         [](const ::testing::TestParamInfo<PlannerKind>& p) {
                           return std::string(to_string(p.param));
                         });

TEST(PathPlanner, EnclosedTargetIsReportedUnreachable) {
  test::seed();
  const Scene scene = ring_scene({2.0, 0.0});
  PathPlanner planner;  // the default 5 ms budget: the answer must come from the flood fill
  const PlanResult r = planner.plan(scene, {-2.0, 0.0}, {2.0, 0.0});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error(), PlanError::unreachable);
  EXPECT_EQ(planner.stats().failures, 1u);
  EXPECT_EQ(planner.stats().enclosed, 1u);  // told after the search's first phase
}

// An enclosed goal must not cost the whole search: after the first phase found nothing, the
// flood fill proves the goal enclosed and the query ends. Here the rest would be a million
// iterations with no time limit worth mentioning.
TEST(PathPlanner, AnEnclosedGoalEndsTheSearchAfterItsFirstPhase) {
  test::seed();
  PlannerConfig c;
  c.time_budget_s = 1000.0;
  c.max_iterations = 1'000'000;
  PathPlanner planner(c);
  const PlanResult r = planner.plan(ring_scene({2.0, 0.0}), {-2.0, 0.0}, {2.0, 0.0});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error(), PlanError::unreachable);
  EXPECT_EQ(planner.stats().enclosed, 1u);
  EXPECT_EQ(planner.stats().continued, 0u);
}

// A reachable goal the first phase did not get to is searched for further: with 5 iterations
// the first phase has 1, which never gets round the wall (AnIterationBoundReplacesTheClock);
// the fill finds the goal reachable, the other 4 go on. With 5000 the search still finds the
// way, whichever phase it ends in.
TEST(PathPlanner, AReachableGoalIsSearchedForAfterAFruitlessFirstPhase) {
  test::seed();
  PlannerConfig c;
  c.time_budget_s = 1000.0;
  c.max_iterations = 5;
  PathPlanner few(c);
  const PlanResult r = few.plan(wall_of_robots_scene(), {-2.0, 0.0}, {2.0, 0.0});
  EXPECT_EQ(few.stats().continued, 1u);
  EXPECT_EQ(few.stats().enclosed, 0u);
  if (!r) {
    EXPECT_EQ(r.error(), PlanError::timeout);
  }
  c.max_iterations = 5000;
  PathPlanner many(c);
  EXPECT_TRUE(many.plan(wall_of_robots_scene(), {-2.0, 0.0}, {2.0, 0.0}));
  EXPECT_EQ(many.stats().enclosed, 0u);
}

TEST(PathPlanner, EnclosedStartIsReportedUnreachable) {
  test::seed();
  PathPlanner planner;
  const PlanResult r = planner.plan(ring_scene({-2.0, 1.0}), {-2.0, 1.0}, {3.0, 0.0});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error(), PlanError::unreachable);
  EXPECT_EQ(planner.stats().enclosed, 1u);
}

TEST(PathPlanner, ReachableButOutOfTimeIsATimeout) {
  test::seed();
  PlannerConfig c;
  c.time_budget_s = 1e-9;  // no sampling run can succeed in that
  PathPlanner planner(c);
  const PlanResult r = planner.plan(wall_of_robots_scene(), {-2.0, 0.0}, {2.0, 0.0});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error(), PlanError::timeout);
}

TEST(PathPlanner, AnIterationBoundReplacesTheClock) {
  test::seed();
  // One iteration cannot get round the wall, however much time there is ...
  PlannerConfig c;
  c.time_budget_s = 0.1;
  c.max_iterations = 1;
  const PlanResult few = PathPlanner(c).plan(wall_of_robots_scene(), {-2.0, 0.0}, {2.0, 0.0});
  ASSERT_FALSE(few);
  EXPECT_EQ(few.error(), PlanError::timeout);
  // ... and enough iterations find the way with no time worth mentioning: the clock plays no
  // part (a budget of 1 ns fails the same query when it bounds the search).
  c.time_budget_s = 1e-9;
  c.max_iterations = 5000;
  const PlanResult many = PathPlanner(c).plan(wall_of_robots_scene(), {-2.0, 0.0}, {2.0, 0.0});
  ASSERT_TRUE(many);
  EXPECT_EQ(many->kind, PathKind::sampled);
}

TEST(PathPlanner, InvalidStartOrGoal) {
  Scene scene = field_scene();
  scene.obstacles.push_back({{0.0, 0.0}, 0.31});
  PathPlanner planner;
  // Start inside a robot.
  EXPECT_EQ(planner.plan(scene, {0.1, 0.0}, {2.0, 0.0}).error(), PlanError::start_invalid);
  // Goal within the safety margin of a robot (clear of its body: 0.64 > 0.62).
  EXPECT_EQ(planner.plan(scene, {-2.0, 1.5}, {0.64, 0.0}).error(), PlanError::goal_invalid);
  // Goal against the +y wall, and outside the field.
  EXPECT_EQ(planner.plan(scene, {-2.0, 1.5}, {1.0, 2.3}).error(), PlanError::goal_invalid);
  EXPECT_EQ(planner.plan(scene, {-2.0, 1.5}, {1.0, 4.0}).error(), PlanError::goal_invalid);
  // Start inside the goal's back wall.
  EXPECT_EQ(planner.plan(scene, {5.05, 0.0}, {1.0, 1.0}).error(), PlanError::start_invalid);
  EXPECT_EQ(planner.stats().sampling_runs, 0u);
  EXPECT_EQ(planner.stats().failures, 5u);
}

TEST(PathPlanner, AGoalInsideTheGoalIsReachable) {
  PathPlanner planner;
  const PlanResult r = planner.plan(field_scene(), {3.0, 0.0}, {4.6, 0.0});
  ASSERT_TRUE(r) << to_string(r.error());
  EXPECT_EQ(r->kind, PathKind::straight);
}

TEST(PathPlanner, PolesOfThe2002FieldAreObstacles) {
  const Scene scene = field_scene(csf::sim::Field::rules_2002());
  ASSERT_FALSE(scene.obstacles.empty());
  PathPlanner planner;
  // Across the side line where the poles stand: the straight segment is blocked.
  EXPECT_FALSE(planner.path_free(scene, {{0.0, 2.0}, {0.0, 3.2}}));
  EXPECT_TRUE(planner.path_free(scene, {{0.0, 2.0}, {1.0, 1.0}}));
}

TEST(PathPlanner, RejectsBadConfig) {
  PlannerConfig c;
  c.time_budget_s = 0.0;
  EXPECT_THROW(PathPlanner{c}, std::invalid_argument);
  c = {};
  c.robot_radius = -0.1;
  EXPECT_THROW(PathPlanner{c}, std::invalid_argument);
  c = {};
  c.safety_margin = -0.01;
  EXPECT_THROW(PathPlanner{c}, std::invalid_argument);
  c = {};
  c.max_iterations = -1;
  EXPECT_THROW(PathPlanner{c}, std::invalid_argument);
}

}  // namespace
}  // namespace csf::planning
