// Free angular intervals of a goal mouth seen from a point.
#include "csf/fields/geometry_goal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "csf/error.hpp"
#include "csf/fields/geometry.hpp"
#include "csf/model/geometry.hpp"

namespace csf::fields {
namespace {

using V = Eigen::Vector2d;
constexpr double kTol = 1e-12;
constexpr double kPi = std::numbers::pi;
// The goals of the 9 m × 5 m field: goal lines at x = ±4.5, posts at y = ±1.
const GoalMouth kOpponent{V(4.5, -1), V(4.5, 1)};
const GoalMouth kOwn{V(-4.5, 1), V(-4.5, -1)};
const double kHalfMouth = std::atan(1 / 4.5);  // half the mouth seen from the centre spot

void expect_near(const V& actual, const V& expected, double tol = kTol) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
}

TEST(FieldsGoalIntervals, EmptyGoalIsOneInterval) {
  const GoalView v = free_goal_intervals(V(0, 0), kOpponent, {});
  EXPECT_EQ(v.viewer, GoalView::Viewer::in_front);
  EXPECT_NEAR(v.mouth_width, 0.4373378917478839, kTol);
  ASSERT_EQ(v.free.size(), 1u);
  const FreeInterval& i = v.free[0];
  EXPECT_NEAR(i.start_bearing, -kHalfMouth, kTol);
  EXPECT_NEAR(i.end_bearing, kHalfMouth, kTol);
  EXPECT_NEAR(i.width, 2 * kHalfMouth, kTol);
  expect_near(i.start_point, kOpponent.right_post);
  expect_near(i.end_point, kOpponent.left_post);
  EXPECT_NEAR(i.centre_bearing, 0.0, kTol);
  expect_near(i.centre_point, V(4.5, 0));
  EXPECT_NEAR(v.free_width, v.mouth_width, kTol);
  ASSERT_TRUE(v.widest);
  EXPECT_NEAR(v.widest->width, i.width, kTol);
}

TEST(FieldsGoalIntervals, ARobotInTheMiddleSplitsTheMouth) {
  const std::vector<Disc> robots{{V(2.25, 0), 0.25}};
  const GoalView v = free_goal_intervals(V(0, 0), kOpponent, robots);
  ASSERT_EQ(v.free.size(), 2u);
  const double shadow = std::asin(0.25 / 2.25);  // 0.11134...
  const double edge = 4.5 * std::tan(shadow);    // 0.50311... on the goal line
  EXPECT_NEAR(v.free[0].start_bearing, -kHalfMouth, kTol);
  EXPECT_NEAR(v.free[0].end_bearing, -shadow, kTol);
  expect_near(v.free[0].start_point, V(4.5, -1));
  expect_near(v.free[0].end_point, V(4.5, -edge));
  EXPECT_NEAR(edge, 0.5031152949374527, 1e-15);
  EXPECT_NEAR(v.free[1].start_bearing, shadow, kTol);
  EXPECT_NEAR(v.free[1].end_bearing, kHalfMouth, kTol);
  expect_near(v.free[1].start_point, V(4.5, edge));
  EXPECT_NEAR(v.free_width, 2 * (kHalfMouth - shadow), kTol);
  // Equal widths: the first (right post's side) is the widest.
  ASSERT_TRUE(v.widest);
  EXPECT_NEAR(v.widest->centre_bearing, -(kHalfMouth + shadow) / 2, kTol);
  expect_near(v.widest->centre_point, V(4.5, -4.5 * std::tan((kHalfMouth + shadow) / 2)));
}

TEST(FieldsGoalIntervals, WidestIsTheBiggerGap) {
  // Shadow [−0.022, 0.200] rad of the mouth's [−0.219, 0.219]: the right post's side is wider.
  const std::vector<Disc> robots{{V(2.25, 0.2), 0.25}};
  const GoalView v = free_goal_intervals(V(0, 0), kOpponent, robots);
  ASSERT_EQ(v.free.size(), 2u);
  ASSERT_TRUE(v.widest);
  EXPECT_NEAR(v.widest->start_bearing, v.free[0].start_bearing, kTol);
  EXPECT_GT(v.free[0].width, v.free[1].width);
  const double centre = std::atan2(0.2, 2.25), half = std::asin(0.25 / std::hypot(2.25, 0.2));
  EXPECT_NEAR(v.free[0].end_bearing, centre - half, kTol);
  EXPECT_NEAR(v.free[1].start_bearing, centre + half, kTol);
}

TEST(FieldsGoalIntervals, AShadowOverAPost) {
  // Centred on the left post's bearing (0.5 / 2.25 = 1 / 4.5): only the right part stays free.
  const std::vector<Disc> robots{{V(2.25, 0.5), 0.25}};
  const GoalView v = free_goal_intervals(V(0, 0), kOpponent, robots);
  ASSERT_EQ(v.free.size(), 1u);
  EXPECT_NEAR(v.free[0].start_bearing, -kHalfMouth, kTol);
  EXPECT_NEAR(v.free[0].end_bearing, kHalfMouth - std::asin(0.25 / std::hypot(2.25, 0.5)), kTol);
}

TEST(FieldsGoalIntervals, OverlappingShadowsMerge) {
  const std::vector<Disc> robots{{V(2.25, 0.2), 0.25}, {V(2.25, 0), 0.25}};
  const GoalView v = free_goal_intervals(V(0, 0), kOpponent, robots);
  ASSERT_EQ(v.free.size(), 2u);
  EXPECT_NEAR(v.free[0].end_bearing, -std::asin(0.25 / 2.25), kTol);
  EXPECT_NEAR(v.free[1].start_bearing,
              std::atan2(0.2, 2.25) + std::asin(0.25 / std::hypot(2.25, 0.2)), kTol);
}

TEST(FieldsGoalIntervals, FullyBlockedGoal) {
  const std::vector<Disc> keeper{{V(1, 0), 0.5}};  // shadow ±30°, the mouth only ±12.5°
  const GoalView v = free_goal_intervals(V(0, 0), kOpponent, keeper);
  EXPECT_EQ(v.viewer, GoalView::Viewer::in_front);
  EXPECT_GT(v.mouth_width, 0.0);
  EXPECT_TRUE(v.free.empty());
  EXPECT_EQ(v.free_width, 0.0);
  EXPECT_FALSE(v.widest);
}

TEST(FieldsGoalIntervals, OwnGoalAcrossTheAngleCut) {
  const std::vector<Disc> robots{{V(-2.25, 0), 0.25}};
  GoalView v = free_goal_intervals(V(0, 0), kOwn, {});
  ASSERT_EQ(v.free.size(), 1u);
  EXPECT_NEAR(v.free[0].start_bearing, kPi - kHalfMouth, kTol);  // towards (−4.5, 1)
  EXPECT_NEAR(v.free[0].end_bearing, -kPi + kHalfMouth, kTol);   // towards (−4.5, −1)
  EXPECT_NEAR(v.free[0].width, 2 * kHalfMouth, kTol);
  EXPECT_NEAR(std::abs(v.free[0].centre_bearing), kPi, kTol);
  expect_near(v.free[0].centre_point, V(-4.5, 0));

  v = free_goal_intervals(V(0, 0), kOwn, robots);
  ASSERT_EQ(v.free.size(), 2u);
  const double shadow = std::asin(0.25 / 2.25);
  EXPECT_NEAR(v.free[0].end_bearing, kPi - shadow, kTol);
  expect_near(v.free[0].start_point, V(-4.5, 1));
  expect_near(v.free[0].end_point, V(-4.5, 4.5 * std::tan(shadow)));
  EXPECT_NEAR(v.free[1].start_bearing, -kPi + shadow, kTol);
  expect_near(v.free[1].end_point, V(-4.5, -1));
}

TEST(FieldsGoalIntervals, DiscsAtAndBehindTheGoalLine) {
  // Wholly behind the line (in the goal): nothing shadowed.
  std::vector<Disc> robots{{V(5.0, 0), 0.25}};
  GoalView v = free_goal_intervals(V(0, 0), kOpponent, robots);
  ASSERT_EQ(v.free.size(), 1u);
  EXPECT_NEAR(v.free[0].width, v.mouth_width, kTol);
  // Straddling, centre 0.2 behind: only its chord on the line, (4.5, ±0.15), is in the way; the
  // tangent points lie behind the line (x ≈ 4.687).
  robots = {{V(4.7, 0), 0.25}};
  v = free_goal_intervals(V(0, 0), kOpponent, robots);
  ASSERT_EQ(v.free.size(), 2u);
  EXPECT_NEAR(v.free[0].end_bearing, -std::atan(0.15 / 4.5), kTol);
  expect_near(v.free[0].end_point, V(4.5, -0.15));
  expect_near(v.free[1].start_point, V(4.5, 0.15));
  // Straddling, centre on the line: its tangent points are in front, so the tangent cone counts.
  robots = {{V(4.5, 0), 0.25}};
  v = free_goal_intervals(V(0, 0), kOpponent, robots);
  ASSERT_EQ(v.free.size(), 2u);
  EXPECT_NEAR(v.free[0].end_bearing, -std::asin(0.25 / 4.5), kTol);
}

TEST(FieldsGoalIntervals, ViewerBehindOrOnTheGoalLine) {
  GoalView v = free_goal_intervals(V(5, 0), kOpponent, {});
  EXPECT_EQ(v.viewer, GoalView::Viewer::behind_goal_line);
  EXPECT_TRUE(v.free.empty());
  EXPECT_FALSE(v.widest);
  EXPECT_EQ(free_goal_intervals(V(-5, 0.5), kOwn, {}).viewer, GoalView::Viewer::behind_goal_line);
  v = free_goal_intervals(V(4.5, 0), kOpponent, {});  // the ball on the goal line, in the mouth
  EXPECT_EQ(v.viewer, GoalView::Viewer::on_goal_line);
  EXPECT_TRUE(v.free.empty());
  EXPECT_EQ(v.mouth_width, 0.0);
  EXPECT_EQ(free_goal_intervals(V(4.5, 2), kOpponent, {}).viewer, GoalView::Viewer::on_goal_line);
}

TEST(FieldsGoalIntervals, ViewerCloseToTheGoalLine) {
  GoalView v = free_goal_intervals(V(4.4, 0), kOpponent, {});
  EXPECT_NEAR(v.mouth_width, 2 * std::atan(1 / 0.1), kTol);
  ASSERT_EQ(v.free.size(), 1u);
  expect_near(v.free[0].start_point, kOpponent.right_post);
  expect_near(v.free[0].centre_point, V(4.5, 0));
  // A hair in front: the mouth spans almost π, and nothing turns into NaN.
  v = free_goal_intervals(V(4.5 - 1e-12, 0.3), kOpponent, {});
  EXPECT_EQ(v.viewer, GoalView::Viewer::in_front);
  EXPECT_NEAR(v.mouth_width, kPi, 1e-9);
  ASSERT_EQ(v.free.size(), 1u);
  EXPECT_TRUE(std::isfinite(v.free[0].centre_point.y()));
  EXPECT_NEAR(v.free[0].centre_point.x(), 4.5, 1e-9);
}

TEST(FieldsGoalIntervals, ViewerInsideAnObstacle) {
  std::vector<Disc> robots{{V(0, 0.1), 0.25}};
  GoalView v = free_goal_intervals(V(0, 0), kOpponent, robots);
  EXPECT_EQ(v.viewer, GoalView::Viewer::inside_obstacle);
  EXPECT_TRUE(v.free.empty());
  robots = {{V(0, 0.25), 0.25}};  // on the rim
  EXPECT_EQ(free_goal_intervals(V(0, 0), kOpponent, robots).viewer,
            GoalView::Viewer::inside_obstacle);
  robots = {{V(0, 0.3), 0.25}};
  EXPECT_EQ(free_goal_intervals(V(0, 0), kOpponent, robots).viewer, GoalView::Viewer::in_front);
  EXPECT_EQ(free_goal_intervals(V(0, 0), kOpponent, robots, 0.1).viewer,
            GoalView::Viewer::inside_obstacle);
}

TEST(FieldsGoalIntervals, BadInputIsAnError) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Disc> bad{{V(1, 0), -1}};
  EXPECT_THROW(free_goal_intervals(V(0, 0), GoalMouth{V(4.5, 1), V(4.5, 1)}, {}), Error);
  EXPECT_THROW(free_goal_intervals(V(nan, 0), kOpponent, {}), Error);
  EXPECT_THROW(free_goal_intervals(V(0, 0), kOpponent, bad), Error);
  EXPECT_THROW(free_goal_intervals(V(0, 0), kOpponent, {}, -0.1), Error);
}

