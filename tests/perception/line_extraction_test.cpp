// Line extraction from laser scans (paper III-A): walls on synthetic scans with and without noise,
// walls of the simulated 2001 field through normal and rotated mounts, robot bodies that must not
// be taken for walls, empty scans and bad configurations.
#include "csf/perception/line_extraction.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include <csf/error.hpp>
#include <csf/sim/field.hpp>
#include <csf/sim/field_outline.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

#include "perception/perception_test_util.hpp"

namespace {

using csf::model::LaserScan;
using csf::model::Pose2D;
using csf::perception::ExtractedLine;
using csf::perception::LineExtractionConfig;
using csf::perception::LineExtractor;
using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;
const csf::TimePoint kNow{std::chrono::milliseconds(500)};

csf::sim::RobotConfig robot(const char* name, const Pose2D& pose) {
  csf::sim::RobotConfig rc;
  rc.name = name;
  rc.pose = pose;
  return rc;
}

// A 361-beam scan (sensor at the robot centre unless `mount` says otherwise) of one infinite wall
// whose closest point is `distance` away in direction `normal_angle` (sensor frame), visible over
// beams within `half_span` of that direction; σ-noise on the range.
LaserScan wall_scan(double distance, double normal_angle, double half_span, double sigma = 0.0,
                    std::uint64_t seed = 1) {
  csf::perception::testing::Noise noise(seed);
  LaserScan scan;
  scan.stamp = kNow;
  scan.ranges.assign(361, 0.0f);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double off = csf::model::normalize_angle(a - normal_angle);
    if (std::abs(off) > half_span) continue;
    const double r = distance / std::cos(off) + sigma * noise.gaussian();
    if (r <= scan.max_range) scan.ranges[i] = static_cast<float>(r);
  }
  return scan;
}

// Direction of the line's normal, as an angle in [0, π) (undirected).
double normal_direction(const ExtractedLine& l) {
  double a = std::atan2(l.normal.y(), l.normal.x());
  if (a < 0) a += kPi;
  return a >= kPi ? a - kPi : a;
}

double undirected_difference(double a, double b) {
  const double d = std::abs(csf::model::normalize_angle(2 * (a - b))) / 2;
  return d;
}

// Whether a line (robot frame) of a robot at `pose` lies on one of the faces' lines: its middle
// within 15 mm, its normal within 4σ of a fit of n points over length L with 1 cm noise (σ ≈
// √12·1 cm/(L·√n): 0.5° for a 0.9 m goal wall seen 5 m away, 0.02° for a 7 m side wall), at
// least 0.2°. Robots stand 0.2 m and more off any face.
bool on_a_face(const ExtractedLine& l, const Pose2D& pose,
               const std::vector<csf::sim::Segment>& faces) {
  const double sigma =
      std::sqrt(12.0) * 0.01 / (l.line.length() * std::sqrt(static_cast<double>(l.points.size())));
  const double angle_tolerance = std::max(0.2 * kPi / 180, 4 * sigma);
  const double n_global = normal_direction(l) + pose.theta;
  const Eigen::Vector2d mid =
      (pose * Pose2D{(l.line.a.x() + l.line.b.x()) / 2, (l.line.a.y() + l.line.b.y()) / 2, 0.0})
          .position();
  for (const auto& f : faces) {
    const Eigen::Vector2d u = (f.b - f.a).normalized(), n(-u.y(), u.x());
    const double dn = undirected_difference(std::atan2(n.y(), n.x()), n_global);
    if (dn < angle_tolerance && std::abs(n.dot(mid - f.a)) < 0.015) return true;
  }
  return false;
}

TEST(LineExtraction, ANoiseFreeWallGivesItsExactLine) {
  const LineExtractor extractor;
  const auto lines = extractor.extract(wall_scan(2.0, 0.3, 0.8));
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NEAR(lines[0].offset, 2.0, 1e-6);
  EXPECT_NEAR(normal_direction(lines[0]), 0.3, 1e-6);
  EXPECT_NEAR(lines[0].rms, 0.0, 1e-6);
  EXPECT_EQ(lines[0].line.support, static_cast<int>(lines[0].points.size()));
  // The ends are the projections of the first and last beams (±0.8 rad off the normal).
  EXPECT_NEAR(lines[0].line.length(), 2 * 2.0 * std::tan(0.8), 0.03);
}

