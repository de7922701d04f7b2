#include <gtest/gtest.h>

#include <csf/planning/polyline.hpp>

namespace csf::planning {
namespace {

// An L: 3 m along +x, then 4 m along +y.
const Polyline kL{{0.0, 0.0}, {3.0, 0.0}, {3.0, 4.0}};

TEST(Polyline, LengthSumsSegments) {
  EXPECT_DOUBLE_EQ(length(kL), 7.0);
  EXPECT_DOUBLE_EQ(length({}), 0.0);
  EXPECT_DOUBLE_EQ(length({{1.0, 1.0}}), 0.0);
}

TEST(Polyline, PointAtClampsToTheEnds) {
  EXPECT_TRUE(point_at(kL, -1.0).isApprox(Eigen::Vector2d(0.0, 0.0)));
  EXPECT_TRUE(point_at(kL, 1.5).isApprox(Eigen::Vector2d(1.5, 0.0)));
  EXPECT_TRUE(point_at(kL, 5.0).isApprox(Eigen::Vector2d(3.0, 2.0)));
  EXPECT_TRUE(point_at(kL, 70.0).isApprox(Eigen::Vector2d(3.0, 4.0)));
}

TEST(Polyline, ClosestArcLengthAndDistance) {
  EXPECT_NEAR(closest_arc_length(kL, {1.0, -0.5}), 1.0, 1e-12);
  EXPECT_NEAR(closest_arc_length(kL, {3.5, 1.0}), 4.0, 1e-12);
  EXPECT_NEAR(distance_to(kL, {3.5, 1.0}), 0.5, 1e-12);
  EXPECT_NEAR(distance_to({{1.0, 1.0}}, {1.0, 2.0}), 1.0, 1e-12);
}

TEST(Polyline, RemainingStartsAtThePointAndDropsPassedWaypoints) {
  const Polyline rest = remaining(kL, {3.1, 1.0});
  ASSERT_EQ(rest.size(), 2u);
  EXPECT_TRUE(rest[0].isApprox(Eigen::Vector2d(3.1, 1.0)));
  EXPECT_TRUE(rest[1].isApprox(Eigen::Vector2d(3.0, 4.0)));
  EXPECT_EQ(remaining(kL, {1.0, 0.0}).size(), 3u);
}

}  // namespace
}  // namespace csf::planning
