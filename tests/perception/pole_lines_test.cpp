// Candidate lines from the gaps between poles (paper III-A, the 2002 field): against scans of
// the simulator's laser on Field::rules_2002() with the true pose, and against synthetic scans
// of rows of poles for the covering rule.
#include "csf/perception/pole_lines.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <csf/error.hpp>
#include <csf/sim/field.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

#include "perception/perception_test_util.hpp"

namespace {

using csf::model::LaserScan;
using csf::model::Pose2D;
using csf::perception::PoleLineConfig;
using csf::perception::PoleLineExtractor;
using csf::perception::PoleLines;
using csf::perception::ScanLine;
using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;
const csf::TimePoint kNow{std::chrono::milliseconds(2000)};

// A matched line must lie on the outline within these. A pole centre is off by 7.5 mm on average
// but up to 3.5 cm at 5–8 m (where a beam step is 4–7 cm wide and a pole gives 1–2 hits), so the
// shortest lines that pass (an end line beside a goal: 1.2 m, 4 poles) seen from 6–7 m have
// their direction off by up to ~1.5° (1.48° the worst of 400 random poses); the mean is 0.1°.
constexpr double kMaxDistance = 0.04;  // m, each end point from the outline line
constexpr double kMaxAngle = 1.6 * kDeg;

csf::sim::RobotConfig robot_at(const Pose2D& pose) {
  csf::sim::RobotConfig rc;
  rc.name = "robot";
  rc.pose = pose;
  return rc;
}

// The observer is robot 0; `others` stand in the way.
LaserScan scan_from(const Pose2D& observer, const std::vector<Pose2D>& others = {},
                    std::uint64_t seed = 11, const csf::sim::SensorConfig& sensors = {}) {
  csf::sim::WorldConfig wc;
  wc.field = csf::sim::Field::rules_2002();
  wc.ball_position = {-5.2, -3.2};  // the laser never sees the ball anyway
  csf::sim::World world(wc);
  world.add_robot(robot_at(observer));
  for (const auto& p : others) world.add_robot(robot_at(p));
  csf::sim::SensorSuite suite(world, sensors, seed);
  return suite.laser(0, kNow);
}

Eigen::Vector2d to_global(const Pose2D& pose, const Eigen::Vector2d& p) {
  return (pose * Pose2D{p.x(), p.y(), 0.0}).position();
}

// The four outline lines through the pole centres: x = ±X, y = ±Y.
struct OutlineError {
  double distance = std::numeric_limits<double>::infinity();  // the larger of the two ends, m
  double mean_distance = 0.0;                                 // of the two ends, m
  double angle = 0.0;                                         // rad
  int side = -1;  // 0: x = +X, 1: x = −X, 2: y = +Y, 3: y = −Y
};

OutlineError outline_error(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const auto field = csf::sim::Field::rules_2002();
  const double X = field.half_length() + field.pole_offset;
  const double Y = field.half_width() + field.pole_offset;
  OutlineError best;
  const Eigen::Vector2d d = (b - a).normalized();
  for (int side = 0; side < 4; ++side) {
    const bool vertical = side < 2;
    const double at = (side % 2 == 0 ? 1.0 : -1.0) * (vertical ? X : Y);
    const double ea = std::abs((vertical ? a.x() : a.y()) - at);
    const double eb = std::abs((vertical ? b.x() : b.y()) - at);
    if (std::max(ea, eb) < best.distance) {
      best.distance = std::max(ea, eb);
      best.mean_distance = (ea + eb) / 2;
      best.angle = std::asin(std::min(1.0, std::abs(vertical ? d.x() : d.y())));
      best.side = side;
    }
  }
  return best;
}

OutlineError outline_error(const Pose2D& pose, const ScanLine& l) {
  return outline_error(to_global(pose, l.a), to_global(pose, l.b));
}

std::string describe(const Pose2D& pose, const ScanLine& l) {
  const Eigen::Vector2d a = to_global(pose, l.a), b = to_global(pose, l.b);
  char buf[160];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f)-(%.3f, %.3f) support %d", a.x(), a.y(), b.x(), b.y(),
                l.support);
  return buf;
}

// --- The simulator's 2002 field, true pose ------------------------------------------------------

