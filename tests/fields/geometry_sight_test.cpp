// Line of sight and objects between a player and a target (eq. 16's u_o).
#include "csf/fields/geometry_sight.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "csf/error.hpp"

namespace csf::fields {
namespace {

using V = Eigen::Vector2d;
constexpr double kTol = 1e-12;

template <class F>
void expect_range_error(F&& f) {
  try {
    f();
    ADD_FAILURE() << "no csf::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::parameter_range) << e.what();
  }
}

TEST(FieldsLineOfSight, FreeWhenEverythingIsAside) {
  const std::vector<Disc> robots{{V(1.5, 1), 0.25}, {V(-1, 0), 0.5}, {V(3.5, 0), 0.4}};
  const std::vector<Segment> walls{{V(-4.5, 2.5), V(4.5, 2.5)}};
  const LineOfSight s = line_of_sight(V(0, 0), V(3, 0), robots, walls);
  EXPECT_TRUE(s.free);
  EXPECT_TRUE(s.blockers.empty());
}

TEST(FieldsLineOfSight, BlockersComeInOrderAlongTheLine) {
  const std::vector<Disc> robots{{V(2, 0.1), 0.25}, {V(1, -0.1), 0.25}, {V(2, 2), 0.25}};
  const std::vector<Segment> walls{{V(2.5, -1), V(2.5, 1)}};
  const LineOfSight s = line_of_sight(V(0, 0), V(3, 0), robots, walls);
  ASSERT_FALSE(s.free);
  ASSERT_EQ(s.blockers.size(), 3u);
  const double half_chord = std::sqrt(0.25 * 0.25 - 0.1 * 0.1);
  EXPECT_EQ(s.blockers[0].kind, Blocker::Kind::disc);
  EXPECT_EQ(s.blockers[0].index, 1u);
  EXPECT_NEAR(s.blockers[0].distance, 1 - half_chord, kTol);
  EXPECT_NEAR(s.blockers[0].point.x(), 1 - half_chord, kTol);
  EXPECT_NEAR(s.blockers[0].point.y(), 0.0, kTol);
  EXPECT_EQ(s.blockers[1].index, 0u);
  EXPECT_NEAR(s.blockers[1].distance, 2 - half_chord, kTol);
  EXPECT_EQ(s.blockers[2].kind, Blocker::Kind::wall);
  EXPECT_EQ(s.blockers[2].index, 0u);
  EXPECT_NEAR(s.blockers[2].distance, 2.5, kTol);
}

TEST(FieldsLineOfSight, DiagonalLineGivesPointsOnIt) {
  const std::vector<Disc> robots{{V(2, 2), 0.5}};
  const LineOfSight s = line_of_sight(V(0, 0), V(3, 3), robots, {});
  ASSERT_EQ(s.blockers.size(), 1u);
  const double d = 2 * std::sqrt(2.0) - 0.5;  // centre on the line: enters half a radius early
  EXPECT_NEAR(s.blockers[0].distance, d, kTol);
  EXPECT_NEAR(s.blockers[0].point.x(), d / std::sqrt(2.0), kTol);
  EXPECT_NEAR(s.blockers[0].point.y(), d / std::sqrt(2.0), kTol);
}

TEST(FieldsLineOfSight, TouchingBlocksAndInflationGrowsDiscs) {
  const std::vector<Disc> touching{{V(1.5, 0.5), 0.5}};
  LineOfSight s = line_of_sight(V(0, 0), V(3, 0), touching, {});
  ASSERT_EQ(s.blockers.size(), 1u);
  EXPECT_NEAR(s.blockers[0].distance, 1.5, kTol);

  const std::vector<Disc> near{{V(1.5, 0.625), 0.5}};
  EXPECT_TRUE(line_of_sight(V(0, 0), V(3, 0), near, {}).free);
  s = line_of_sight(V(0, 0), V(3, 0), near, {}, 0.125);  // 0.625 − 0.5: now touching
  ASSERT_EQ(s.blockers.size(), 1u);
  EXPECT_NEAR(s.blockers[0].distance, 1.5, kTol);
  s = line_of_sight(V(0, 0), V(3, 0), near, {}, 0.25);
  ASSERT_EQ(s.blockers.size(), 1u);
  EXPECT_NEAR(s.blockers[0].distance, 1.5 - std::sqrt(0.75 * 0.75 - 0.625 * 0.625), kTol);
}

TEST(FieldsLineOfSight, EndsInsideDiscs) {
  // A target inside a robot (the receiver's disc left in): blocked where the line enters it.
  const std::vector<Disc> receiver{{V(3, 0), 0.25}};
  LineOfSight s = line_of_sight(V(0, 0), V(3, 0), receiver, {});
  ASSERT_EQ(s.blockers.size(), 1u);
  EXPECT_NEAR(s.blockers[0].distance, 2.75, kTol);
  // The player's own disc left in: blocked at once.
  const std::vector<Disc> own{{V(0, 0), 0.25}};
  s = line_of_sight(V(0, 0), V(3, 0), own, {});
  ASSERT_EQ(s.blockers.size(), 1u);
  EXPECT_EQ(s.blockers[0].distance, 0.0);
}

TEST(FieldsLineOfSight, CoincidentEndsAreAPoint) {
  const std::vector<Disc> robots{{V(1, 1.2), 0.25}, {V(3, 3), 0.25}};
  const std::vector<Segment> walls{{V(0, 1), V(2, 1)}};
  LineOfSight s = line_of_sight(V(1, 1), V(1, 1), robots, walls);
  ASSERT_EQ(s.blockers.size(), 2u);
  EXPECT_EQ(s.blockers[0].kind, Blocker::Kind::disc);  // tie at 0: discs first
  EXPECT_EQ(s.blockers[0].index, 0u);
  EXPECT_EQ(s.blockers[1].kind, Blocker::Kind::wall);
  EXPECT_EQ(s.blockers[1].point, V(1, 1));
  EXPECT_TRUE(line_of_sight(V(-1, -1), V(-1, -1), robots, walls).free);
}

TEST(FieldsLineOfSight, BadInputIsAnError) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Disc> bad_radius{{V(1, 1), -0.25}};
  const std::vector<Segment> bad_wall{{V(0, 1), V(nan, 1)}};
  expect_range_error([&] { line_of_sight(V(nan, 0), V(1, 0), {}, {}); });
  expect_range_error([&] { line_of_sight(V(0, 0), V(1, 0), bad_radius, {}); });
  expect_range_error([&] { line_of_sight(V(0, 0), V(1, 0), {}, bad_wall); });
  expect_range_error([] { line_of_sight(V(0, 0), V(1, 0), {}, {}, -0.1); });
  try {
    const std::vector<Disc> third_bad{{V(1, 1), 0.25}, {V(2, 1), 0.25}, {V(3, 1), -0.25}};
    line_of_sight(V(0, 0), V(1, 0), third_bad, {});
    ADD_FAILURE() << "no csf::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "line_of_sight: discs[2].radius = -0.25 must be a finite number >= 0");
  }
}

TEST(FieldsObjectsBetween, OnlyThoseProjectingBetweenInOrder) {
  const std::vector<V> objects{V(1, 0.5), V(3, -0.2), V(-1, 0), V(5, 0), V(2, 0), V(4, 1)};
  const std::vector<ObjectBetween> o = objects_between(V(0, 0), V(4, 0), objects);
  ASSERT_EQ(o.size(), 4u);
  EXPECT_EQ(o[0].index, 0u);
  EXPECT_NEAR(o[0].along, 1.0, kTol);
  EXPECT_NEAR(o[0].lateral, 0.5, kTol);  // left of the line: positive
  EXPECT_EQ(o[1].index, 4u);
  EXPECT_NEAR(o[1].lateral, 0.0, kTol);
  EXPECT_EQ(o[2].index, 1u);
  EXPECT_NEAR(o[2].along, 3.0, kTol);
  EXPECT_NEAR(o[2].lateral, -0.2, kTol);
  EXPECT_EQ(o[3].index, 5u);  // beside the target itself: still between (inclusive)
  EXPECT_NEAR(o[3].along, 4.0, kTol);
}

TEST(FieldsObjectsBetween, IsThePapersTerm) {
  // u_o's |v_o − v_r| · sin(φ(v_o − v_r) − φ(v_p − v_r)) for r = (1, 1), p = (3, 3), o = (3, 1):
  // |o − r| = 2, φ(o − r) = 0, φ(p − r) = π/4, so 2 · sin(−π/4) = −√2 (right of the line).
  const std::vector<V> objects{V(3, 1)};
  const std::vector<ObjectBetween> o = objects_between(V(1, 1), V(3, 3), objects);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_NEAR(o[0].lateral, 2 * std::sin(-std::numbers::pi / 4), kTol);
  EXPECT_NEAR(o[0].along, std::sqrt(2.0), kTol);
}

TEST(FieldsObjectsBetween, CoincidentPlayerAndTargetHaveNothingBetween) {
  const std::vector<V> objects{V(1, 1), V(2, 0)};
  EXPECT_TRUE(objects_between(V(1, 1), V(1, 1), objects).empty());
  expect_range_error([] {
    const std::vector<V> bad{V(std::numeric_limits<double>::infinity(), 0)};
    objects_between(V(0, 0), V(1, 0), bad);
  });
}

}  // namespace
}  // namespace csf::fields
