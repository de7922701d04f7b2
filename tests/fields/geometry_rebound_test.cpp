// Rebound shots off walls, billiard and calibrated, and shots traced through their rebounds.
#include "csf/fields/geometry_rebound.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "csf/error.hpp"

namespace csf::fields {
namespace {

using V = Eigen::Vector2d;
constexpr double kTol = 1e-12;
// The walled 2001 field's inner faces: side walls at y = ±2.5, end walls at x = ±4.5 beside the
// goals (|y| >= 1).
const Segment kLeftWall{V(-4.5, 2.5), V(4.5, 2.5)};
const Segment kRightWall{V(4.5, -2.5), V(-4.5, -2.5)};
const std::vector<Segment> kWalls{kLeftWall,
                                  kRightWall,
                                  {V(4.5, 1), V(4.5, 2.5)},
                                  {V(4.5, -2.5), V(4.5, -1)},
                                  {V(-4.5, 2.5), V(-4.5, 1)},
                                  {V(-4.5, -1), V(-4.5, -2.5)}};

void expect_near(const V& actual, const V& expected, double tol = kTol) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
}

TEST(FieldsRebound, BilliardMirrorsTheTarget) {
  // Target (2, 0) mirrored at y = 2.5 is (2, 5); the line from (0, 0) meets the wall at x = 1.
  const std::optional<Rebound> r = rebound(V(0, 0), V(2, 0), kLeftWall);
  ASSERT_TRUE(r);
  expect_near(r->bounce, V(1, 2.5));
  expect_near(r->incoming.a, V(0, 0));
  expect_near(r->incoming.b, V(1, 2.5));
  expect_near(r->outgoing.b, V(2, 0));
  EXPECT_NEAR(r->angle_in, std::atan2(2.5, 1.0), kTol);
  EXPECT_NEAR(r->angle_out, r->angle_in, kTol);
  EXPECT_NEAR(r->length, 2 * std::sqrt(1 + 2.5 * 2.5), kTol);
  // The wall's direction does not matter.
  const std::optional<Rebound> flipped = rebound(V(0, 0), V(2, 0), {kLeftWall.b, kLeftWall.a});
  ASSERT_TRUE(flipped);
  expect_near(flipped->bounce, V(1, 2.5));
  // Off the right wall (start and target to its right when walking along it).
  const std::optional<Rebound> other = rebound(V(0, 0), V(2, 0), kRightWall);
  ASSERT_TRUE(other);
  expect_near(other->bounce, V(1, -2.5));
}

TEST(FieldsRebound, BouncePointMustBeOnTheWall) {
  EXPECT_FALSE(rebound(V(0, 0), V(2, 0), Segment{V(2, 2.5), V(4, 2.5)}));
  // Exactly at the wall's end: still on it.
  const std::optional<Rebound> r = rebound(V(0, 0), V(2, 0), Segment{V(1, 2.5), V(3, 2.5)});
  ASSERT_TRUE(r);
  expect_near(r->bounce, V(1, 2.5));
  // Straight at the goal: the end walls beside it are not hit.
  EXPECT_FALSE(rebound(V(0, 0), V(3, 0), kWalls[2]));
}

TEST(FieldsRebound, SidesOfTheWall) {
  EXPECT_FALSE(rebound(V(0, 0), V(2, 3), kLeftWall));    // target beyond the wall
  EXPECT_FALSE(rebound(V(0, 2.5), V(2, 0), kLeftWall));  // start on the wall line
  EXPECT_FALSE(rebound(V(0, 0), V(2, 2.5), kLeftWall));  // target on the wall line
}

TEST(FieldsRebound, StraightBackAlongTheNormal) {
  const std::optional<Rebound> r = rebound(V(0, 0), V(0, 1), kLeftWall);
  ASSERT_TRUE(r);
  expect_near(r->bounce, V(0, 2.5));
  EXPECT_NEAR(r->angle_in, std::numbers::pi / 2, kTol);
  EXPECT_NEAR(r->length, 4.0, kTol);
  // Calibrated: a head-on ball would have to leave at k · 90°, but along the normal it cannot.
  EXPECT_FALSE(rebound(V(0, 0), V(0, 1), kLeftWall, 0.8));
}

TEST(FieldsRebound, CalibratedCoefficientScalesTheOutgoingAngle) {
  // k = 0.5 from (−3, 0) to (3, 0) off y = 2.5: the ball leaves at half the angle it came in, so
  // the bounce moves towards the start (hand-solved: x = −1.46644…, 58.5° in, 29.2° out).
  std::optional<Rebound> r = rebound(V(-3, 0), V(3, 0), kLeftWall, 0.5);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->bounce.x(), -1.466441431158124, 1e-9);
  EXPECT_NEAR(r->bounce.y(), 2.5, kTol);
  EXPECT_NEAR(r->angle_in, 1.020565082090142, 1e-9);
  EXPECT_NEAR(r->angle_out, 0.5 * r->angle_in, 1e-9);
  r = rebound(V(-3, 0), V(3, 0), kLeftWall, 1.5);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->bounce.x(), 0.8582170656505632, 1e-9);
  EXPECT_NEAR(r->angle_out, 1.5 * r->angle_in, 1e-9);
  // A k barely off 1 lands where the mirror puts the billiard bounce.
  r = rebound(V(-1, 0.5), V(3, -1), kLeftWall, 1 + 1e-9);
  const std::optional<Rebound> billiard = rebound(V(-1, 0.5), V(3, -1), kLeftWall);
  ASSERT_TRUE(r && billiard);
  expect_near(r->bounce, billiard->bounce, 1e-7);
}

