// The goalkeeper's geometry, checked against independent computations: the block point equalises
// the two open angles of the goal seen from the ball, crossings lie on the ball's line, the
// blend ramps as the network's proposition does, the corner stance turns to the ball's side.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <csf/goalkeeper/keeper_geometry.hpp>
#include <csf/skills/body.hpp>

#include "goalie_test_support.hpp"

namespace {

using namespace csf::goalkeeper;
using csf::goalkeeper::test::goal;
using Eigen::Vector2d;

double angle_between(const Vector2d& a, const Vector2d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

TEST(GoalieGeometry, TheLineHeadingPointsTheSensorsIntoTheField) {
  EXPECT_NEAR(line_heading(), -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(sensor_direction(line_heading()), 0.0, 1e-12);
  EXPECT_NEAR(goal().line_x, -4.5 + 0.4, 1e-12);
  EXPECT_NEAR(goal().y_limit, 1.0 - 0.225 + 0.11, 1e-12);
}

TEST(GoalieGeometry, TheBlockPointSplitsTheGoalIntoEqualOpenAngles) {
  for (const Vector2d& ball : {Vector2d(-1.0, 0.0), Vector2d(-2.5, 1.5), Vector2d(-3.0, -1.0),
                               Vector2d(-3.6, 0.7), Vector2d(0.0, -2.0)}) {
    const Vector2d keeper(goal().line_x, block_y(goal(), ball));
    const double to_left = angle_between(goal().left_post - ball, keeper - ball);
    const double to_right = angle_between(goal().right_post - ball, keeper - ball);
    EXPECT_NEAR(to_left, to_right, 1e-9) << ball.transpose();
  }
  EXPECT_NEAR(block_y(goal(), {-1.0, 0.0}), 0.0, 1e-12);  // straight in front: the centre
}

TEST(GoalieGeometry, TheBlockPointStaysBetweenThePosts) {
  // Far out to the side the bisector would leave the goal; beside and behind the line the ball's
  // own y is the nearest the keeper gets.
  EXPECT_NEAR(block_y(goal(), {-3.9, 2.4}), goal().y_limit, 1e-12);
  EXPECT_NEAR(block_y(goal(), {-4.3, -1.8}), -goal().y_limit, 1e-12);
  EXPECT_NEAR(block_y(goal(), {-4.3, 0.3}), 0.3, 1e-12);
}

TEST(GoalieGeometry, ABallCrossesTheLineWhereItsPathMeetsIt) {
  const Vector2d from(-1.5, 1.2), velocity(-2.0, -0.6);
  const auto y = ball_crossing_y(goal(), from, velocity, 0.4);
  ASSERT_TRUE(y.has_value());
  EXPECT_NEAR(*y, 1.2 - 0.6 * (goal().line_x + 1.5) / -2.0, 1e-12);
  EXPECT_FALSE(ball_crossing_y(goal(), from, {2.0, -0.6}, 0.4));  // moving away
  EXPECT_FALSE(ball_crossing_y(goal(), from, {0.0, 1.0}, 0.4));   // along the line
  EXPECT_FALSE(ball_crossing_y(goal(), from, {-1.0, 0.0}, 0.4));  // stops after 1.25 m
  EXPECT_TRUE(ball_crossing_y(goal(), from, {-1.0, 0.0}, 0.0));   // without friction it arrives
  EXPECT_FALSE(ball_crossing_y(goal(), {-4.3, 0.0}, {-1.0, 0.0}, 0.4));  // behind the line
}

TEST(GoalieGeometry, TheBlendRampsLikeTheNetworksBallFastToGoal) {
  EXPECT_DOUBLE_EQ(intercept_weight(0.2, 0.5, 1.2), 0.0);
  EXPECT_DOUBLE_EQ(intercept_weight(0.85, 0.5, 1.2), 0.5);
  EXPECT_DOUBLE_EQ(intercept_weight(2.0, 0.5, 1.2), 1.0);
  EXPECT_DOUBLE_EQ(intercept_weight(-1.0, 0.5, 1.2), 0.0);  // moving away
  EXPECT_DOUBLE_EQ(intercept_weight(NAN, 0.5, 1.2), 0.0);
}

TEST(GoalieGeometry, TheCornerStanceTurnsTheSensorsToTheBallsSide) {
  const double quarter = std::numbers::pi / 2;
  const CornerStance left = corner_stance(goal(), {-4.0, 1.7}, quarter);
  EXPECT_NEAR(left.y, goal().y_limit, 1e-12);
  const Vector2d from_left = Vector2d(-4.0, 1.7) - Vector2d(goal().line_x, left.y);
  EXPECT_NEAR(sensor_direction(left.heading), std::atan2(from_left.y(), from_left.x()), 1e-12);
  const CornerStance right = corner_stance(goal(), {-4.0, -1.7}, quarter);
  EXPECT_NEAR(right.y, -goal().y_limit, 1e-12);
  EXPECT_NEAR(sensor_direction(right.heading), -sensor_direction(left.heading), 1e-12);
  // A ball behind the keeper's line: the turn stops at max_turn.
  EXPECT_NEAR(sensor_direction(corner_stance(goal(), {-4.4, 2.0}, quarter).heading), quarter,
              1e-12);
  EXPECT_NEAR(sensor_direction(corner_stance(goal(), {-4.4, 2.0}, 0.5).heading), 0.5, 1e-12);
}

// Distance from `p` to the body of a keeper at (line_x, y) with its heading along the line.
double distance_to_keeper(const Vector2d& p, double y) {
  const csf::skills::Body body;
  return std::hypot(std::max(0.0, std::abs(p.x() - goal().line_x) - body.width / 2),
                    std::max(0.0, std::abs(p.y() - y) - body.length / 2));
}

TEST(GoalieGeometry, TheKeeperLeavesATeammateBesideItRoomToTurn) {
  constexpr double kRadius = 0.3085;  // the teammate's circumscribed circle
  constexpr double kMargin = 0.05;
  // A teammate right in front of the keeper's line, where the keeper would block: the keeper
  // stands aside, on its own side, just far enough for the teammate's circle to clear its body.
  const Vector2d mate(goal().line_x + 0.3, 0.1);
  const double y = room_y(goal(), 0.0, -0.2, {mate}, kRadius, kMargin);
  EXPECT_LT(y, mate.y());
  EXPECT_NEAR(distance_to_keeper(mate, y), kRadius + kMargin, 1e-9);
  // From the other side it stands aside the other way.
  const double other = room_y(goal(), 0.0, 0.3, {mate}, kRadius, kMargin);
  EXPECT_GT(other, mate.y());
  EXPECT_NEAR(distance_to_keeper(mate, other), kRadius + kMargin, 1e-9);
  // A target that leaves the room already, or a teammate far enough in front, changes nothing.
  EXPECT_EQ(room_y(goal(), 0.8, 0.5, {mate}, kRadius, kMargin), 0.8);
  EXPECT_EQ(room_y(goal(), 0.0, 0.5, {{goal().line_x + 0.6, 0.0}}, kRadius, kMargin), 0.0);
  // Near the post it goes no farther than its line allows.
  EXPECT_NEAR(room_y(goal(), 0.6, 0.7, {{goal().line_x + 0.2, 0.5}}, kRadius, kMargin),
              goal().y_limit, 1e-12);
  // A teammate's unknown position is ignored.
  EXPECT_EQ(room_y(goal(), 0.0, 0.5, {{std::nan(""), 0.0}}, kRadius, kMargin), 0.0);
}

}  // namespace
