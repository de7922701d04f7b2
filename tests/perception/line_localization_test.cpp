// Self-localization by line matching (paper III-A): the matcher recovers known pose offsets from
// simulated scans and reports degenerate geometry (the Kalman filter is pose_filter_test.cpp);
// and the evaluation — 60 simulated seconds of a match-like drive among 7 other robots on the
// 2001 field, against the paper's "error of about 2 cm and 1°".
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <csf/error.hpp>
#include <csf/perception/laser_localizer.hpp>
#include <csf/perception/line_extraction.hpp>
#include <csf/perception/line_matching.hpp>
#include <csf/perception/pose_filter.hpp>
#include <csf/sim/field.hpp>
#include <csf/sim/field_outline.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

#include "perception/perception_test_util.hpp"

namespace {

using csf::model::Pose2D;
using csf::perception::ExtractedLine;
using csf::perception::LaserLocalizer;
using csf::perception::LaserLocalizerConfig;
using csf::perception::LineExtractor;
using csf::perception::LineMatcher;
using csf::perception::LineMatchingConfig;
using csf::perception::MatchStatus;
using csf::perception::ModelLine;
using csf::perception::PoseFilter;
using csf::perception::PoseFilterConfig;
using csf::perception::testing::at_seconds;
using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

std::vector<ModelLine> model_of(const std::vector<csf::sim::Segment>& segments) {
  std::vector<ModelLine> out;
  for (const auto& s : segments) out.push_back({s.a, s.b});
  return out;
}
std::vector<ModelLine> wall_model() {
  return model_of(csf::sim::visible_wall_faces(csf::sim::Field::rules_2001()));
}

csf::sim::RobotConfig robot(const char* name, const Pose2D& pose) {
  csf::sim::RobotConfig rc;
  rc.name = name;
  rc.pose = pose;
  return rc;
}

double position_error(const Pose2D& a, const Pose2D& b) {
  return (a.position() - b.position()).norm();
}
double heading_error(const Pose2D& a, const Pose2D& b) {
  return std::abs(csf::model::normalize_angle(a.theta - b.theta));
}

// Points of a global segment as a robot at `pose` would see them (robot frame), every `step` m.
ExtractedLine seen_line(const Pose2D& pose, Eigen::Vector2d a, Eigen::Vector2d b, double step,
                        csf::perception::testing::Noise& noise, double sigma) {
  std::vector<Eigen::Vector2d> points;
  const double len = (b - a).norm();
  const Eigen::Vector2d u = (b - a) / len, n(-u.y(), u.x());
  for (double s = 0; s <= len; s += step) {
    points.push_back(pose.to_local(a + s * u + sigma * noise.gaussian() * n));
  }
  return csf::perception::fit_line(std::move(points));
}

// ---- matching ------------------------------------------------------------------------------

// A robot on the 2001 field with two others in view; the prediction is 10 cm and 3° off. The
// matched pose is back within 1 cm and 0.2° (the fit has a few hundred points at 1 cm noise, its
// own σ is about a millimetre), and the covariance says so.
TEST(LineMatching, RecoversAKnownOffsetFromASimulatedScan) {
  const std::vector<std::pair<Pose2D, Pose2D>> cases{{{-1.0, 0.5, 0.3}, {0.2, 0.9, 0.0}},
                                                     {{2.5, -1.0, 2.0}, {1.8, 0.3, 1.0}},
                                                     {{3.9, 1.8, -0.9}, {4.0, 0.2, 1.6}}};
  for (const auto& [truth, other] : cases) {
    csf::sim::WorldConfig wc;
    wc.ball_position = {-4.0, -2.2};
    wc.robots.push_back(robot("observer", truth));
    wc.robots.push_back(robot("other", other));
    csf::sim::World world(wc);
    csf::sim::SensorSuite suite(world, {}, 21);
    const auto lines = LineExtractor().extract(suite.laser(0, at_seconds(1)));
    const LineMatcher matcher(wall_model());
    const Pose2D predicted{truth.x + 0.10, truth.y - 0.07, truth.theta + 3 * kDeg};
    const auto m = matcher.match(lines, predicted);
    std::printf("  %s; error %.1f mm, %.3f°\n", m.describe().c_str(),
                1000 * position_error(m.pose, truth), heading_error(m.pose, truth) / kDeg);
    ASSERT_EQ(m.status, MatchStatus::matched) << m.describe();
    EXPECT_LT(position_error(m.pose, truth), 0.01);
    EXPECT_LT(heading_error(m.pose, truth), 0.2 * kDeg);
    EXPECT_GE(m.pairs.size(), 2u);
    EXPECT_LT(std::sqrt(m.covariance(0, 0)), 0.01);
    EXPECT_LT(std::sqrt(m.covariance(2, 2)), 0.2 * kDeg);
    EXPECT_GT(m.covariance.determinant(), 0.0);
    EXPECT_TRUE(m.unobservable_direction.isZero());
    EXPECT_NEAR(m.rms, 0.01, 0.004);
  }
}

// Only parallel lines (the side wall y = 2.5, then both side walls): the position along them is
// unobservable. Across them and in θ the offset is corrected; along them the pose stays as
// predicted and the covariance is huge in exactly that direction.
TEST(LineMatching, ParallelLinesOnlyReportTheUnobservableDirection) {
  const Pose2D truth{0.5, 0.3, 0.2};
  const Pose2D predicted{0.65, 0.22, 0.2 + 2 * kDeg};
  csf::perception::testing::Noise noise(3);
  std::vector<ExtractedLine> lines{seen_line(truth, {-2.0, 2.5}, {3.0, 2.5}, 0.02, noise, 0.01)};
  const LineMatcher matcher(wall_model());
  for (int walls = 1; walls <= 2; ++walls) {
    if (walls == 2) lines.push_back(seen_line(truth, {-3.0, -2.5}, {2.0, -2.5}, 0.02, noise, 0.01));
    const auto m = matcher.match(lines, predicted);
    std::printf("  %s\n", m.describe().c_str());
    ASSERT_EQ(m.status, MatchStatus::degenerate);
    EXPECT_TRUE(m.usable());
    EXPECT_THAT(m.describe(), HasSubstr("unobservable"));
    EXPECT_NEAR(std::abs(m.unobservable_direction.x()), 1.0, 1e-9);
    EXPECT_NEAR(m.pose.x, predicted.x, 1e-9);  // not moved along the lines
    EXPECT_NEAR(m.pose.y, truth.y, 0.003);
    EXPECT_NEAR(m.pose.theta, truth.theta, 0.1 * kDeg);
    EXPECT_GT(m.covariance(0, 0), 1e3);
    EXPECT_LT(m.covariance(1, 1), 1e-4);
    EXPECT_LT(m.covariance(2, 2), 1e-5);
  }
  // Add a perpendicular wall and everything is observable.
  lines.push_back(seen_line(truth, {4.5, 1.0}, {4.5, 2.5}, 0.02, noise, 0.01));
  const auto m = matcher.match(lines, predicted);
  EXPECT_EQ(m.status, MatchStatus::matched);
  EXPECT_LT(position_error(m.pose, truth), 0.005);
}

TEST(LineMatching, NothingToMatchOrABadFitIsReportedNotThrown) {
  const LineMatcher matcher(wall_model());
  const Pose2D predicted{0.0, 0.0, 0.0};
  const auto none = matcher.match({}, predicted);
  EXPECT_EQ(none.status, MatchStatus::no_lines);
  EXPECT_FALSE(none.usable());
  EXPECT_NEAR(none.pose.x, 0.0, 0.0);
  // A line 1 m from every wall: outside the distance gate.
  csf::perception::testing::Noise noise(4);
  const auto far =
      matcher.match({seen_line(predicted, {-2, 1.5}, {2, 1.5}, 0.02, noise, 0.0)}, predicted);
  EXPECT_EQ(far.status, MatchStatus::no_lines);
  // A "wall" of points scattered 8 cm around y = 2.5: associated, but not a fit to trust.
  const auto rough = matcher.match({seen_line(predicted, {-2, 2.5}, {2, 2.5}, 0.01, noise, 0.08),
                                    seen_line(predicted, {4.5, 1}, {4.5, 2.5}, 0.01, noise, 0.08)},
                                   predicted);
  EXPECT_EQ(rough.status, MatchStatus::poor_fit) << rough.describe();
  EXPECT_FALSE(rough.usable());
}

// Lines without points (as the pole field's virtual lines come): end points only, still exact.
TEST(LineMatching, LinesWithoutPointsMatchByTheirEndPoints) {
  const Pose2D truth{1.0, -0.5, 0.7};
  std::vector<csf::perception::ScanLine> lines;
  for (const auto& [a, b] : std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>{
           {{0.0, 2.5}, {3.0, 2.5}}, {{4.5, 1.0}, {4.5, 2.3}}}) {
    csf::perception::ScanLine l;
    l.a = truth.to_local(a);
    l.b = truth.to_local(b);
    l.support = 8;
    lines.push_back(l);
  }
  const auto m =
      LineMatcher(wall_model()).match(csf::perception::from_scan_lines(lines), {1.08, -0.45, 0.72});
  ASSERT_EQ(m.status, MatchStatus::matched);
  EXPECT_LT(position_error(m.pose, truth), 1e-6);
  EXPECT_LT(heading_error(m.pose, truth), 1e-6);
}

TEST(LineMatching, BadConfigurationsAndModelsAreNamed) {
  auto expect_bad = [](LineMatchingConfig c, std::vector<ModelLine> model, const char* message) {
    try {
      LineMatcher m(std::move(model), c);
      ADD_FAILURE() << "no error for " << message;
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
      EXPECT_THAT(e.what(), HasSubstr(message));
    }
  };
  LineMatchingConfig c;
  c.gate_distance = 0;
  expect_bad(c, wall_model(), "line_matching.gate_distance = 0");
  c = {};
  c.iterations = 0;
  expect_bad(c, wall_model(), "line_matching.iterations = 0");
  c = {};
  c.parallel_angle = 2;
  expect_bad(c, wall_model(), "line_matching.parallel_angle = 2");
  expect_bad({}, {{{1, 1}, {1, 1}}}, "line_matching.model[0].length = 0");
}

// ---- the localizer --------------------------------------------------------------------------

// A simple waypoint follower for a differential drive: head for the waypoint, pushed away from
// robots closer than 1 m (a potential field), turn on the spot when facing more than 1 rad off,
// wait while a robot is less than 0.65 m ahead; next waypoint within 0.25 m, or when the robot
// has made less than 5 cm of progress in 2 s (it is jammed).
struct WaypointDriver {
  std::vector<Eigen::Vector2d> waypoints;
  double max_speed = 1.0;
  std::size_t next = 0;
  int cycles = 0;
  Eigen::Vector2d checkpoint = Eigen::Vector2d::Constant(1e9);