TEST(PoleLines, MatchedLinesLieOnTheOutlineFromTypicalPoses) {
  const PoleLineExtractor extractor;
  const std::vector<Pose2D> poses{
      {0.0, 0.0, 0.0},       // centre, facing the +x end line
      {0.0, 0.0, kPi / 2},   // centre, facing a side line
      {3.6, 1.7, 0.6},       // near a corner, facing it
      {-3.4, -1.6, -2.4},    // near the opposite corner, facing it
      {3.7, 0.2, 0.0},       // in front of the opponent goal, facing it
      {-3.9, 0.0, kPi / 2},  // goalkeeper-like: before the own goal, looking along it
      {1.3, -0.9, 2.3},      // rotated
      {-1.0, 1.5, -1.2},     // rotated
  };
  for (const auto& pose : poses) {
    const PoleLines lines = extractor.extract(scan_from(pose));
    SCOPED_TRACE(::testing::Message() << "pose " << pose.x << ", " << pose.y << ", " << pose.theta);
    EXPECT_GE(lines.matched.size(), 1u);
    for (const auto& l : lines.matched) {
      const OutlineError e = outline_error(pose, l);
      std::printf("  pose (%.1f, %.1f, %.2f): %s  %.1f mm  %.2f deg\n", pose.x, pose.y, pose.theta,
                  describe(pose, l).c_str(), e.distance * 1000, e.angle / kDeg);
      EXPECT_LT(e.distance, kMaxDistance) << describe(pose, l);
      EXPECT_LT(e.angle, kMaxAngle) << describe(pose, l);
      EXPECT_GE(l.support, extractor.config().min_virtual_lines);
      EXPECT_GE(l.length(), extractor.config().min_length);
    }
  }
}

TEST(PoleLines, FromTheCentreBothVisibleSidesAndTheEndLineAreMatched) {
  const Pose2D pose{0.0, 0.0, 0.0};
  const PoleLines lines = PoleLineExtractor().extract(scan_from(pose));
  std::vector<int> sides;
  for (const auto& l : lines.matched) sides.push_back(outline_error(pose, l).side);
  std::sort(sides.begin(), sides.end());
  // The +x end line (both halves beside the goal merged into one), and the two side lines.
  EXPECT_THAT(sides, ::testing::ElementsAre(0, 2, 3));
  for (const auto& l : lines.matched) {
    if (outline_error(pose, l).side != 0) continue;
    // Spans the goal: from one corner to the other, 6 virtual lines (3 per half).
    EXPECT_NEAR(std::abs(to_global(pose, l.a).y() - to_global(pose, l.b).y()), 5.1, 0.05);
    EXPECT_EQ(l.support, 6);
  }
  // Every pole centre the extractor found lies on a pole of the field.
  const auto poles = csf::sim::Field::rules_2002().poles();
  for (const auto& c : lines.clusters) {
    double nearest = 1e9;
    for (const auto& p : poles) nearest = std::min(nearest, (to_global(pose, c) - p.centre).norm());
    EXPECT_LT(nearest, 0.04);
  }
  EXPECT_GE(lines.clusters.size(), 28u);
}

// Every virtual line, not only the matched candidates, joins two neighbouring poles of the field.
void expect_virtual_lines_on_outline(const Pose2D& pose, const PoleLines& lines) {
  for (const auto& v : lines.virtual_lines) {
    const OutlineError e = outline_error(pose, v);
    EXPECT_LT(e.distance, kMaxDistance) << describe(pose, v);
  }
}

TEST(PoleLines, RobotBetweenLaserAndPolesGivesNoVirtualLine) {
  // Facing the +y side line from 1.5 m; robots stand at 0.8 m in front, one of them turned.
  const Pose2D pose{0.0, 1.0, kPi / 2};
  const std::vector<Pose2D> others{{0.0, 1.8, 0.0}, {-1.0, 1.9, 0.7}, {1.2, 1.7, -0.4}};
  const PoleLines lines = PoleLineExtractor().extract(scan_from(pose, others));
  expect_virtual_lines_on_outline(pose, lines);
  // No pole centre where a robot stands.
  for (const auto& c : lines.clusters) {
    for (const auto& o : others) EXPECT_GT((to_global(pose, c) - o.position()).norm(), 0.3);
  }
  ASSERT_GE(lines.matched.size(), 1u);
  for (const auto& l : lines.matched) EXPECT_LT(outline_error(pose, l).distance, kMaxDistance);
}

