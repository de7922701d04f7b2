// The a-priori line model of the field (field_outline.hpp): the visible wall faces of the 2001 and
// 2002 fields, against hand-listed faces and against what the simulated laser actually hits; and
// the 2002 pole outline through the pole centres.
#include "csf/sim/field_outline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

#include "sim/sim_test_support.hpp"

namespace {

using csf::model::Pose2D;
using csf::sim::Field;
using csf::sim::Segment;

const csf::TimePoint kNow{std::chrono::milliseconds(100)};

double distance_to(const Segment& s, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = s.b - s.a;
  const double u = std::clamp((p - s.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (s.a + u * d)).norm();
}

double nearest_face(const std::vector<Segment>& faces, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& f : faces) best = std::min(best, distance_to(f, p));
  return best;
}

// Whether `faces` holds a segment from a to b (either way round), to 1e-12 m.
bool has_face(const std::vector<Segment>& faces, Eigen::Vector2d a, Eigen::Vector2d b) {
  return std::any_of(faces.begin(), faces.end(), [&](const Segment& s) {
    return ((s.a - a).norm() < 1e-12 && (s.b - b).norm() < 1e-12) ||
           ((s.a - b).norm() < 1e-12 && (s.b - a).norm() < 1e-12);
  });
}

double total_length(const std::vector<Segment>& faces) {
  double sum = 0.0;
  for (const auto& f : faces) sum += (f.b - f.a).norm();
  return sum;
}

// The left side of every face (1 mm in front of its middle) is reachable free space.
void expect_free_side_on_the_left(const Field& field, const std::vector<Segment>& faces) {
  for (const auto& f : faces) {
    const Eigen::Vector2d d = (f.b - f.a).normalized();
    const Eigen::Vector2d left(-d.y(), d.x());
    const Eigen::Vector2d mid = (f.a + f.b) / 2;
    EXPECT_TRUE(field.inside_bounds(mid + 1e-3 * left)) << mid.transpose();
    EXPECT_FALSE(field.inside_bounds(mid - 1e-3 * left) &&
                 field.boundary == csf::sim::Boundary::walls)
        << mid.transpose();
  }
}

TEST(FieldOutline, The2001FieldHasTwelveVisibleFacesExactlyWhereTheWallsAre) {
  const Field f = Field::rules_2001();
  const auto faces = csf::sim::visible_wall_faces(f);
  ASSERT_EQ(faces.size(), 12u);
  // Side walls goal line to goal line; per end: the end walls beside the goal (from the goal
  // side wall to the side wall), the goal's side walls and back wall.
  EXPECT_TRUE(has_face(faces, {-4.5, 2.5}, {4.5, 2.5}));
  EXPECT_TRUE(has_face(faces, {-4.5, -2.5}, {4.5, -2.5}));
  for (double s : {1.0, -1.0}) {
    EXPECT_TRUE(has_face(faces, {s * 4.5, 1.0}, {s * 4.5, 2.5}));
    EXPECT_TRUE(has_face(faces, {s * 4.5, -1.0}, {s * 4.5, -2.5}));
    EXPECT_TRUE(has_face(faces, {s * 4.5, 1.0}, {s * 5.0, 1.0}));
    EXPECT_TRUE(has_face(faces, {s * 4.5, -1.0}, {s * 5.0, -1.0}));
    EXPECT_TRUE(has_face(faces, {s * 5.0, -1.0}, {s * 5.0, 1.0}));
  }
  EXPECT_NEAR(total_length(faces), 2 * 9.0 + 4 * 1.5 + 2 * (2 * 0.5 + 2.0), 1e-12);
  expect_free_side_on_the_left(f, faces);
}

TEST(FieldOutline, The2002FieldHasEachGoalFromBothSidesAndTheHallBarrier) {
  const Field f = Field::rules_2002();
  const auto faces = csf::sim::visible_wall_faces(f);
  ASSERT_EQ(faces.size(), 20u);
  for (double s : {1.0, -1.0}) {
    EXPECT_TRUE(has_face(faces, {s * 5.0, -1.0}, {s * 5.0, 1.0}));  // back wall, inside
    EXPECT_TRUE(has_face(faces, {s * 5.2, -1.2}, {s * 5.2, 1.2}));  // back wall, outside
    EXPECT_TRUE(has_face(faces, {s * 4.5, 1.2}, {s * 5.2, 1.2}));   // side wall, outside
    EXPECT_TRUE(has_face(faces, {s * 4.5, 1.0}, {s * 4.5, 1.2}));   // side wall's front end
    EXPECT_TRUE(has_face(faces, {s * 4.5, 1.0}, {s * 5.0, 1.0}));   // side wall, inside
  }
  const auto hall = f.outer_bounds();
  EXPECT_TRUE(has_face(faces, {hall.x_min, hall.y_max}, {hall.x_max, hall.y_max}));
  EXPECT_TRUE(has_face(faces, {hall.x_max, hall.y_min}, {hall.x_max, hall.y_max}));
  expect_free_side_on_the_left(f, faces);
}

// Every echo of the simulated laser (noise-free) from a spread of poses on an empty field lies on
// a visible face, and every visible face long enough to be seen is hit by some echo: the model and
// the simulated world agree. Also for a field with other figures than the defaults.
void expect_laser_hits_only_faces(const Field& field, const std::vector<Pose2D>& poses) {
  const auto faces = csf::sim::visible_wall_faces(field);
  csf::sim::WorldConfig wc;
  wc.field = field;
  wc.ball_position = {-field.half_length() + 0.3, -field.half_width() + 0.3};  // out of the way
  wc.robots.push_back(sim_test::robot_at("observer", poses[0].x, poses[0].y, poses[0].theta));
  csf::sim::World world(wc);
  csf::sim::SensorConfig sc;
  sc.laser.range_sigma = 0.0;
  csf::sim::SensorSuite suite(world, sc, 3);
  std::vector<int> hits(faces.size(), 0);
  for (const auto& pose : poses) {
    world.place_robot(0, pose);
    const auto scan = suite.laser(0, kNow);
    const Pose2D sensor = pose * scan.mount;
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      if (scan.ranges[i] <= 0.0f) continue;
      const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
      const Eigen::Vector2d p =
          (sensor * Pose2D{scan.ranges[i] * std::cos(a), scan.ranges[i] * std::sin(a), 0.0})
              .position();
      ASSERT_LT(nearest_face(faces, p), 1e-4) << "echo at " << p.transpose();
      for (std::size_t k = 0; k < faces.size(); ++k) hits[k] += distance_to(faces[k], p) < 1e-4;
    }
  }
  for (std::size_t k = 0; k < faces.size(); ++k) {
    EXPECT_GT(hits[k], 0) << "face " << faces[k].a.transpose() << " → " << faces[k].b.transpose();
  }
}