// 1 cm noise, ~180 points over 4 m: the fit's offset σ ≈ 1 cm/√180 ≈ 0.8 mm, its direction σ ≈
// √(12/180)·1 cm/4 m ≈ 0.04°: within 3 mm and 0.1° for every seed tried here.
TEST(LineExtraction, ANoisyWallIsWithinMillimetresAndATenthOfADegree) {
  const LineExtractor extractor;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const double angle = -0.6 + 0.12 * static_cast<double>(seed);
    const auto lines = extractor.extract(wall_scan(1.5, angle, 0.9, 0.01, seed));
    ASSERT_EQ(lines.size(), 1u) << "seed " << seed;
    EXPECT_NEAR(lines[0].offset, 1.5, 0.003) << "seed " << seed;
    EXPECT_LT(undirected_difference(normal_direction(lines[0]), angle), 0.1 * kPi / 180)
        << "seed " << seed;
    EXPECT_NEAR(lines[0].rms, 0.01, 0.003);
  }
}

TEST(LineExtraction, AScanWithoutEchoesGivesNothing) {
  const LineExtractor extractor;
  LaserScan scan;
  scan.ranges.assign(361, 0.0f);
  EXPECT_TRUE(extractor.extract(scan).empty());
  EXPECT_TRUE(csf::perception::scan_points(scan).empty());
  scan.ranges.clear();
  EXPECT_TRUE(extractor.extract(scan).empty());
  // Ranges beyond max_range, negative or not finite are no echoes either.
  scan.ranges.assign(361, 9.0f);
  scan.ranges[10] = -1.0f;
  scan.ranges[11] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(extractor.extract(scan).empty());
}

TEST(LineExtraction, ShortWallsAndFewPointsAreNotLines) {
  LineExtractionConfig config;
  const LineExtractor extractor(config);
  // A wall 2 m away seen over ±0.12 rad is 0.48 m long: shorter than min_length 0.6 m.
  EXPECT_TRUE(extractor.extract(wall_scan(2.0, 0.0, 0.12)).empty());
  EXPECT_EQ(extractor.extract(wall_scan(2.0, 0.0, 0.18)).size(), 1u);  // 0.73 m
  // A long wall far away with few beams: 7 beams over 0.9 m at 7.5 m.
  config.min_length = 0.1;
  const LineExtractor short_ok(config);
  EXPECT_TRUE(short_ok.extract(wall_scan(7.5, 0.0, 0.026)).empty());
}

TEST(LineExtraction, TheWallsOfTheSimulatedFieldAreFoundWhereTheyAre) {
  const auto field = csf::sim::Field::rules_2001();
  const auto faces = csf::sim::visible_wall_faces(field);
  csf::sim::WorldConfig wc;
  wc.ball_position = {-4.0, -2.2};
  const Pose2D pose{1.0, -0.5, 0.4};
  wc.robots.push_back(robot("observer", pose));
  csf::sim::World world(wc);
  csf::sim::SensorSuite suite(world, {}, 11);
  const LineExtractor extractor;
  const auto lines = extractor.extract(suite.laser(0, kNow));
  ASSERT_GE(lines.size(), 2u);
  for (const auto& l : lines) {
    EXPECT_TRUE(on_a_face(l, pose, faces)) << l.line.a.transpose() << " → " << l.line.b.transpose();
  }
}

// The goalkeeper's laser looks 90° to the left: points and lines must come out in the robot frame.
TEST(LineExtraction, ARotatedMountGivesLinesInTheRobotFrame) {
  csf::sim::WorldConfig wc;
  wc.ball_position = {-4.0, -2.2};
  const Pose2D pose{-2.0, 0.0, kPi / 2};  // facing +y, the laser looks along −x
  wc.robots.push_back(robot("keeper", pose));
  csf::sim::World world(wc);
  csf::sim::SensorConfig sc;
  sc.mounts = {csf::sim::kGoalkeeperMount};
  csf::sim::SensorSuite suite(world, sc, 5);
  const auto scan = suite.laser(0, kNow);
  EXPECT_NEAR(scan.mount.theta, kPi / 2, 1e-12);
  const auto lines = LineExtractor().extract(scan);
  // The laser sees the side walls y = ±2.5 (2.5 m to the robot's front, +x robot, and back) and
  // the end walls beside the own goal (2.5 m to its left).
  const auto faces = csf::sim::visible_wall_faces(csf::sim::Field::rules_2001());
  int side_walls = 0;
  for (const auto& l : lines) {
    EXPECT_TRUE(on_a_face(l, pose, faces));
    if (undirected_difference(normal_direction(l), 0.0) < 0.2 * kPi / 180 &&
        std::abs(l.offset - 2.5) < 0.005) {
      ++side_walls;
    }
  }
  EXPECT_EQ(side_walls, 2);
}