TEST(PoleLines, RobotsAcrossTheFieldGiveNoFalseVirtualLines) {
  const Pose2D pose{-2.5, -0.5, 0.3};
  const std::vector<Pose2D> others{
      {0.0, 0.0, 0.0}, {1.5, 1.0, 1.0}, {2.5, -1.2, -0.5}, {-0.5, -1.5, 2.0}, {3.9, 0.0, kPi / 2}};
  const PoleLines lines = PoleLineExtractor().extract(scan_from(pose, others));
  expect_virtual_lines_on_outline(pose, lines);
  ASSERT_GE(lines.matched.size(), 1u);
  for (const auto& l : lines.matched) EXPECT_LT(outline_error(pose, l).distance, kMaxDistance);
}

TEST(PoleLines, HiddenPolesSplitVirtualLinesButNotTheCandidate) {
  // Facing the +y side line (poles at y = 2.55) from 2 m; a robot at 0.6 m before the line hides
  // about two poles around x = 0.
  const Pose2D pose{0.0, 0.5, kPi / 2};
  const Pose2D blocker{0.0, 1.9, 0.0};
  const PoleLineExtractor extractor;
  const PoleLines free = extractor.extract(scan_from(pose));
  const PoleLines hidden = extractor.extract(scan_from(pose, {blocker}));

  const auto on_side = [&](const PoleLines& lines) {
    std::vector<ScanLine> out;
    for (const auto& l : lines.matched) {
      if (outline_error(pose, l).side == 2) out.push_back(l);
    }
    return out;
  };
  const auto free_side = on_side(free), hidden_side = on_side(hidden);
  ASSERT_EQ(free_side.size(), 1u);
  ASSERT_EQ(hidden_side.size(), 1u);  // one candidate, not two
  // It still spans the shadow: its ends lie on both sides of the robot.
  const double xa = to_global(pose, hidden_side[0].a).x(),
               xb = to_global(pose, hidden_side[0].b).x();
  EXPECT_LT(std::min(xa, xb), blocker.x - 1.0);
  EXPECT_GT(std::max(xa, xb), blocker.x + 1.0);
  EXPECT_LT(outline_error(pose, hidden_side[0]).distance, kMaxDistance);
  EXPECT_LT(outline_error(pose, hidden_side[0]).angle, kMaxAngle);
  // Fewer virtual lines, none across the shadow (it would be 2·spacing or more long).
  EXPECT_LT(hidden_side[0].support, free_side[0].support);
  for (const auto& v : hidden.virtual_lines) {
    const double x0 = to_global(pose, v.a).x(), x1 = to_global(pose, v.b).x();
    EXPECT_FALSE(std::min(x0, x1) < blocker.x - 0.1 && std::max(x0, x1) > blocker.x + 0.1)
        << describe(pose, v);
    EXPECT_NEAR(v.length(), 0.4, extractor.config().spacing_tolerance);
  }
  expect_virtual_lines_on_outline(pose, hidden);
}

TEST(PoleLines, CornerSidesAreTwoCandidatesMeetingAtTheCornerPole) {
  const Pose2D pose{3.0, 1.2, 0.5};
  const PoleLines lines = PoleLineExtractor().extract(scan_from(pose));
  bool end_line = false, side_line = false;
  const Eigen::Vector2d corner(4.55, 2.55);
  for (const auto& l : lines.matched) {
    const OutlineError e = outline_error(pose, l);
    EXPECT_LT(e.distance, kMaxDistance) << describe(pose, l);
    const double to_corner =
        std::min((to_global(pose, l.a) - corner).norm(), (to_global(pose, l.b) - corner).norm());
    if (e.side == 0) end_line = to_corner < 0.05;
    if (e.side == 2) side_line = to_corner < 0.05;
  }
  EXPECT_TRUE(end_line);
  EXPECT_TRUE(side_line);
}

TEST(PoleLines, MountTurnedToTheSideGivesLinesInTheRobotFrame) {
  // The goalkeeper's laser looks to its left (kGoalkeeperMount): the robot faces +x before its
  // goal, the laser +y, along the goal line. (Nearer the goal line, at (−3.9, −0.3), the goal's
  // side wall hides part of the pole next to it and the end line's poles overlap each other: too
  // few virtual lines are left.)
  csf::sim::SensorConfig sensors;
  sensors.mounts = {csf::sim::kGoalkeeperMount};
  const Pose2D pose{-3.4, 0.2, 0.0};
  const LaserScan scan = scan_from(pose, {}, 11, sensors);
  ASSERT_NEAR(scan.mount.theta, kPi / 2, 1e-12);
  const PoleLines lines = PoleLineExtractor().extract(scan);
  std::vector<int> sides;
  for (const auto& l : lines.matched) {
    const OutlineError e = outline_error(pose, l);
    EXPECT_LT(e.distance, kMaxDistance) << describe(pose, l);
    EXPECT_LT(e.angle, kMaxAngle) << describe(pose, l);
    sides.push_back(e.side);
  }
  // The +y side line ahead of the laser, the own end line beside the goal to its left.
  EXPECT_THAT(sides, ::testing::IsSupersetOf({1, 2}));
}