// Against brute force: a direction in the mouth is free exactly when the straight segment from
// the viewer to the goal line meets no disc. Random viewers and robots, some in the goal mouth.
TEST(FieldsGoalIntervals, AgreesWithSampledSegments) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> x(-1.0, 4.4), y(-2.4, 2.4), gx(3.5, 5.0), gy(-1.5, 1.5),
      radius(0.05, 0.4);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const V viewer(x(rng), y(rng));
    std::vector<Disc> robots;
    for (int i = 0; i < 7; ++i) {
      robots.push_back({i < 3 ? V(gx(rng), gy(rng)) : V(x(rng), y(rng)), radius(rng)});
    }
    const GoalView v = free_goal_intervals(viewer, kOpponent, robots);
    if (v.viewer != GoalView::Viewer::in_front) continue;
    double free_sum = 0;
    for (const FreeInterval& i : v.free) free_sum += i.width;
    EXPECT_NEAR(free_sum, v.free_width, 1e-12);
    for (int s = 0; s <= 200; ++s) {
      const V on_line(4.5, -1 + 2.0 * s / 200);
      const V d = on_line - viewer;
      const double bearing = std::atan2(d.y(), d.x());
      bool in_free = false, near_edge = false;
      for (const FreeInterval& i : v.free) {
        const double from_start = csf::model::normalize_angle(bearing - i.start_bearing);
        const double to_end = csf::model::normalize_angle(i.end_bearing - bearing);
        if (from_start >= 0 && to_end >= 0) in_free = true;
        if (std::abs(from_start) < 1e-7 || std::abs(to_end) < 1e-7) near_edge = true;
      }
      bool blocked = false;
      for (const Disc& r : robots) blocked = blocked || first_contact({viewer, on_line}, r);
      if (near_edge) continue;
      ++checked;
      EXPECT_EQ(in_free, !blocked) << "viewer (" << viewer.x() << ", " << viewer.y() << ") to ("
                                   << on_line.x() << ", " << on_line.y() << ")";
      if (in_free == blocked) break;  // one report per configuration
    }
  }
  EXPECT_GT(checked, 10000);
}

}  // namespace
}  // namespace csf::fields
