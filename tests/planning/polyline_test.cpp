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

TEST(Polyline, ThinnedKeepsBothEndsAndAtMostTheLimit) {
  Polyline dense;
  for (int i = 0; i <= 104; ++i) dense.push_back({0.05 * i, 0.0});  // 105 points, 5.2 m
  const Polyline thin = thinned(dense, 64);
  ASSERT_EQ(thin.size(), 64u);
  EXPECT_TRUE(thin.front().isApprox(dense.front()));
  EXPECT_TRUE(thin.back().isApprox(dense.back()));
  for (std::size_t i = 1; i < thin.size(); ++i) {
    const double step = thin[i].x() - thin[i - 1].x();
    EXPECT_GT(step, 0.05 - 1e-9) << i;  // in order, none twice
    EXPECT_LT(step, 0.10 + 1e-9) << i;  // evenly spread
  }
  EXPECT_DOUBLE_EQ(length(thin), length(dense));  // on a straight line nothing is cut
  EXPECT_EQ(thinned(kL, 64), kL);                 // short enough: unchanged
}

}  // namespace
}  // namespace csf::planning