TEST(PoleLines, NoEchoesGiveNothing) {
  LaserScan scan;
  scan.ranges.assign(361, 0.0f);
  for (const PoleLines& lines :
       {PoleLineExtractor().extract(scan), PoleLineExtractor().extract(LaserScan{})}) {
    EXPECT_TRUE(lines.clusters.empty());
    EXPECT_TRUE(lines.virtual_lines.empty());
    EXPECT_TRUE(lines.matched.empty());
    EXPECT_TRUE(lines.filtered.empty());
  }
}

// --- Synthetic scans: rows of poles, exact ray casting, no noise --------------------------------

struct Circle {
  Eigen::Vector2d centre;
  double radius;
};

std::vector<Circle> row(double y, double x_from, double x_to, double spacing = 0.4) {
  std::vector<Circle> out;
  for (int i = 0;; ++i) {
    const double x = x_from + spacing * i;
    if (x > x_to + 1e-9) break;
    out.push_back({{x, y}, 0.05});
  }
  return out;
}

// A 361-beam scan over 180° from the origin facing +y (robot frame = sensor frame rotated by
// 90°: the mount faces +y), nearest hit of each beam.
LaserScan cast(const std::vector<Circle>& circles) {
  LaserScan scan;
  scan.mount = {0.0, 0.0, kPi / 2};
  scan.ranges.assign(361, 0.0f);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a =
        scan.mount.theta + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& c : circles) {
      const double t = c.centre.dot(d);
      const double h2 = c.centre.squaredNorm() - t * t;
      if (h2 > c.radius * c.radius || t <= 0.0) continue;
      best = std::min(best, t - std::sqrt(c.radius * c.radius - h2));
    }
    if (best <= scan.max_range) scan.ranges[i] = static_cast<float>(best);
  }
  return scan;
}