TEST(FieldsRebound, CalibratedBounceMustBeOnTheWall) {
  // The k = 0.5 bounce of the test above is at x = −1.466: not on a wall from x = 0 on.
  EXPECT_FALSE(rebound(V(-3, 0), V(3, 0), Segment{V(0, 2.5), V(4.5, 2.5)}, 0.5));
  const std::optional<Rebound> r = rebound(V(-3, 0), V(3, 0), Segment{V(-2, 2.5), V(0, 2.5)}, 0.5);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->bounce.x(), -1.466441431158124, 1e-9);
}

TEST(FieldsRebound, CalibratedFromRightUnderTheWall) {
  // A start a micrometre under the wall: angle_in changes fast along the wall, the bounce is
  // still found and the angles still match.
  const std::optional<Rebound> r = rebound(V(0, 2.5 - 1e-6), V(3, 0), kLeftWall, 0.5);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->angle_out, 0.5 * r->angle_in, 1e-6);
  EXPECT_GT(r->bounce.x(), 0.0);
  EXPECT_LT(r->bounce.x(), 3.0);
}

TEST(FieldsRebound, CalibrationWithoutSolution) {
  // The target steep under the wall, k small: even a bounce right above the start leaves too
  // flat to come down to it.
  EXPECT_FALSE(rebound(V(0, 0), V(0.1, 2.4), kLeftWall, 0.1));
}

TEST(FieldsRebound, AllWallsShortestFirst) {
  const std::vector<Rebound> r = rebounds(V(0, 0), V(3, 0.5), kWalls);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].wall, 0u);  // the target is nearer the left wall: the shorter rebound
  EXPECT_EQ(r[1].wall, 1u);
  EXPECT_LT(r[0].length, r[1].length);
  // From (3, 2) to (3, 1.5): straight up and back off the left wall (0.5 + 1 m), off the end
  // wall beside the goal at (4.5, 1.75) (2 · 1.52 m), straight down and back off the right wall
  // (4.5 + 4 m), off the far end wall at (−4.5, 1.75) (2 · 7.50 m); the goal mouth is missed.
  const std::vector<Rebound> end = rebounds(V(3, 2), V(3, 1.5), kWalls);
  ASSERT_EQ(end.size(), 4u);
  EXPECT_EQ(end[0].wall, 0u);
  EXPECT_NEAR(end[0].length, 1.5, kTol);
  EXPECT_EQ(end[1].wall, 2u);
  expect_near(end[1].bounce, V(4.5, 1.75));
  EXPECT_NEAR(end[1].length, 2 * std::hypot(1.5, 0.25), kTol);
  EXPECT_EQ(end[2].wall, 1u);
  EXPECT_NEAR(end[2].length, 8.5, kTol);
  EXPECT_EQ(end[3].wall, 4u);
  expect_near(end[3].bounce, V(-4.5, 1.75));
}