  csf::model::MotionCommand command(const csf::sim::World& world, int self) {
    const Pose2D pose = world.robot(self).pose;
    if (++cycles % 20 == 0) {
      if ((pose.position() - checkpoint).norm() < 0.05) next = (next + 1) % waypoints.size();
      checkpoint = pose.position();
    }
    Eigen::Vector2d d = waypoints[next] - pose.position();
    if (d.norm() < 0.25) {
      next = (next + 1) % waypoints.size();
      d = waypoints[next] - pose.position();
    }
    Eigen::Vector2d want = d.normalized();
    bool blocked = false;
    for (int r = 0; r < world.robot_count(); ++r) {
      if (r == self) continue;
      const Eigen::Vector2d away = pose.position() - world.robot(r).pose.position();
      const double dist = away.norm();
      if (dist < 1.0) want += 0.8 * (1.0 / dist - 1.0) * away / dist;
      const Eigen::Vector2d local = pose.to_local(world.robot(r).pose.position());
      if (dist < 0.65 && local.x() > 0 && std::abs(local.y()) < 0.45) blocked = true;
    }
    const double e = csf::model::normalize_angle(std::atan2(want.y(), want.x()) - pose.theta);
    csf::model::MotionCommand c;
    c.omega = std::clamp(2.5 * e, -2.5, 2.5);
    c.v = std::abs(e) > 1.0 || blocked ? 0.0 : std::min(max_speed, 0.2 + d.norm()) * std::cos(e);
    return c;
  }
};

struct DriveResult {
  double mean_position = 0, max_position = 0, mean_heading = 0, max_heading = 0;
  double odometry_final_position = 0, odometry_final_heading = 0;
  int cycles = 0, localized = 0, matched = 0, degenerate = 0, unusable = 0, rejected = 0;
  double distance = 0, turned = 0;  // robot 0's path
  double robot_echoes = 0;          // per scan, mean: echoes more than 5 cm from every wall face
  int scans_with_robots = 0;        // scans with at least 10 such echoes
  double nees = 0;                  // mean of eᵀP⁻¹e over (x, y, θ): 3 if P is honest
};

// THE EVALUATION. Robot 0 drives a lap of the field twice (about 40 m in 60 s, up to 1 m/s, sharp
// turns) while 7 others drive around it: two cross its view in midfield, two run along the side
// walls 35 cm from them, two keep goal in front of the goals, one circles the centre. 10 Hz
// cycles: step the world, read odometry and laser of robot 0, one localizer update; the error is
// the distance of the estimate from the true pose.
DriveResult drive_a_match(std::uint64_t seed) {
  const Pose2D start{-1.0, -0.5, 0.0};
  csf::sim::WorldConfig wc;  // the 2001 field
  wc.ball_position = {0.0, 0.0};
  wc.robots.push_back(robot("own-1", start));
  std::vector<WaypointDriver> drivers{
      {{{2.5, -1.5}, {3.8, 0.5}, {1.0, 1.8}, {-2.5, 1.5}, {-3.8, -0.5}, {-1.5, -1.8}, {0.5, 0.0}}}};
  auto add = [&](const char* name, const Pose2D& pose, std::vector<Eigen::Vector2d> path,
                 double speed) {
    wc.robots.push_back(robot(name, pose));
    drivers.push_back({std::move(path), speed});
  };
  add("crosser-1", {1.2, -2.0, kPi / 2}, {{1.2, 2.0}, {1.2, -2.0}}, 0.8);
  add("crosser-2", {-2.0, 2.0, -kPi / 2}, {{-2.0, -2.0}, {-2.0, 2.0}}, 0.7);
  add("wall-top", {-3.5, 2.15, 0.0}, {{3.8, 2.15}, {-3.8, 2.15}}, 0.9);
  add("wall-bottom", {3.5, -2.15, kPi}, {{-3.8, -2.15}, {3.8, -2.15}}, 0.9);
  add("keeper-blue", {4.1, 0.0, kPi / 2}, {{4.1, 0.8}, {4.1, -0.8}}, 0.5);
  add("keeper-yellow", {-4.1, 0.0, -kPi / 2}, {{-4.1, -0.8}, {-4.1, 0.8}}, 0.5);
  add("midfield", {0.0, 1.0, kPi}, {{-1.0, 0.0}, {0.0, -1.0}, {1.0, 0.0}, {0.0, 1.0}}, 0.6);
  csf::sim::World world(wc);
  csf::sim::SensorSuite suite(world, {}, seed);
  LaserLocalizer localizer(wall_model(), start);

  DriveResult run;
  const auto faces = csf::sim::visible_wall_faces(wc.field);
  auto cycle = [&] {
    const csf::TimePoint now = at_seconds(world.time());
    const auto odometry = suite.odometry(0, now);
    const auto scan = suite.laser(0, now);
    const auto loc = localizer.update(odometry, scan);
    // How much of the scan the other robots took.
    int echoes = 0;
    for (const auto& p : csf::perception::scan_points(scan)) {
      const Eigen::Vector2d g = (world.robot(0).pose * Pose2D{p.x(), p.y(), 0.0}).position();
      double nearest = 1e9;
      for (const auto& f : faces) {
        const Eigen::Vector2d d = f.b - f.a;
        const double u = std::clamp((g - f.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        nearest = std::min(nearest, (g - f.a - u * d).norm());
      }
      echoes += nearest > 0.05;
    }
    run.robot_echoes += echoes;
    run.scans_with_robots += echoes >= 10;
    return std::pair{loc, odometry};
  };
  cycle();  // at rest: the reference odometry pose and a first match
  Pose2D previous = start;
  for (int k = 0; k < 600; ++k) {
    for (int r = 0; r < world.robot_count(); ++r) {
      world.set_command(r, drivers[static_cast<std::size_t>(r)].command(world, r));
    }
    world.step_cycle();
    const auto [loc, odometry] = cycle();
    const Pose2D truth = world.robot(0).pose;
    run.distance += (truth.position() - previous.position()).norm();
    run.turned += heading_error(truth, previous);
    previous = truth;
    const double ep = position_error(loc.pose, truth), eh = heading_error(loc.pose, truth);
    const Eigen::Vector3d e(loc.pose.x - truth.x, loc.pose.y - truth.y,
                            csf::model::normalize_angle(loc.pose.theta - truth.theta));
    run.nees += e.dot(loc.covariance.ldlt().solve(e));
    run.mean_position += ep;
    run.mean_heading += eh;
    run.max_position = std::max(run.max_position, ep);
    run.max_heading = std::max(run.max_heading, eh);
    run.localized += loc.localized;
    const auto& m = localizer.last_match();
    run.matched += m.status == MatchStatus::matched;
    run.degenerate += m.status == MatchStatus::degenerate;
    run.rejected += m.usable() && !localizer.last_update().accepted;
    run.odometry_final_position = position_error(odometry.pose, truth);
    run.odometry_final_heading = heading_error(odometry.pose, truth);
    ++run.cycles;
  }
  run.mean_position /= run.cycles;
  run.mean_heading /= run.cycles;
  run.robot_echoes /= run.cycles + 1;
  run.nees /= run.cycles;
  return run;
}

TEST(LaserLocalizer, AMatchLikeDriveAmongSevenRobotsIsWithinTwoCentimetresAndOneDegree) {
  for (std::uint64_t seed : {2001u, 7u}) {
    const DriveResult r = drive_a_match(seed);
    std::printf(
        "  seed %llu: %d cycles; position error mean %.1f mm, max %.1f mm; heading error mean "
        "%.3f°, max %.3f°\n  matches: %d full, %d degenerate, %d unusable, %d rejected by the "
        "gate; localized %d; odometry alone at the end: %.0f mm, %.1f°; robot 0 drove %.1f m, "
        "turned %.0f rad; %.0f robot echoes per scan, robots in %d scans; NEES %.2f\n",
        static_cast<unsigned long long>(seed), r.cycles, 1000 * r.mean_position,
        1000 * r.max_position, r.mean_heading / kDeg, r.max_heading / kDeg, r.matched, r.degenerate,
        r.unusable, r.rejected, r.localized, 1000 * r.odometry_final_position,
        r.odometry_final_heading / kDeg, r.distance, r.turned, r.robot_echoes, r.scans_with_robots,
        r.nees);
    ::testing::Test::RecordProperty("mean_position_error_mm_seed_" + std::to_string(seed),
                                    std::to_string(1000 * r.mean_position));
    ::testing::Test::RecordProperty("mean_heading_error_deg_seed_" + std::to_string(seed),
                                    std::to_string(r.mean_heading / kDeg));
    // The paper's figures, and bounds on the worst cycle.
    EXPECT_LE(r.mean_position, 0.02);
    EXPECT_LE(r.mean_heading, 1.0 * kDeg);
    EXPECT_LE(r.max_position, 0.10);
    EXPECT_LE(r.max_heading, 3.0 * kDeg);
    EXPECT_EQ(r.localized, r.cycles);
    EXPECT_GT(r.matched, r.cycles / 2);
    EXPECT_GT(r.distance, 30.0);                       // it really drove: no jam
    EXPECT_GT(r.scans_with_robots, r.cycles * 3 / 4);  // and others were in view
    // The reported covariance is honest: the normalised error squared averages about 3.
    EXPECT_GT(r.nees, 0.5);
    EXPECT_LT(r.nees, 6.0);
    // Without the scans the same drive ends far off: the test measures the localization.
    EXPECT_GT(r.odometry_final_position, 5 * r.mean_position);
  }
}

TEST(LaserLocalizer, IsLocalizedAfterTheFirstMatchFromTheKickOffPose) {
  const Pose2D truth{-2.0, 1.0, -0.4};
  csf::sim::WorldConfig wc;
  wc.ball_position = {-4.0, -2.2};
  wc.robots.push_back(robot("own-1", truth));
  csf::sim::World world(wc);
  csf::sim::SensorSuite suite(world, {}, 8);
  LaserLocalizer localizer(wall_model(), {truth.x + 0.04, truth.y - 0.03, truth.theta + 0.03});
  const auto loc =
      localizer.update(suite.odometry(0, at_seconds(0)), suite.laser(0, at_seconds(0)));
  EXPECT_TRUE(loc.localized);
  EXPECT_GE(loc.quality, 2.0);
  EXPECT_EQ(loc.stamp, at_seconds(0));
  EXPECT_LT(position_error(loc.pose, truth), 0.01);
  EXPECT_LT(loc.covariance(0, 0), 1e-4);
  // Without any echo nothing matches: the pose is odometry's, not localized again after a reset.
  localizer.reset(truth);
  csf::model::LaserScan empty;
  empty.ranges.assign(361, 0.0f);
  const auto blind = localizer.update(suite.odometry(0, at_seconds(0.1)), empty);
  EXPECT_FALSE(blind.localized);
  EXPECT_EQ(localizer.last_match().status, MatchStatus::no_lines);
  EXPECT_EQ(blind.quality, 0.0);
}

// The goalkeeper's laser is mounted 90° to the left (paper IV): it drives along its goal line
// facing −y, so the laser looks into the field. 10 s back and forth: still within a centimetre.
TEST(LaserLocalizer, TheGoalkeepersSideMountedLaserLocalizesToo) {
  const Pose2D start{-4.1, 0.0, -kPi / 2};
  csf::sim::WorldConfig wc;
  wc.ball_position = {0.0, 0.0};
  wc.robots.push_back(robot("goalie", start));
  wc.robots.push_back(robot("striker", {-2.5, 0.4, kPi}));
  csf::sim::World world(wc);
  csf::sim::SensorConfig sc;
  sc.mounts = {csf::sim::kGoalkeeperMount};
  csf::sim::SensorSuite suite(world, sc, 12);
  LaserLocalizer localizer(wall_model(), start);
  localizer.update(suite.odometry(0, at_seconds(0)), suite.laser(0, at_seconds(0)));
  double sum = 0, worst = 0;
  for (int k = 0; k < 100; ++k) {
    const Pose2D p = world.robot(0).pose;
    csf::model::MotionCommand c;
    c.v = (k / 15) % 2 == 0 ? 0.6 : -0.6;  // along the goal line, forward is −y
    c.omega = 2.0 * csf::model::normalize_angle(-kPi / 2 - p.theta);
    world.set_command(0, c);
    world.step_cycle();
    const auto now = at_seconds(world.time());
    const auto loc = localizer.update(suite.odometry(0, now), suite.laser(0, now));
    const double e = position_error(loc.pose, world.robot(0).pose);
    sum += e;
    worst = std::max(worst, e);
    EXPECT_LT(heading_error(loc.pose, world.robot(0).pose), 0.5 * kDeg);
  }
  std::printf("  goalkeeper: mean %.1f mm, max %.1f mm\n", 10 * sum, 1000 * worst);
  EXPECT_LT(sum / 100, 0.01);
  EXPECT_LT(worst, 0.03);
}

// A robot put down 25 cm from where the localizer was told (a wrong kick-off placement): the
// filter (σ 5 cm) rejects the matches as implausible at first, and after reinit_after of them in
// a row starts again from the match.
TEST(LaserLocalizer, RecoversFromAWrongStartPoseAfterRepeatedRejections) {
  const Pose2D truth{0.5, 0.5, 0.6};
  csf::sim::WorldConfig wc;
  wc.ball_position = {-4.0, -2.2};
  wc.robots.push_back(robot("own-1", truth));
  csf::sim::World world(wc);
  csf::sim::SensorSuite suite(world, {}, 9);
  LaserLocalizer localizer(wall_model(), {truth.x + 0.2, truth.y - 0.15, truth.theta});
  int rejected = 0;
  for (int k = 0; k < localizer.config().reinit_after + 3; ++k) {
    world.step_cycle();
    const auto now = at_seconds(world.time());
    const auto loc = localizer.update(suite.odometry(0, now), suite.laser(0, now));
    rejected = std::max(rejected, localizer.rejected_in_a_row());
    if (k < localizer.config().reinit_after - 1) {
      EXPECT_FALSE(loc.localized);
    }
  }
  EXPECT_EQ(rejected, localizer.config().reinit_after - 1);
  EXPECT_LT(position_error(localizer.filter().pose(), truth), 0.01);
}

// The line source is pluggable: on the 2002 field the scan lines come from elsewhere (here a
// perfect stand-in for the pole extractor: the pole outline seen from the true pose, as lines
// without points) and are matched with the pole outline.
TEST(LaserLocalizer, UsesAPluggedLineSource) {
  const auto field = csf::sim::Field::rules_2002();
  const Pose2D start{-1.0, 0.5, 0.3};
  csf::sim::WorldConfig wc;
  wc.field = field;
  wc.ball_position = {-4.0, -2.2};
  wc.robots.push_back(robot("own-1", start));
  csf::sim::World world(wc);
  csf::sim::SensorSuite suite(world, {}, 10);
  const auto outline = csf::sim::pole_outline(field);
  int calls = 0;
  auto source = [&](const csf::model::LaserScan&) {
    ++calls;
    const Pose2D truth = world.robot(0).pose;
    std::vector<csf::perception::ScanLine> lines;
    for (const auto& s : outline) {
      csf::perception::ScanLine l;
      l.a = truth.to_local(s.a);
      l.b = truth.to_local(s.b);
      l.support = 10;
      lines.push_back(l);
    }
    return csf::perception::from_scan_lines(lines);
  };
  LaserLocalizer localizer(model_of(outline), start, {}, source);
  WaypointDriver driver{{{2.0, 1.0}, {1.0, -1.5}}, 0.8};
  double worst = 0;
  for (int k = 0; k < 50; ++k) {
    world.set_command(0, driver.command(world, 0));
    world.step_cycle();
    const auto now = at_seconds(world.time());
    const auto loc = localizer.update(suite.odometry(0, now), suite.laser(0, now));
    worst = std::max(worst, position_error(loc.pose, world.robot(0).pose));
  }
  EXPECT_EQ(calls, 50);
  EXPECT_LT(worst, 0.01);
}

TEST(LaserLocalizer, BadConfigurationsAreNamed) {
  LaserLocalizerConfig lc;
  lc.reinit_after = 0;
  EXPECT_THAT([&] { LaserLocalizer l(wall_model(), {}, lc); },
              ::testing::ThrowsMessage<csf::Error>(HasSubstr("laser_localizer.reinit_after = 0")));
}

}  // namespace