// A robot between the observer and a wall: its 0.45 m face is not a line, the wall behind it is
// one line (merged across the robot's shadow); a robot seen corner-on gives no line either.
TEST(LineExtraction, RobotBodiesAreNotTakenForWalls) {
  csf::sim::WorldConfig wc;
  wc.ball_position = {-4.0, -2.2};
  const Pose2D pose{0.0, 0.0, kPi / 2};  // facing the +y wall
  wc.robots.push_back(robot("observer", pose));
  wc.robots.push_back(robot("broadside", {0.3, 1.4, 0.0}));
  wc.robots.push_back(robot("corner-on", {-1.5, 1.2, kPi / 4}));
  wc.robots.push_back(robot("at the wall", {1.8, 2.25, 0.0}));
  csf::sim::World world(wc);
  csf::sim::SensorSuite suite(world, {}, 9);
  const auto scan = suite.laser(0, kNow);
  const auto lines = LineExtractor().extract(scan);
  const auto faces = csf::sim::visible_wall_faces(csf::sim::Field::rules_2001());
  int wall_lines = 0;
  for (const auto& l : lines) {
    std::printf("  line of %zu points, %.2f m long, offset %.3f m\n", l.points.size(),
                l.line.length(), l.offset);
    EXPECT_TRUE(on_a_face(l, pose, faces));
    if (std::abs(l.offset - 2.5) < 0.01 && undirected_difference(normal_direction(l), 0.0) < 0.01) {
      ++wall_lines;
      EXPECT_GT(l.line.length(), 6.0);  // across the robots' shadows
    }
    // No line lies on a robot: 1.19 m (broadside face), ~1.2 m (corner), 2.04 m (at the wall).
    EXPECT_GT(l.offset, 2.3);
  }
  EXPECT_EQ(wall_lines, 1);
}

TEST(LineExtraction, FitsAndLinesWithoutPoints) {
  const auto fit = csf::perception::fit_line({{1.0, -1.0}, {1.0, 0.0}, {1.0, 2.0}});
  EXPECT_NEAR(fit.offset, 1.0, 1e-12);
  EXPECT_NEAR(fit.normal.x(), 1.0, 1e-12);
  EXPECT_NEAR(fit.line.a.y(), -1.0, 1e-12);
  EXPECT_NEAR(fit.line.b.y(), 2.0, 1e-12);
  EXPECT_EQ(fit.line.support, 3);
  csf::perception::ScanLine l;
  l.a = {-1.0, 2.0};
  l.b = {3.0, 2.0};
  l.support = 4;
  const auto wrapped = csf::perception::from_scan_lines({l});
  ASSERT_EQ(wrapped.size(), 1u);
  EXPECT_TRUE(wrapped[0].points.empty());
  EXPECT_NEAR(wrapped[0].offset, 2.0, 1e-12);
  EXPECT_NEAR(wrapped[0].normal.y(), 1.0, 1e-12);
}

void expect_bad(void (*edit)(LineExtractionConfig&), const char* message) {
  LineExtractionConfig c;
  edit(c);
  try {
    LineExtractor extractor(c);
    ADD_FAILURE() << "no error for " << message;
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
    EXPECT_THAT(e.what(), HasSubstr(message));
  }
}

TEST(LineExtraction, BadConfigurationsAreNamed) {
  expect_bad([](LineExtractionConfig& c) { c.max_gap = 0; }, "line_extraction.max_gap = 0");
  expect_bad([](LineExtractionConfig& c) { c.split_distance = -1; },
             "line_extraction.split_distance = -1");
  expect_bad([](LineExtractionConfig& c) { c.merge_angle = 2; }, "line_extraction.merge_angle = 2");
  expect_bad([](LineExtractionConfig& c) { c.min_length = std::nan(""); },
             "line_extraction.min_length");
  expect_bad([](LineExtractionConfig& c) { c.min_points = 1; }, "line_extraction.min_points = 1");
}

}  // namespace
