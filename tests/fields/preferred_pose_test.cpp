// The search for the preferred pose: the grid's optimum refined below the grid's resolution,
// inside the playing area minus the margin, the orientation of the role, the persistence bonus;
// and the reaching tolerances growing with the turning.
#include <gtest/gtest.h>

#include <numbers>

#include "csf/fields/preferred_pose.hpp"

namespace {

namespace f = csf::fields;
using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;

f::FieldDefinition single_term(f::TermShape shape) {
  f::FieldDefinition d;
  d.role = csf::model::Role::support;
  d.terms.push_back(
      {.name = "only", .weight = 1.0, .gate = f::Gate::always, .shape = shape, .where = {}});
  return d;
}

f::Situation far_from(const Vector2d& ball) {
  f::Situation s;
  s.ball = ball;
  s.self = {-4.0, -2.0, 0.0};
  return s;
}

TEST(PreferredPose, RefinesBetweenGridCellsAndFacesTheBall) {
  // One Gaussian point off the 0.1 m grid: refinement has to find it between the cells.
  const auto d = single_term(f::PassOffer{.from_goal = 1.537, .aside = 0.733, .width = 0.5});
  const f::Situation s = far_from({-1.0, -0.3});
  const f::PreferredPose p = f::preferred_pose(f::FieldEvaluator(d, s));
  EXPECT_NEAR(p.pose.x, 4.5 - 1.537, 0.01);
  EXPECT_NEAR(p.pose.y, 0.733, 0.01);
  EXPECT_NEAR(p.value, 1.0, 1e-3);
  EXPECT_FALSE(p.kept_current);
  const Vector2d to_ball = s.ball - p.pose.position();
  EXPECT_NEAR(p.pose.theta, std::atan2(to_ball.y(), to_ball.x()), 1e-9);
}

TEST(PreferredPose, StaysInsideTheAreaMinusTheMargin) {
  // The optimum of the ring is outside the field; the best inside is on the margin's edge.
  auto d = single_term(f::PassOffer{.from_goal = -1.0, .aside = 3.0, .width = 0.5});
  d.area.margin = 0.4;
  d.persistence.bonus = 0.0;  // the field is nearly flat here: no bonus for standing still
  d.facing = f::Facing::opponent_goal;
  const f::PreferredPose p = f::preferred_pose(f::FieldEvaluator(d, far_from({0.0, -1.0})));
  EXPECT_NEAR(p.pose.x, 4.5 - 0.4, 1e-9);
  EXPECT_NEAR(p.pose.y, 2.5 - 0.4, 1e-9);
  EXPECT_NEAR(p.pose.theta, std::atan2(-2.1, 0.4), 1e-9);  // towards (4.5, 0)
}

TEST(PreferredPose, PersistenceKeepsTheCurrentPoseWhenTheNewOneIsOnlyMarginallyBetter) {
  auto d = single_term(f::BallDistance{.distance = 0.0, .width = 1.0});
  f::Situation s = far_from({1.0, 0.5});
  // 0.2 m from the optimum: exp(−0.02) ≈ 0.980, 0.020 worse than the best.
  s.self = {1.2, 0.5, 0.0};
  d.persistence.bonus = 0.03;
  f::PreferredPose p = f::preferred_pose(f::FieldEvaluator(d, s));
  EXPECT_TRUE(p.kept_current);
  EXPECT_DOUBLE_EQ(p.pose.x, 1.2);
  EXPECT_DOUBLE_EQ(p.pose.y, 0.5);
  // The same bonus does not keep a pose that is clearly worse (0.5 m: 0.118 worse).
  s.self = {1.5, 0.5, 0.0};
  p = f::preferred_pose(f::FieldEvaluator(d, s));
  EXPECT_FALSE(p.kept_current);
  EXPECT_NEAR(p.pose.x, 1.0, 0.01);
  // Without a bonus the marginally better pose wins.
  s.self = {1.2, 0.5, 0.0};
  d.persistence.bonus = 0.0;
  EXPECT_FALSE(f::preferred_pose(f::FieldEvaluator(d, s)).kept_current);
}

TEST(PreferredPose, GatedTermsFollowThePhase) {
  f::FieldDefinition d;
  d.role = csf::model::Role::support;
  d.terms.push_back({"defence",
                     1.0,
                     f::Gate::defence,
                     f::PassOffer{.from_goal = 7.0, .aside = 1.0, .width = 0.5},
                     {}});
  d.terms.push_back({"offence",
                     1.0,
                     f::Gate::offence,
                     f::PassOffer{.from_goal = 1.0, .aside = 1.0, .width = 0.5},
                     {}});
  // Ball in the own half (y < 0): fully defensive, the defence point at x = −2.5.
  EXPECT_NEAR(f::preferred_pose(f::FieldEvaluator(d, far_from({-2.0, -0.5}))).pose.x, -2.5, 0.01);
  EXPECT_NEAR(f::preferred_pose(f::FieldEvaluator(d, far_from({2.0, -0.5}))).pose.x, 3.5, 0.01);
}

TEST(PreferredPose, SampledFieldCoversThePlayingArea) {
  const auto d = single_term(f::OwnHalf{.softness = 0.5});
  const f::Situation s = far_from({0.0, 0.0});
  const f::FieldGrid g = f::sample_field(f::FieldEvaluator(d, s), 0.1);
  EXPECT_EQ(g.columns, 90);
  EXPECT_EQ(g.rows, 50);
  ASSERT_EQ(g.values.size(), 4500u);
  EXPECT_DOUBLE_EQ(g.x_min, -4.5);
  EXPECT_GT(g.values.front(), 0.99);  // the corner at the own goal
  EXPECT_LT(g.values.back(), 0.01);   // the corner at the opponent goal
}

TEST(Tolerance, GrowsWithTheTurningNeeded) {
  const f::Tolerance t{.position_min = 0.1,
                       .position_max = 0.5,
                       .angle_min = 0.1,
                       .angle_max = 0.5,
                       .exponent = 1.0};
  const csf::model::Pose2D here{0.0, 0.0, 0.0};
  // Ahead: no turning, the smallest tolerance.
  const auto ahead = f::reach_tolerance(t, here, {1.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(ahead.position, 0.1);
  EXPECT_DOUBLE_EQ(ahead.angle, 0.1);
  // To the side: half of π.
  const auto aside = f::reach_tolerance(t, here, {0.0, 1.0, 0.0});
  EXPECT_NEAR(aside.position, 0.3, 1e-12);
  // Behind: the largest.
  const auto behind = f::reach_tolerance(t, here, {-1.0, 0.0, 0.0});
  EXPECT_NEAR(behind.position, 0.5, 1e-12);
  EXPECT_NEAR(behind.angle, 0.5, 1e-12);
  // Close by, only the orientation counts.
  EXPECT_NEAR(f::required_turning(here, {0.05, 0.0, kPi / 2}, 0.1), kPi / 2, 1e-12);
}

TEST(Tolerance, LargeTurnsLetAPlayerStayWhereSmallOnesDoNot) {
  const f::Tolerance t{.position_min = 0.05,
                       .position_max = 0.4,
                       .angle_min = 0.1,
                       .angle_max = 0.6,
                       .exponent = 1.0};
  // A target 0.3 m behind: it would have to turn round, so it counts as there.
  const csf::model::Pose2D here{0.0, 0.0, 0.0};
  EXPECT_TRUE(f::reached(t, here, {-0.3, 0.0, 0.2}));
  // The same distance straight ahead: it is not there yet.
  EXPECT_FALSE(f::reached(t, here, {0.3, 0.0, 0.0}));
  EXPECT_TRUE(f::reached(t, here, {0.02, 0.0, 0.05}));
}

}  // namespace
