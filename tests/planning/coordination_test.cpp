#include <gtest/gtest.h>

#include <array>
#include <csf/planning/coordination.hpp>
#include <csf/planning/follower.hpp>
#include <csf/planning/replanner.hpp>

#include "planning_test_util.hpp"

namespace csf::planning {
namespace {

using csf::model::Pose2D;
using csf::model::Role;

constexpr double kRadius = 0.31;

TEST(Coordination, PrioritiesFollowTheRoles) {
  EXPECT_GT(priority(Role::active), priority(Role::strategic));
  EXPECT_GT(priority(Role::strategic), priority(Role::support));
  EXPECT_GT(priority(Role::support), priority(Role::none));
  const SharedPath a{1, Role::support, {}, 1.0}, b{2, Role::support, {}, 1.0};
  EXPECT_TRUE(outranks(a, b));  // equal roles: the lower number goes first
  EXPECT_FALSE(outranks(b, a));
  EXPECT_TRUE(outranks({3, Role::active, {}, 1.0}, a));
}

// A from the left and B from below, both 2 m from the centre at 1 m/s: they meet at t = 2 s.
SharedPath crossing_a(Role role = Role::active) {
  return {1, role, {{-2.0, 0.0}, {2.0, 0.0}}, 1.0};
}
SharedPath crossing_b(Role role = Role::support) {
  return {2, role, {{0.0, -2.0}, {0.0, 2.0}}, 1.0};
}

TEST(Coordination, PredictsWhenCrossingPathsConflict) {
  const CoordinationConfig config;
  const auto t = first_conflict(crossing_b(), 1.0, crossing_a(), config);
  ASSERT_TRUE(t);
  // |(t−2, 2−t)| < 0.67 first at t = 2 − 0.67/√2 ≈ 1.53 s.
  EXPECT_NEAR(*t, 1.55, 0.05);
  // At half speed B reaches the centre at 4 s, long after A: no conflict.
  EXPECT_FALSE(first_conflict(crossing_b(), 0.5, crossing_a(), config));
  // Parallel paths 1 m apart never conflict.
  const SharedPath parallel{3, Role::strategic, {{-2.0, 1.0}, {2.0, 1.0}}, 1.0};
  EXPECT_FALSE(first_conflict(parallel, 1.0, crossing_a(), config));
}

TEST(Coordination, TheLowerPriorityPlayerSlowsDownAndTheHigherOneDoesNot) {
  const std::array team{crossing_a(), crossing_b()};
  const CoordinationAdvice b = coordinate(team[1], team);
  EXPECT_LT(b.speed_scale, 1.0);
  ASSERT_TRUE(b.yield_to);
  EXPECT_EQ(*b.yield_to, 1u);
  ASSERT_TRUE(b.conflict_in_s);
  const CoordinationAdvice a = coordinate(team[0], team);
  EXPECT_DOUBLE_EQ(a.speed_scale, 1.0);
  EXPECT_FALSE(a.yield_to);
  // Swap the roles: now A yields.
  const std::array swapped{crossing_a(Role::support), crossing_b(Role::active)};
  EXPECT_LT(coordinate(swapped[0], swapped).speed_scale, 1.0);
  EXPECT_DOUBLE_EQ(coordinate(swapped[1], swapped).speed_scale, 1.0);
}

struct Player {
  std::uint32_t number;
  Role role;
  Pose2D pose;
  Eigen::Vector2d target;
  Replanner replanner{};
  PathFollower follower{};
};

// Two teammates cross in an empty field, each planning (straight), following its path, and —
// with coordination — sharing its path and taking the advised speed. Returns the smallest
// centre distance over the run; both must have arrived.
double cross(bool coordinated, Role role_a, Role role_b) {
  const Scene scene = test::field_scene();
  std::array<Player, 2> players{Player{1, role_a, {-2.0, 0.0, 0.0}, {2.0, 0.0}},
                                Player{2, role_b, {0.0, -2.0, std::numbers::pi / 2}, {0.0, 2.0}}};
  double min_distance = 1e9;
  const double period = players[0].follower.config().period_s;
  for (int step = 0; step < 200; ++step) {
    std::array<SharedPath, 2> shared;
    for (std::size_t i = 0; i < players.size(); ++i) {
      Player& p = players[i];
      const ReplanOutcome o = p.replanner.update(scene, p.pose.position(), p.target);
      EXPECT_NE(o.update, Update::failed);
      shared[i] = {p.number, p.role, p.replanner.path(), p.follower.config().limits.max_speed};
    }
    for (std::size_t i = 0; i < players.size(); ++i) {
      Player& p = players[i];
      const double scale = coordinated ? coordinate(shared[i], shared).speed_scale : 1.0;
      p.pose = test::drive(p.pose, p.follower.step(p.pose, p.replanner.path(), scale), period);
    }
    min_distance =
        std::min(min_distance, (players[0].pose.position() - players[1].pose.position()).norm());
  }
  for (const Player& p : players)
    EXPECT_LT((p.pose.position() - p.target).norm(), 0.05) << "player " << p.number;
  return min_distance;
}

TEST(Coordination, CrossingTeammatesCollideWithoutCoordination) {
  EXPECT_LT(cross(false, Role::active, Role::support), 2.0 * kRadius);
}

TEST(Coordination, CrossingTeammatesKeepApartWithCoordination) {
  EXPECT_GT(cross(true, Role::active, Role::support), 2.0 * kRadius);
  EXPECT_GT(cross(true, Role::support, Role::strategic), 2.0 * kRadius);
}

}  // namespace
}  // namespace csf::planning