TEST(FieldsRebound, BadInputIsAnError) {
  EXPECT_THROW(rebound(V(0, 0), V(1, 0), Segment{V(1, 1), V(1, 1)}), Error);
  EXPECT_THROW(rebound(V(0, 0), V(1, 0), kLeftWall, 0.0), Error);
  EXPECT_THROW(rebound(V(0, 0), V(1, 0), kLeftWall, -1.0), Error);
  EXPECT_THROW(rebound(V(0, std::nan("")), V(1, 0), kLeftWall), Error);
}

TEST(FieldsShotTrace, ReflectsUpToTheBounceLimit) {
  const std::vector<Segment> box{
      kLeftWall, kRightWall, {V(4.5, -2.5), V(4.5, 2.5)}, {V(-4.5, -2.5), V(-4.5, 2.5)}};
  // 45° from the centre spot: the left wall at (2.5, 2.5), then the end wall at (4.5, 0.5).
  ShotTrace t = trace_shot(V(0, 0), V(1, 1), box, 10.0, 1);
  ASSERT_EQ(t.legs.size(), 2u);
  ASSERT_EQ(t.walls.size(), 1u);
  EXPECT_EQ(t.walls[0], 0u);
  expect_near(t.legs[0].b, V(2.5, 2.5));
  expect_near(t.legs[1].b, V(4.5, 0.5));  // stops at the second wall: one bounce allowed
  EXPECT_NEAR(t.length, 4.5 * std::sqrt(2.0), kTol);

  t = trace_shot(V(0, 0), V(1, 1), box, 10.0, 2);
  ASSERT_EQ(t.legs.size(), 3u);
  EXPECT_EQ(t.walls, (std::vector<std::size_t>{0, 2}));
  const double rest = (10.0 - 4.5 * std::sqrt(2.0)) / std::sqrt(2.0);
  expect_near(t.legs[2].b, V(4.5 - rest, 0.5 - rest), 1e-12);
  EXPECT_NEAR(t.length, 10.0, kTol);

  t = trace_shot(V(0, 0), V(1, 1), box, 2.0, 3);  // too short to reach any wall
  ASSERT_EQ(t.legs.size(), 1u);
  EXPECT_TRUE(t.walls.empty());
  expect_near(t.legs[0].b, V(std::sqrt(2.0), std::sqrt(2.0)));
}

TEST(FieldsShotTrace, CalibratedAndHeadOn) {
  const std::vector<Segment> walls{kLeftWall};
  ShotTrace t = trace_shot(V(0, 0), V(1, 1), walls, 2.5 * std::sqrt(2.0) + 1.0, 1, 0.5);
  ASSERT_EQ(t.legs.size(), 2u);
  const V out = (t.legs[1].b - t.legs[1].a).normalized();
  EXPECT_NEAR(std::atan2(-out.y(), out.x()), std::numbers::pi / 8, kTol);  // 45° in, 22.5° out
  EXPECT_NEAR(t.legs[1].length(), 1.0, kTol);

  t = trace_shot(V(0, 0), V(0, 1), walls, 4.0, 1, 0.5);
  ASSERT_EQ(t.legs.size(), 2u);
  expect_near(t.legs[1].b, V(0, 1));  // straight back

  t = trace_shot(V(0, 0), V(1, 1), walls, 10.0, 1, 3.0);  // 135° clamped to 90°: straight down
  ASSERT_EQ(t.legs.size(), 2u);
  expect_near(t.legs[1].b, V(2.5, 2.5 - (10.0 - 2.5 * std::sqrt(2.0))), 1e-12);
}

TEST(FieldsShotTrace, BadInputIsAnError) {
  EXPECT_THROW(trace_shot(V(0, 0), V(0, 0), kWalls, 1.0), Error);
  EXPECT_THROW(trace_shot(V(0, 0), V(1, 0), kWalls, 0.0), Error);
  EXPECT_THROW(trace_shot(V(0, 0), V(1, 0), kWalls, 1.0, -1), Error);
  EXPECT_THROW(trace_shot(V(0, 0), V(1, 0), kWalls, 1.0, 1, 0.0), Error);
}

}  // namespace
}  // namespace csf::fields