std::vector<Circle> joined(std::vector<Circle> a, const std::vector<Circle>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The y of a line parallel to the x axis, or NaN if it is not one.
double row_y(const ScanLine& l) {
  if (std::abs(l.a.y() - l.b.y()) > 0.01) return std::nan("");
  return (l.a.y() + l.b.y()) / 2;
}

TEST(PoleLines, ExactRowGivesOneCandidateThroughTheCentres) {
  const PoleLines lines = PoleLineExtractor().extract(cast(row(2.0, -1.2, 1.2)));
  ASSERT_EQ(lines.clusters.size(), 7u);
  EXPECT_EQ(lines.virtual_lines.size(), 6u);
  ASSERT_EQ(lines.matched.size(), 1u);
  EXPECT_TRUE(lines.filtered.empty());
  const ScanLine& l = lines.matched[0];
  EXPECT_EQ(l.support, 6);
  EXPECT_NEAR(l.a.y(), 2.0, 0.005);
  EXPECT_NEAR(l.b.y(), 2.0, 0.005);
  // a before b counter-clockwise from the laser: right end first.
  EXPECT_NEAR(l.a.x(), 1.2, 0.01);
  EXPECT_NEAR(l.b.x(), -1.2, 0.01);
}

TEST(PoleLines, CandidateBehindACloserOneIsFiltered) {
  // A near row at y = 2 (5 poles, 4 virtual lines) and a longer row at y = 3.5 behind it, seen
  // beside it on both sides: its two visible parts merge into one candidate whose angular
  // interval contains the near row's.
  const auto near = row(2.0, -0.8, 0.8), far = row(3.5, -3.2, 3.2);
  const PoleLines lines = PoleLineExtractor().extract(cast(joined(near, far)));
  ASSERT_EQ(lines.matched.size(), 1u);
  EXPECT_NEAR(row_y(lines.matched[0]), 2.0, 0.005);
  bool far_filtered = false;
  for (const auto& l : lines.filtered) {
    if (std::abs(row_y(l) - 3.5) < 0.005 && l.length() > 6.0) far_filtered = true;
  }
  EXPECT_TRUE(far_filtered);
  // Alone, the far row would be matched.
  const PoleLines alone = PoleLineExtractor().extract(cast(far));
  ASSERT_EQ(alone.matched.size(), 1u);
  EXPECT_NEAR(row_y(alone.matched[0]), 3.5, 0.005);
}

TEST(PoleLines, PartlyCoveredCandidateIsFiltered) {
  // The near row at y = 1 is close enough that its gaps show 0.9 m windows of the row at y = 3,
  // which runs from behind the near row's middle to well beyond its end: partly covered.
  const auto near = row(1.0, -0.8, 0.8), far = row(3.0, 0.0, 4.0);
  const PoleLines lines = PoleLineExtractor().extract(cast(joined(near, far)));
  ASSERT_EQ(lines.matched.size(), 1u);
  EXPECT_NEAR(row_y(lines.matched[0]), 1.0, 0.005);
  bool far_filtered = false;
  for (const auto& l : lines.filtered) {
    if (std::abs(row_y(l) - 3.0) < 0.005) far_filtered = true;
  }
  EXPECT_TRUE(far_filtered);
}

TEST(PoleLines, ShortCandidateInFrontDoesNotCover) {
  // The near row has only 2 virtual lines: filtered for too few, it covers nothing, and the far
  // row behind it is matched.
  const auto near = row(2.0, -0.4, 0.4), far = row(3.5, -3.2, 3.2);
  const PoleLines lines = PoleLineExtractor().extract(cast(joined(near, far)));
  ASSERT_EQ(lines.matched.size(), 1u);
  EXPECT_NEAR(row_y(lines.matched[0]), 3.5, 0.005);
  ASSERT_EQ(lines.filtered.size(), 1u);
  EXPECT_NEAR(row_y(lines.filtered[0]), 2.0, 0.005);
  EXPECT_EQ(lines.filtered[0].support, 2);
}

TEST(PoleLines, TooShortOrTooFewVirtualLinesAreFiltered) {
  const auto scan = cast(row(2.0, -0.4, 0.4));  // 3 poles, 2 virtual lines, 0.8 m
  const auto matched = [&](int min_virtual_lines, double min_length) {
    PoleLineConfig config;
    config.min_virtual_lines = min_virtual_lines;
    config.min_length = min_length;
    const PoleLines lines = PoleLineExtractor(config).extract(scan);
    EXPECT_EQ(lines.matched.size() + lines.filtered.size(), 1u);
    return lines.matched.size() == 1;
  };
  EXPECT_FALSE(matched(3, 1.0));   // the defaults: both too short and too few
  EXPECT_FALSE(matched(2, 1.0));   // enough virtual lines, too short
  EXPECT_FALSE(matched(3, 0.75));  // long enough, too few
  EXPECT_TRUE(matched(2, 0.75));
  EXPECT_TRUE(matched(1, 0.0));
}

TEST(PoleLines, GapOfTwiceTheSpacingIsNoVirtualLineButCollinearPartsMerge) {
  // Poles at x = -1.2 .. 1.2 with the one at x = 0 missing.
  auto poles = row(2.0, -1.2, -0.4);
  const auto right = row(2.0, 0.4, 1.2);
  poles.insert(poles.end(), right.begin(), right.end());
  const PoleLines lines = PoleLineExtractor().extract(cast(poles));
  EXPECT_EQ(lines.virtual_lines.size(), 4u);
  ASSERT_EQ(lines.matched.size(), 1u);
  EXPECT_EQ(lines.matched[0].support, 4);
  EXPECT_NEAR(lines.matched[0].length(), 2.4, 0.01);
}

TEST(PoleLines, WideClusterIsNotAPole) {
  // A 30 cm wide "robot" face at y = 1.5 in front of a row: no pole there.
  auto circles = row(2.5, -1.2, 1.2);
  for (double x = -0.15; x <= 0.15 + 1e-9; x += 0.01) circles.push_back({{x, 1.5}, 0.01});
  const PoleLines lines = PoleLineExtractor().extract(cast(circles));
  for (const auto& c : lines.clusters) EXPECT_GT(c.y(), 2.4);
}

TEST(PoleLines, SinglePointClustersArePoles) {
  // Far poles at 7 m: 0.8° wide, one or two beams each.
  const PoleLines lines = PoleLineExtractor().extract(cast(row(7.0, -1.2, 1.2)));
  EXPECT_EQ(lines.clusters.size(), 7u);
  ASSERT_EQ(lines.matched.size(), 1u);
  EXPECT_NEAR(row_y(lines.matched[0]), 7.0, 0.01);
}

// --- Accuracy over random poses ---------------------------------------------------------------

TEST(PoleLines, AccuracyOverRandomPoses) {
  csf::perception::testing::Noise noise(2002);
  const PoleLineExtractor extractor;
  const int poses = 60;
  int with_match = 0, lines = 0;
  double sum_distance = 0.0, sum_angle = 0.0, worst_distance = 0.0, worst_angle = 0.0;
  for (int k = 0; k < poses; ++k) {
    const Pose2D pose{-4.2 + 8.4 * noise.uniform(), -2.2 + 4.4 * noise.uniform(),
                      -kPi + 2 * kPi * noise.uniform()};
    const PoleLines result =
        extractor.extract(scan_from(pose, {}, 100 + static_cast<std::uint64_t>(k)));
    if (!result.matched.empty()) ++with_match;
    for (const auto& l : result.matched) {
      const OutlineError e = outline_error(pose, l);
      ++lines;
      sum_distance += e.mean_distance;
      sum_angle += e.angle;
      worst_distance = std::max(worst_distance, e.distance);
      worst_angle = std::max(worst_angle, e.angle);
      EXPECT_LT(e.distance, kMaxDistance)
          << describe(pose, l) << " at pose " << pose.x << ", " << pose.y << ", " << pose.theta;
      EXPECT_LT(e.angle, kMaxAngle)
          << describe(pose, l) << " at pose " << pose.x << ", " << pose.y << ", " << pose.theta;
    }
  }
  ASSERT_GT(lines, 0);
  const double mean_distance = sum_distance / lines, mean_angle = sum_angle / lines;
  std::printf(
      "  %d random poses: %d with a matched line, %d lines; end points from the outline: "
      "mean %.1f mm, worst %.1f mm; angle: mean %.2f deg, worst %.2f deg\n",
      poses, with_match, lines, mean_distance * 1000, worst_distance * 1000, mean_angle / kDeg,
      worst_angle / kDeg);
  EXPECT_GE(with_match, poses * 9 / 10);
  EXPECT_LT(mean_distance, 0.015);
  EXPECT_LT(mean_angle, 0.5 * kDeg);
}

// --- Configuration -----------------------------------------------------------------------------

void expect_bad(void (*set)(PoleLineConfig&), const std::string& key) {
  PoleLineConfig c;
  set(c);
  try {
    PoleLineExtractor ex(c);
    ADD_FAILURE() << key << " was accepted";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
    EXPECT_THAT(e.what(), HasSubstr("pole_lines." + key + " = ")) << e.what();
  }
}

TEST(PoleLines, BadConfigThrowsNamingTheKey) {
  EXPECT_NO_THROW(PoleLineConfig{}.validate());
  expect_bad([](PoleLineConfig& c) { c.pole_spacing = 0.0; }, "pole_spacing");
  expect_bad([](PoleLineConfig& c) { c.pole_spacing = std::nan(""); }, "pole_spacing");
  expect_bad([](PoleLineConfig& c) { c.spacing_tolerance = -0.01; }, "spacing_tolerance");
  expect_bad([](PoleLineConfig& c) { c.spacing_tolerance = 0.2; }, "spacing_tolerance");
  expect_bad([](PoleLineConfig& c) { c.pole_radius = -0.05; }, "pole_radius");
  expect_bad([](PoleLineConfig& c) { c.pole_radius = 0.3; }, "pole_radius");
  expect_bad([](PoleLineConfig& c) { c.cluster_gap = 0.0; }, "cluster_gap");
  expect_bad([](PoleLineConfig& c) { c.max_cluster_width = -1.0; }, "max_cluster_width");
  expect_bad([](PoleLineConfig& c) { c.merge_distance = 0.0; }, "merge_distance");
  expect_bad([](PoleLineConfig& c) { c.merge_angle = 0.0; }, "merge_angle");
  expect_bad([](PoleLineConfig& c) { c.merge_angle = 1.0; }, "merge_angle");
  expect_bad([](PoleLineConfig& c) { c.min_length = -1.0; }, "min_length");
  expect_bad([](PoleLineConfig& c) { c.min_length = std::numeric_limits<double>::infinity(); },
             "min_length");
  expect_bad([](PoleLineConfig& c) { c.min_virtual_lines = 0; }, "min_virtual_lines");
  expect_bad([](PoleLineConfig& c) { c.cover_tolerance = -0.1; }, "cover_tolerance");
  expect_bad([](PoleLineConfig& c) { c.cover_tolerance = 4.0; }, "cover_tolerance");
}

}  // namespace
