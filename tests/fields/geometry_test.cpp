// The primitives of csf::fields geometry: sides, distances, first contacts, mirror images.
#include "csf/fields/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "csf/error.hpp"

namespace csf::fields {
namespace {

using V = Eigen::Vector2d;
constexpr double kTol = 1e-12;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

void expect_near(const V& actual, const V& expected, double tol = kTol) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
}

template <class F>
void expect_range_error(F&& f) {
  try {
    f();
    ADD_FAILURE() << "no csf::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::parameter_range) << e.what();
  }
}

TEST(FieldsGeometry, SideOfLineIsExact) {
  EXPECT_EQ(side_of_line(V(0, 0), V(1, 0), V(0.5, 1)), Side::left);
  EXPECT_EQ(side_of_line(V(0, 0), V(1, 0), V(0.5, -1)), Side::right);
  EXPECT_EQ(side_of_line(V(0, 0), V(1, 0), V(2, 0)), Side::on);
  // 1e-300 off the line is still off it: no tolerance hides it.
  EXPECT_EQ(side_of_line(V(0, 0), V(1, 0), V(3, 1e-300)), Side::left);
  // 0.1 + 0.2 != 0.3 in doubles: the point (0.3, 0.3) is not on the line through (0.1+0.2, ...).
  EXPECT_EQ(side_of_line(V(0, 0), V(1, 1), V(0.1 + 0.2, 0.3)), Side::right);
  expect_range_error([] { side_of_line(V(1, 1), V(1, 1), V(0, 0)); });
  expect_range_error([] { side_of_line(V(0, 0), V(1, 0), V(kNaN, 0)); });
}

TEST(FieldsGeometry, DistanceToSegment) {
  const Segment s{V(0, 0), V(2, 0)};
  EXPECT_NEAR(distance_to_segment(V(1, 1), s), 1.0, kTol);
  EXPECT_NEAR(distance_to_segment(V(3, 4), s), std::sqrt(17.0), kTol);  // beyond b: to b
  EXPECT_NEAR(distance_to_segment(V(-3, -4), s), 5.0, kTol);            // before a: to a
  EXPECT_EQ(distance_to_segment(V(1.5, 0), s), 0.0);
  expect_near(closest_point(V(1, 1), s), V(1, 0));
  expect_near(closest_point(V(3, 4), s), V(2, 0));
  expect_near(closest_point(V(-1, 0.5), s), V(0, 0));
}

TEST(FieldsGeometry, ZeroLengthSegmentIsAPoint) {
  const Segment p{V(1, 1), V(1, 1)};
  EXPECT_NEAR(distance_to_segment(V(4, 5), p), 5.0, kTol);
  EXPECT_EQ(distance_to_segment(V(1, 1), p), 0.0);
  expect_near(closest_point(V(4, 5), p), V(1, 1));
}

TEST(FieldsGeometry, NonFiniteInputIsAnError) {
  expect_range_error([] { distance_to_segment(V(kNaN, 0), Segment{V(0, 0), V(1, 0)}); });
  expect_range_error([] {
    distance_to_segment(V(0, 0), Segment{V(0, 0), V(std::numeric_limits<double>::infinity(), 0)});
  });
  try {
    closest_point(V(0, kNaN), Segment{V(0, 0), V(1, 0)});
    ADD_FAILURE() << "no csf::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("closest_point: p"), std::string::npos) << e.what();
  }
}

TEST(FieldsGeometry, NearestSegment) {
  const std::vector<Segment> walls{
      {V(-4.5, 2.5), V(4.5, 2.5)}, {V(-4.5, -2.5), V(4.5, -2.5)}, {V(4.5, 1), V(4.5, 2.5)}};
  NearestSegment n = nearest_segment(V(4, 2), walls);
  EXPECT_EQ(n.index, 0u);  // 0.5 to the side wall, 0.5 to the end wall: the lower index wins
  EXPECT_NEAR(n.distance, 0.5, kTol);
  expect_near(n.point, V(4, 2.5));
  n = nearest_segment(V(4.2, 1.5), walls);
  EXPECT_EQ(n.index, 2u);
  EXPECT_NEAR(n.distance, 0.3, kTol);
  expect_near(n.point, V(4.5, 1.5));
  n = nearest_segment(V(0, -2), walls);
  EXPECT_EQ(n.index, 1u);
  EXPECT_NEAR(n.distance, 0.5, kTol);
  expect_range_error([] { nearest_segment(V(0, 0), {}); });
}

TEST(FieldsGeometry, NearestOnPolyline) {
  const std::vector<V> path{V(0, 0), V(2, 0), V(2, 2)};
  NearestSegment n = nearest_on_polyline(V(3, 1), path);
  EXPECT_EQ(n.index, 1u);
  EXPECT_NEAR(n.distance, 1.0, kTol);
  expect_near(n.point, V(2, 1));
  n = nearest_on_polyline(V(1, -0.25), path);
  EXPECT_EQ(n.index, 0u);
  EXPECT_NEAR(n.distance, 0.25, kTol);
  const std::vector<V> one{V(1, 1)};
  EXPECT_NEAR(nearest_on_polyline(V(4, 5), one).distance, 5.0, kTol);
  expect_range_error([] { nearest_on_polyline(V(0, 0), {}); });
}

TEST(FieldsGeometry, FirstContactWithAWall) {
  const Segment path{V(0, 0), V(4, 0)};
  EXPECT_NEAR(first_contact(path, Segment{V(2, -1), V(2, 1)}).value(), 2.0, kTol);
  EXPECT_FALSE(first_contact(path, Segment{V(5, -1), V(5, 1)}));
  EXPECT_FALSE(first_contact(path, Segment{V(2, 0.001), V(2, 1)}));
  EXPECT_NEAR(first_contact(path, Segment{V(3, 0), V(3, 1)}).value(), 3.0, kTol);  // touches
  // Along the wall: the contact is where the overlap begins, seen from path.a.
  EXPECT_NEAR(first_contact(path, Segment{V(1, 0), V(3, 0)}).value(), 1.0, kTol);
  EXPECT_NEAR(first_contact(path, Segment{V(6, 0), V(3, 0)}).value(), 3.0, kTol);
  // Degenerate: a zero-length path is a point, a zero-length wall is a point.
  EXPECT_EQ(first_contact(Segment{V(2, 0), V(2, 0)}, Segment{V(2, -1), V(2, 1)}).value(), 0.0);
  EXPECT_FALSE(first_contact(Segment{V(2, 0.5), V(2, 0.5)}, Segment{V(3, -1), V(3, 1)}));
  EXPECT_NEAR(first_contact(path, Segment{V(1, 0), V(1, 0)}).value(), 1.0, kTol);
  EXPECT_FALSE(first_contact(path, Segment{V(1, 0.1), V(1, 0.1)}));
}

TEST(FieldsGeometry, FirstContactWithADisc) {
  const Segment path{V(0, 0), V(4, 0)};
  // Half chord sqrt(1 − 0.6²) = 0.8 before the foot point x = 2.
  EXPECT_NEAR(first_contact(path, Disc{V(2, 0.6), 1.0}).value(), 1.2, kTol);
  EXPECT_NEAR(first_contact(path, Disc{V(2, 1.0), 1.0}).value(), 2.0, kTol);  // touching
  EXPECT_FALSE(first_contact(path, Disc{V(2, 1.01), 1.0}));
  EXPECT_EQ(first_contact(path, Disc{V(0, 0.5), 1.0}).value(), 0.0);          // starts inside
  EXPECT_NEAR(first_contact(path, Disc{V(4.5, 0), 0.5}).value(), 4.0, kTol);  // end touches
  EXPECT_FALSE(first_contact(path, Disc{V(5, 0), 0.5}));
  EXPECT_FALSE(first_contact(path, Disc{V(-1, 0), 0.5}));  // behind the start
  EXPECT_EQ(first_contact(Segment{V(1, 1), V(1, 1)}, Disc{V(1, 1.2), 0.25}).value(), 0.0);
  EXPECT_FALSE(first_contact(Segment{V(1, 1), V(1, 1)}, Disc{V(1, 2), 0.25}));
  EXPECT_NEAR(first_contact(path, Disc{V(2, 0), 0.0}).value(), 2.0, kTol);  // a point on it
  expect_range_error([&] { first_contact(path, Disc{V(2, 0), -0.1}); });
  expect_range_error([&] { first_contact(path, Disc{V(2, kNaN), 0.1}); });
}

TEST(FieldsGeometry, RayHit) {
  const Segment wall{V(2, -5), V(2, 5)};
  EXPECT_NEAR(ray_hit(V(0, 0), V(1, 1), wall).value(), 2.0 * std::sqrt(2.0), kTol);
  EXPECT_NEAR(ray_hit(V(0, 0), V(10, 0), wall).value(), 2.0, kTol);  // any length of direction
  EXPECT_FALSE(ray_hit(V(0, 0), V(-1, 0), wall));
  EXPECT_FALSE(ray_hit(V(0, 0), V(0.1, 1), Segment{V(2, -5), V(2, 5)}));  // passes above
  EXPECT_NEAR(ray_hit(V(0, 0), V(1, 0), Segment{V(3, 0), V(5, 0)}).value(), 3.0, kTol);
  expect_range_error([&] { ray_hit(V(0, 0), V(0, 0), wall); });
}

TEST(FieldsGeometry, Mirror) {
  expect_near(mirror(V(1, 2), V(0, 0), V(5, 0)), V(1, -2));
  expect_near(mirror(V(1, 0), V(0, 0), V(1, 1)), V(0, 1));
  expect_near(mirror(V(3, 2.5), V(-4.5, 2.5), V(4.5, 2.5)), V(3, 2.5));  // on the line: itself
  expect_range_error([] { mirror(V(1, 2), V(0, 0), V(0, 0)); });
}

}  // namespace
}  // namespace csf::fields