TEST(FieldOutline, TheSimulatedLaserHitsOnlyVisibleFacesAndAllOfThem) {
  expect_laser_hits_only_faces(Field::rules_2001(), {{0.0, 0.0, 0.0},
                                                     {0.0, 0.0, 3.14159},
                                                     {0.0, 0.0, 1.5708},
                                                     {0.0, 0.0, -1.5708},
                                                     {3.0, 0.0, 0.0},
                                                     {-3.0, 0.0, 3.14159},
                                                     {4.7, 0.0, 0.0},
                                                     {-4.7, 0.0, 3.14159}});
  Field other = Field::rules_2001();
  other.length = 7.0;
  other.width = 4.0;
  other.goal_depth = 0.7;
  other.wall_thickness = 0.3;
  other.goal_width = 1.4;
  expect_laser_hits_only_faces(other, {{0.0, 0.0, 0.0},
                                       {0.0, 0.0, 3.14159},
                                       {0.0, 0.0, 1.5708},
                                       {0.0, 0.0, -1.5708},
                                       {3.8, 0.0, 0.0},
                                       {-3.8, 0.0, 3.14159}});
}

TEST(FieldOutline, PoleOutlineRunsThroughEveryPoleCentreFromCornerToCorner) {
  const Field f = Field::rules_2002();
  const auto lines = csf::sim::pole_outline(f);
  ASSERT_EQ(lines.size(), 4u);
  const double x = 4.5 + f.pole_offset, y = 2.5 + f.pole_offset;
  EXPECT_TRUE(has_face(lines, {x, y}, {-x, y}));
  EXPECT_TRUE(has_face(lines, {x, -y}, {x, y}));
  EXPECT_TRUE(has_face(lines, {-x, -y}, {x, -y}));
  EXPECT_TRUE(has_face(lines, {-x, y}, {-x, -y}));
  const auto poles = f.all_poles();
  ASSERT_FALSE(poles.empty());
  for (const auto& p : poles) EXPECT_LT(nearest_face(lines, p.centre), 1e-12) << p.centre;
  // The corners of the outline are corner poles.
  for (double sx : {1.0, -1.0}) {
    for (double sy : {1.0, -1.0}) {
      const Eigen::Vector2d corner(sx * x, sy * y);
      EXPECT_TRUE(std::any_of(poles.begin(), poles.end(),
                              [&](const auto& p) { return (p.centre - corner).norm() < 1e-12; }));
    }
  }
  // Counter-clockwise: the field centre is on the left of each line.
  for (const auto& l : lines) {
    const Eigen::Vector2d d = l.b - l.a, c = -l.a;
    EXPECT_GT(d.x() * c.y() - d.y() * c.x(), 0.0);
  }
}

TEST(FieldOutline, AWalledFieldHasNoPoleOutline) {
  EXPECT_TRUE(csf::sim::pole_outline(Field::rules_2001()).empty());
}

// The reachable regions' union is Field::inside_bounds, checked on a 5 cm grid over the hall
// (points on region edges included).
TEST(FieldOutline, ReachableRegionsAreExactlyInsideBounds) {
  for (const Field& field : {Field::rules_2001(), Field::rules_2002()}) {
    const auto regions = csf::sim::reachable_regions(field);
    EXPECT_EQ(regions.size(), field.boundary == csf::sim::Boundary::walls ? 3u : 1u);
    const auto hall = field.outer_bounds();
    int inside = 0;
    for (double x = hall.x_min - 0.5; x <= hall.x_max + 0.5; x += 0.05) {
      for (double y = hall.y_min - 0.5; y <= hall.y_max + 0.5; y += 0.05) {
        const Eigen::Vector2d p(x, y);
        const bool in_region = std::any_of(regions.begin(), regions.end(),
                                           [&](const csf::sim::Rect& r) { return r.contains(p); });
        EXPECT_EQ(in_region, field.inside_bounds(p)) << x << ", " << y;
        inside += in_region;
      }
    }
    EXPECT_GT(inside, 1000);
  }
}

}  // namespace
