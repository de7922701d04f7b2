// Monte-Carlo localization (paper III-A) and its likelihood field, against the simulator's laser
// and odometry at 10 Hz: global localization from an unknown start, recovery after the robot is
// displaced, the 2002 field with every other pole removed, other robots in view; the camera's
// goal sightings, which tell the true pose from its point mirror.
#include "csf/perception/mcl.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <csf/error.hpp>
#include <csf/sim/field.hpp>
#include <csf/sim/field_outline.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

#include "perception/perception_test_util.hpp"

namespace {

using csf::model::GoalPercept;
using csf::model::GoalSighting;
using csf::model::normalize_angle;
using csf::model::Pose2D;
using csf::perception::LikelihoodField;
using csf::perception::LikelihoodFieldConfig;
using csf::perception::MclConfig;
using csf::perception::MclGoals;
using csf::perception::MclRegion;
using csf::perception::MonteCarloLocalizer;
using csf::perception::Particle;
using csf::perception::StaticCircle;
using csf::perception::StaticSegment;
using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

// ---------------------------------------------------------------------------------------------
// The map: the wall faces a robot can see (csf::sim::visible_wall_faces: the hidden back faces
// of the 20 cm walls would make a pose 20 cm off fit as well, a beam on an inner face landing on
// the outer one) and every pole the rules place (all_poles: a map made before poles were taken
// away still has them).

std::vector<StaticSegment> segments_of(const csf::sim::Field& field) {
  std::vector<StaticSegment> out;
  for (const auto& s : csf::sim::visible_wall_faces(field)) out.push_back({s.a, s.b});
  return out;
}

std::shared_ptr<const LikelihoodField> map_of(const csf::sim::Field& field) {
  std::vector<StaticCircle> circles;
  for (const auto& p : field.all_poles()) circles.push_back({p.centre, p.radius});
  return std::make_shared<const LikelihoodField>(segments_of(field), circles);
}

MclRegion region_of(const csf::sim::Rect& r) {
  return {r.x_min, r.y_min, r.x_max, r.y_max};
}

Pose2D mirror(const Pose2D& p) {
  return {-p.x, -p.y, normalize_angle(p.theta + kPi)};
}

double position_error(const Pose2D& a, const Pose2D& b) {
  return (a.position() - b.position()).norm();
}
double heading_error(const Pose2D& a, const Pose2D& b) {
  return std::abs(normalize_angle(a.theta - b.theta));
}
// The goal centres of `field` for the filter's config.
MclGoals goals_of(const csf::sim::Field& field) {
  MclGoals g;
  for (const auto end : {csf::sim::End::own, csf::sim::End::opponent}) {
    const auto goal = field.goal(end);
    (goal.colour == csf::sim::GoalColour::yellow ? g.yellow : g.blue) = goal.centre;
  }
  return g;
}

// What a camera with a field of view of ±45° around the heading reports from `pose`: each goal
// whose centre is in view, its bearing with N(0, sigma²) noise (occlusion by posts and robots is
// not modelled).
constexpr double kCameraHalfFov = 45 * kDeg;
constexpr double kCameraSigma = 0.02;  // rad
GoalPercept camera(const Pose2D& pose, const MclGoals& goals,
                   csf::perception::testing::Noise& noise) {
  GoalPercept out;
  for (const auto& [colour, centre] : {std::pair{csf::model::GoalColour::yellow, goals.yellow},
                                       std::pair{csf::model::GoalColour::blue, goals.blue}}) {
    const Eigen::Vector2d d = centre - pose.position();
    const double bearing = normalize_angle(std::atan2(d.y(), d.x()) - pose.theta);
    if (std::abs(bearing) > kCameraHalfFov) continue;
    out.goals.push_back({colour, normalize_angle(bearing + kCameraSigma * noise.gaussian()),
                         kCameraSigma * kCameraSigma});
  }
  return out;
}

bool close(const Pose2D& estimate, const Pose2D& truth, double metres = 0.10,
           double radians = 5 * kDeg) {
  return position_error(estimate, truth) < metres && heading_error(estimate, truth) < radians;
}

// ---------------------------------------------------------------------------------------------
// A simulated run (not movable: the sensor suite holds a reference to the world): robot 0 drives a
// closed path by waypoints (a pure-pursuit controller on the true pose, as a scripted robot would),
// the filter sees its odometry and laser every 100 ms, and with `config.goals` set also the
// camera's goal sightings from the true pose (camera() above).

struct Sample {
  double t = 0.0;
  Pose2D truth;
  csf::model::SelfLocalization estimate;
};

class SimRun {
 public:
  SimRun(const SimRun&) = delete;
  SimRun& operator=(const SimRun&) = delete;
  SimRun(const csf::sim::Field& field, const Pose2D& start, std::vector<Eigen::Vector2d> path,
         MclConfig config, std::uint64_t seed, std::vector<Pose2D> others = {})
      : world_(world_config(field, start, others)),
        suite_(world_, {}, seed + 1000),
        mcl_(map_of(field), config, seed),
        path_(std::move(path)),
        camera_noise_(seed + 2000) {}

  // Advances `seconds` of 100 ms cycles, recording every estimate.
  void drive(double seconds) {
    const auto cycles = static_cast<int>(std::lround(seconds * 10));
    for (int i = 0; i < cycles; ++i) {
      world_.set_command(0, command());
      world_.step_cycle();
      const auto now = csf::perception::testing::at_seconds(world_.time());
      auto odometry = suite_.odometry(0, now);
      odometry.pose = rebase_ * odometry.pose;
      odometry.pose.theta = normalize_angle(odometry.pose.theta);
      const auto scan = suite_.laser(0, now);
      const Pose2D truth = world_.robot(0).pose;
      if (const auto& goals = mcl_.config().goals) {
        auto percept = camera(truth, *goals, camera_noise_);
        percept.stamp = now;
        sightings_ += static_cast<long>(percept.goals.size());
        samples_.push_back({world_.time(), truth, mcl_.update(odometry, scan, percept)});
      } else {
        samples_.push_back({world_.time(), truth, mcl_.update(odometry, scan)});
      }
      injected_ += mcl_.last_injected();
    }
  }

  // Kidnapping: the robot is carried to `pose`; the filter is not told. The odometry would see
  // the jump (the simulator's odometry integrates the true motion between calls), so it is read
  // once at the new pose and its frame re-based so that the filter sees no motion at all.
  void kidnap(const Pose2D& pose) {
    const auto now = csf::perception::testing::at_seconds(world_.time());
    const Pose2D before = rebase_ * suite_.odometry(0, now).pose;
    world_.place_robot(0, pose);
    const Pose2D after = suite_.odometry(0, now).pose;
    rebase_ = before * inverse(after);
  }

  // The first time after which every estimate is within the bounds of `target` (truth, or its
  // mirror), or nullopt.
  std::optional<double> settled_since(double from, bool mirrored = false) const {
    std::optional<double> since;
    for (const auto& s : samples_) {
      if (s.t < from - 1e-9) continue;
      const Pose2D target = mirrored ? mirror(s.truth) : s.truth;
      if (close(s.estimate.pose, target)) {
        if (!since) since = s.t;
      } else {
        since.reset();
      }
    }
    return since;
  }

  struct Errors {
    double mean_position = 0, max_position = 0, mean_heading = 0, max_heading = 0;
    int localized = 0, count = 0;
  };
  Errors errors_from(double from, bool mirrored = false) const {
    Errors e;
    for (const auto& s : samples_) {
      if (s.t < from - 1e-9) continue;
      const Pose2D target = mirrored ? mirror(s.truth) : s.truth;
      const double p = position_error(s.estimate.pose, target);
      const double h = heading_error(s.estimate.pose, target);
      e.mean_position += p;
      e.mean_heading += h;
      e.max_position = std::max(e.max_position, p);
      e.max_heading = std::max(e.max_heading, h);
      e.localized += s.estimate.localized;
      ++e.count;
    }
    if (e.count > 0) {
      e.mean_position /= e.count;
      e.mean_heading /= e.count;
    }
    return e;
  }

  const std::vector<Sample>& samples() const { return samples_; }
  const MonteCarloLocalizer& mcl() const { return mcl_; }
  // Random particles injected so far.
  long injected() const { return injected_; }
  // Goal sightings fed so far.
  long sightings() const { return sightings_; }
  double time() const { return world_.time(); }

 private:
  static csf::sim::WorldConfig world_config(const csf::sim::Field& field, const Pose2D& start,
                                            const std::vector<Pose2D>& others) {
    csf::sim::WorldConfig c;
    c.field = field;
    c.ball_position = {3.0, -2.2};  // out of the way; the laser never sees it anyway
    csf::sim::RobotConfig robot;
    robot.name = "observer";
    robot.pose = start;
    c.robots.push_back(robot);
    for (const auto& p : others) {
      csf::sim::RobotConfig other;
      other.name = "other";
      other.team = csf::sim::Team::opponent;
      other.pose = p;
      c.robots.push_back(other);
    }
    return c;
  }

  static Pose2D inverse(const Pose2D& p) {
    const double c = std::cos(p.theta), s = std::sin(p.theta);
    return {-c * p.x - s * p.y, s * p.x - c * p.y, -p.theta};
  }

  csf::model::MotionCommand command() {
    const Pose2D pose = world_.robot(0).pose;
    Eigen::Vector2d target = path_[next_];
    if ((target - pose.position()).norm() < 0.3) {
      next_ = (next_ + 1) % path_.size();
      target = path_[next_];
    }
    const Eigen::Vector2d d = target - pose.position();
    const double error = normalize_angle(std::atan2(d.y(), d.x()) - pose.theta);
    csf::model::MotionCommand c;
    c.omega = std::clamp(2.0 * error, -1.5, 1.5);
    c.v = std::abs(error) < 0.6 ? 0.6 : 0.1;
    return c;
  }

  csf::sim::World world_;
  csf::sim::SensorSuite suite_;
  MonteCarloLocalizer mcl_;
  std::vector<Eigen::Vector2d> path_;
  std::size_t next_ = 0;
  csf::perception::testing::Noise camera_noise_;
  Pose2D rebase_;
  std::vector<Sample> samples_;
  long injected_ = 0;
  long sightings_ = 0;
};

// A loop through the own half, and one through the opponent half.
const std::vector<Eigen::Vector2d> kOwnLoop{{-3.5, -1.5}, {-1.0, -1.5}, {-1.0, 1.5}, {-3.5, 1.5}};
const std::vector<Eigen::Vector2d> kOpponentLoop{{1.0, 1.0}, {3.5, 1.0}, {3.5, -1.2}, {1.0, -1.2}};

MclConfig own_half_start(const csf::sim::Field& field) {
  MclConfig c;
  c.region = region_of(field.half(csf::sim::End::own));
  c.recovery_region = region_of(field.playing_area());
  return c;
}

void report(const char* what, const SimRun& run, std::optional<double> settled, double from,
            bool mirrored = false) {
  const auto e = run.errors_from(settled.value_or(from), mirrored);
  std::printf(
      "  %s: settled within 10 cm / 5 deg after %.1f s; then mean error %.1f mm / %.2f "
      "deg, max %.1f mm / %.2f deg, localized %d of %d cycles\n",
      what, settled ? *settled - from : -1.0, e.mean_position * 1000, e.mean_heading / kDeg,
      e.max_position * 1000, e.max_heading / kDeg, e.localized, e.count);
}

// ---------------------------------------------------------------------------------------------
// Global localization from an unknown start in the own half (kick-off): the own half contains
// the true pose but not its mirror, so the field's point symmetry cannot fool the filter.

void expect_global_localization(const csf::sim::Field& field, const char* what,
                                std::vector<Pose2D> others = {}) {
  SimRun run(field, {-2.5, -1.5, 0.4}, kOwnLoop, own_half_start(field), 11, std::move(others));
  run.drive(30.0);
  const auto settled = run.settled_since(0.0);
  report(what, run, settled, 0.0);
  ASSERT_TRUE(settled.has_value());
  EXPECT_LT(*settled, 10.0);
  const auto e = run.errors_from(*settled);
  EXPECT_LT(e.mean_position, 0.05);
  EXPECT_LT(e.mean_heading, 2 * kDeg);
  EXPECT_TRUE(run.samples().back().estimate.localized);
  EXPECT_GT(e.localized, e.count * 9 / 10);
}

TEST(Mcl, GlobalLocalizationOnThe2001FieldFromTheOwnHalf) {
  expect_global_localization(csf::sim::Field::rules_2001(), "2001 walls");
}

TEST(Mcl, GlobalLocalizationOnThe2002FieldFromTheOwnHalf) {
  expect_global_localization(csf::sim::Field::rules_2002(), "2002 poles");
}

TEST(Mcl, GlobalLocalizationWithEveryOtherPoleRemovedAndAllOfThemInTheMap) {
  auto field = csf::sim::Field::rules_2002();
  field.remove_every_other_pole();
  ASSERT_EQ(field.poles().size() * 2, field.all_poles().size());
  expect_global_localization(field, "2002, half the poles");
}

TEST(Mcl, GlobalLocalizationWithThreeOtherRobotsInView) {
  // Standing beside the loop, in the laser's view for most of it.
  const std::vector<Pose2D> others{{-2.2, 0.0, 0.0}, {0.5, 1.0, kPi}, {-4.1, 0.0, 0.0}};
  expect_global_localization(csf::sim::Field::rules_2001(), "2001, 3 robots", others);
  expect_global_localization(csf::sim::Field::rules_2002(), "2002, 3 robots", others);
}

// From a uniform start over the whole field the laser alone may settle on the true pose or on
// its point mirror (−x, −y, θ + π), which sees the same scan (see mcl.hpp). With the camera's goal
// sightings it must be the true pose.
void expect_whole_field_localization(const csf::sim::Field& field, const char* what,
                                     std::uint64_t seed) {
  MclConfig config;
  config.region = region_of(field.playing_area());
  config.goals = goals_of(field);
  SimRun run(field, {2.0, 1.0, -2.5}, kOpponentLoop, config, seed);
  run.drive(30.0);
  const auto truth = run.settled_since(0.0), mirrored = run.settled_since(0.0, true);
  report(truth ? what : (std::string(what) + " (MIRROR)").c_str(), run, truth ? truth : mirrored,
         0.0, !truth);
  ASSERT_TRUE(truth.has_value()) << what;
  EXPECT_FALSE(mirrored.has_value()) << what;
  EXPECT_LT(*truth, 15.0) << what;
  EXPECT_GT(run.sightings(), 0) << what;
  EXPECT_TRUE(run.samples().back().estimate.localized) << what;
}

TEST(Mcl, WholeFieldStartWithGoalSightingsSettlesOnTheTruePose) {
  // Without goals seeds 2 and 3 settle on the mirror on all three fields (DISABLED_MirrorSweep).
  for (const std::uint64_t seed : {2u, 3u, 5u}) {
    expect_whole_field_localization(csf::sim::Field::rules_2001(), "2001, whole field", seed);
    expect_whole_field_localization(csf::sim::Field::rules_2002(), "2002, whole field", seed);
    auto half = csf::sim::Field::rules_2002();
    half.remove_every_other_pole();
    expect_whole_field_localization(half, "2002 half the poles, whole field", seed);
  }
}

// Kidnapping: localized in the own half, the robot is carried into the opponent half and drives
// on; the filter is not told. Random particles over the whole field find the new pose — without
// the camera possibly its mirror, which fits the scans as well; with it, the true pose.
struct Recovery {
  std::optional<double> truth, mirrored;  // settled since the kidnapping (s)
};
Recovery run_recovery(const csf::sim::Field& field, const char* what, std::uint64_t seed,
                      bool goals) {
  auto config = own_half_start(field);
  if (goals) config.goals = goals_of(field);
  SimRun run(field, {-2.5, -1.5, 0.4}, kOwnLoop, config, seed);
  run.drive(15.0);
  EXPECT_TRUE(run.settled_since(0.0).has_value()) << what;
  EXPECT_TRUE(close(run.samples().back().estimate.pose, run.samples().back().truth)) << what;
  const double kidnapped_at = run.time();
  const long injected_before = run.injected();
  run.kidnap({2.0, 0.5, 2.0});
  run.drive(45.0);  // drives the own-half loop from there: back through the centre
  const auto truth = run.settled_since(kidnapped_at),
             mirrored = run.settled_since(kidnapped_at, true);
  report(truth ? what : (std::string(what) + " (MIRROR)").c_str(), run, truth ? truth : mirrored,
         kidnapped_at, !truth);
  EXPECT_TRUE(truth || mirrored) << what;
  if (truth || mirrored) {
    EXPECT_LT((truth ? *truth : *mirrored) - kidnapped_at, 20.0) << what;
  }
  EXPECT_TRUE(run.samples().back().estimate.localized) << what;
  // It noticed: random particles were injected after the kidnapping (none while tracking).
  EXPECT_EQ(injected_before, 0) << what;
  EXPECT_GT(run.injected(), 0) << what;
  const auto since = [&](std::optional<double> t) {
    return t ? std::optional<double>(*t - kidnapped_at) : std::nullopt;
  };
  return {since(truth), since(mirrored)};
}

TEST(Mcl, RecoversTheTruePoseAfterTheRobotIsDisplacedWithGoalSightings) {
  // Without goals seeds 3 and 5 pick the mirror on the 2001 field, 3 and 7 on the 2002 one.
  for (const std::uint64_t seed : {3u, 5u, 7u}) {
    EXPECT_TRUE(run_recovery(csf::sim::Field::rules_2001(), "2001 kidnapped, goals", seed, true)
                    .truth.has_value());
    EXPECT_TRUE(run_recovery(csf::sim::Field::rules_2002(), "2002 kidnapped, goals", seed, true)
                    .truth.has_value());
  }
}

// Without the camera the laser cannot tell the ends apart: with seed 3 (the same run as above,
// minus the goal sightings) the filter recovers onto the mirror, on both fields. This documents
// that the mirror happens; should a change to the filter make this seed pick the true pose, pick
// a seed that shows the mirror rather than drop the test.
TEST(Mcl, WithoutGoalSightingsRecoveryAfterDisplacementCanSettleOnTheMirror) {
  const auto a = run_recovery(csf::sim::Field::rules_2001(), "2001 kidnapped", 3, false);
  EXPECT_TRUE(a.mirrored.has_value());
  EXPECT_FALSE(a.truth.has_value());
  const auto b = run_recovery(csf::sim::Field::rules_2002(), "2002 kidnapped", 3, false);
  EXPECT_TRUE(b.mirrored.has_value());
  EXPECT_FALSE(b.truth.has_value());
}

// How often the mirror wins, with and without the camera, over seeds 1–10 (run by hand with
// --gtest_also_run_disabled_tests; the numbers are in docs/perception_mcl.md).
TEST(Mcl, DISABLED_MirrorSweep) {
  auto half = csf::sim::Field::rules_2002();
  half.remove_every_other_pole();
  const std::vector<std::pair<const char*, csf::sim::Field>> fields{
      {"2001", csf::sim::Field::rules_2001()},
      {"2002", csf::sim::Field::rules_2002()},
      {"2002 half", half}};
  for (const bool goals : {false, true}) {
    for (const auto& [name, field] : fields) {
      int truth = 0, mirror_count = 0, worst_settle_tenths = 0;
      long flips = 0;
      for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        MclConfig config;
        config.region = region_of(field.playing_area());
        if (goals) config.goals = goals_of(field);
        SimRun run(field, {2.0, 1.0, -2.5}, kOpponentLoop, config, seed);
        run.drive(30.0);
        const auto t = run.settled_since(0.0);
        truth += t.has_value();
        mirror_count += run.settled_since(0.0, true).has_value();
        if (t) worst_settle_tenths = std::max(worst_settle_tenths, static_cast<int>(*t * 10));
        flips += run.mcl().mirror_flips();
        std::printf("    seed %d: %s after %.1f s\n", static_cast<int>(seed),
                    t                              ? "truth"
                    : run.settled_since(0.0, true) ? "MIRROR"
                                                   : "neither",
                    t ? *t : run.settled_since(0.0, true).value_or(-1.0));
      }
      std::printf(
          "  whole field %s, goals %d: truth %d, mirror %d of 10, slowest %.1f s, %ld flips\n",
          name, goals, truth, mirror_count, worst_settle_tenths / 10.0, flips);
    }
    for (const auto& [name, field] : fields) {
      int truth = 0, mirror_count = 0;
      for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        const auto r = run_recovery(field, name, seed, goals);
        truth += r.truth.has_value();
        mirror_count += r.mirrored.has_value();
      }
      std::printf("  kidnapped %s, goals %d: truth %d, mirror %d of 10\n", name, goals, truth,
                  mirror_count);
    }
  }
}

// Same seed, same estimates, bit for bit; another seed, other particles.
TEST(Mcl, SameSeedGivesIdenticalEstimates) {
  const auto field = csf::sim::Field::rules_2002();
  SimRun a(field, {-2.5, -1.5, 0.4}, kOwnLoop, own_half_start(field), 21);
  SimRun b(field, {-2.5, -1.5, 0.4}, kOwnLoop, own_half_start(field), 21);
  SimRun c(field, {-2.5, -1.5, 0.4}, kOwnLoop, own_half_start(field), 22);
  for (SimRun* r : {&a, &b, &c}) r->drive(3.0);
  ASSERT_EQ(a.samples().size(), 30u);
  ASSERT_EQ(a.samples().size(), b.samples().size());
  for (std::size_t i = 0; i < a.samples().size(); ++i) {
    const auto &x = a.samples()[i].estimate, &y = b.samples()[i].estimate;
    EXPECT_EQ(x.pose.x, y.pose.x) << i;
    EXPECT_EQ(x.pose.y, y.pose.y) << i;
    EXPECT_EQ(x.pose.theta, y.pose.theta) << i;
    EXPECT_EQ(x.covariance, y.covariance) << i;
    EXPECT_EQ(x.quality, y.quality) << i;
  }
  ASSERT_EQ(a.mcl().particles().size(), b.mcl().particles().size());
  for (std::size_t i = 0; i < a.mcl().particles().size(); ++i) {
    EXPECT_EQ(a.mcl().particles()[i].pose.x, b.mcl().particles()[i].pose.x);
  }
  EXPECT_NE(a.mcl().particles()[0].pose.x, c.mcl().particles()[0].pose.x);
}

// ---------------------------------------------------------------------------------------------
// The pieces on their own.

// A map of one segment (0,0)–(1,0) and one circle of radius 0.5 at (3,0).
std::shared_ptr<const LikelihoodField> small_map(LikelihoodFieldConfig config = {}) {
  return std::make_shared<const LikelihoodField>(
      std::vector<StaticSegment>{{{0.0, 0.0}, {1.0, 0.0}}},
      std::vector<StaticCircle>{{{3.0, 0.0}, 0.5}}, config);
}

TEST(LikelihoodField, DistancesAreExactOnHandComputedPoints) {
  const auto map = small_map();
  const double res = map->config().resolution;
  // Grid nodes hold exact distances (float storage: 1e-6).
  const Eigen::Vector2d o = map->origin();
  for (int i = 0; i < map->columns(); i += 37) {
    for (int j = 0; j < map->rows(); j += 23) {
      const Eigen::Vector2d p = o + res * Eigen::Vector2d(i, j);
      EXPECT_NEAR(map->distance(p), map->exact_distance(p), 1e-6) << p.transpose();
    }
  }
  // Hand-computed points, off the nodes. Beside the segment the distance is linear in y, so
  // bilinear interpolation is exact there; near the end and the circle it is within
  // resolution² / (8 r) of the truth.
  EXPECT_NEAR(map->distance({0.5, 0.3}), 0.3, 1e-6);         // above the segment
  EXPECT_NEAR(map->distance({0.513, -0.217}), 0.217, 1e-6);  // below it
  EXPECT_NEAR(map->distance({-0.3, 0.4}), 0.5, 1e-3);        // beyond its end: to (0, 0)
  EXPECT_NEAR(map->distance({3.0, 1.2}), 0.7, 1e-3);         // above the circle
  EXPECT_NEAR(map->distance({3.0, 0.2}), 0.3, 1e-3);         // inside it: to its surface
  EXPECT_NEAR(map->distance({3.5, 0.0}), 0.0, 1e-3);         // on it
  EXPECT_NEAR(map->distance({2.0, 0.0}), 0.5, 1e-3);         // between both: circle 0.5, segment 1
  EXPECT_NEAR(map->exact_distance({2.0, 0.0}), 0.5, 1e-12);
  // Clamped at max_distance, inside and outside the grid.
  EXPECT_DOUBLE_EQ(map->distance({0.5, 1.5}), 1.0);
  EXPECT_DOUBLE_EQ(map->distance({50.0, -20.0}), 1.0);
  EXPECT_DOUBLE_EQ(map->distance({std::nan(""), 0.0}), 1.0);
  // The grid covers the obstacles with a margin of max_distance.
  EXPECT_NEAR(o.x(), -1.0, 1e-12);
  EXPECT_NEAR(o.y(), -1.5, 1e-12);
}

TEST(LikelihoodField, BeamLikelihoodIsAGaussianOnTheDistanceMixedWithAUniform) {
  LikelihoodFieldConfig config;
  config.sigma_hit = 0.1;
  config.z_hit = 0.8;
  config.z_rand = 0.2;
  config.max_range = 8.0;
  const auto map = small_map(config);
  const double peak = 0.8 / (std::sqrt(2 * kPi) * 0.1), floor = 0.2 / 8.0;
  EXPECT_NEAR(map->beam_likelihood({0.5, 0.0}), peak + floor, 1e-9);
  EXPECT_NEAR(map->beam_likelihood({0.5, 0.1}), peak * std::exp(-0.5) + floor, 1e-6);
  EXPECT_NEAR(map->beam_likelihood({0.5, 0.2}), peak * std::exp(-2.0) + floor, 1e-6);
  EXPECT_NEAR(map->beam_likelihood({0.5, 5.0}), peak * std::exp(-50.0) + floor, 1e-9);
  // The filter's tables agree with the formula (between entries and beyond max_distance).
  for (double d : {0.0, 0.01234, 0.1, 0.25321, 0.6, 0.99999, 1.0, 3.0}) {
    const double exact = map->likelihood_of_distance(std::min(d, 1.0));
    EXPECT_NEAR(map->tabled_likelihood_of_distance(d), exact, 1e-4 * exact) << d;
    EXPECT_NEAR(map->log_likelihood_of_distance(d), std::log(exact), 1e-4) << d;
  }
}

TEST(LikelihoodField, BadConfigsAndObstaclesThrowNamingTheKey) {
  const auto message = [](LikelihoodFieldConfig c,
                          std::vector<StaticCircle> circles = {{{0, 0}, 1}}) -> std::string {
    try {
      LikelihoodField f({}, std::move(circles), c);
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
      return e.what();
    }
    return "no error";
  };
  LikelihoodFieldConfig c;
  c.resolution = 0.0;
  EXPECT_THAT(message(c), HasSubstr("likelihood_field.resolution = 0"));
  c = {};
  c.sigma_hit = -0.1;
  EXPECT_THAT(message(c), HasSubstr("likelihood_field.sigma_hit = -0.1"));
  c = {};
  c.max_distance = 0.01;
  EXPECT_THAT(message(c), HasSubstr("likelihood_field.max_distance = 0.01"));
  c = {};
  c.z_hit = 0.0;
  c.z_rand = 0.0;
  EXPECT_THAT(message(c), HasSubstr("likelihood_field.z_rand = 0"));
  c = {};
  c.max_range = std::nan("");
  EXPECT_THAT(message(c), HasSubstr("likelihood_field.max_range = nan"));
  c = {};
  c.resolution = 1e-4;
  EXPECT_THAT(message(c), HasSubstr("at most 50 million"));
  EXPECT_THAT(message({}, {}), HasSubstr("no obstacles"));
  EXPECT_THAT(message({}, {{{0, 0}, -1.0}}), HasSubstr("circle 0 has radius -1"));
}

TEST(Mcl, BadConfigsThrowNamingTheKey) {
  const auto map = small_map();
  const auto message = [&](const MclConfig& c) -> std::string {
    try {
      MonteCarloLocalizer mcl(map, c, 1);
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
      return e.what();
    }
    return "no error";
  };
  const auto with = [](auto change) {
    MclConfig c;
    change(c);
    return c;
  };
  EXPECT_THAT(message(with([](MclConfig& c) { c.particles = 5; })), HasSubstr("mcl.particles = 5"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.global_particles = 100; })),
              HasSubstr("mcl.global_particles = 100 must be in [mcl.particles = 500"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.beams = 0; })), HasSubstr("mcl.beams = 0"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.alpha_rot_per_rot = -1; })),
              HasSubstr("mcl.alpha_rot_per_rot = -1"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.min_trans_sigma = std::nan(""); })),
              HasSubstr("mcl.min_trans_sigma = nan"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.resample_threshold = 1.5; })),
              HasSubstr("mcl.resample_threshold = 1.5"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.alpha_fast = 0.001; })),
              HasSubstr("mcl.alpha_fast = 0.001 must be in (mcl.alpha_slow = 0.01, 1]"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.injection_ratio = 0; })),
              HasSubstr("mcl.injection_ratio = 0"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.max_random_share = 2; })),
              HasSubstr("mcl.max_random_share = 2"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.region.x_max = -10; })),
              HasSubstr("mcl.region.x_max = -10"));
  EXPECT_THAT(message(with([](MclConfig& c) {
                c.recovery_region = MclRegion{0, 1, 1, 1};
              })),
              HasSubstr("mcl.recovery_region.y_max = 1"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.cluster_angle = 4; })),
              HasSubstr("mcl.cluster_angle = 4"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.localized_weight = 0; })),
              HasSubstr("mcl.localized_weight = 0"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.localized_sigma_xy = 0; })),
              HasSubstr("mcl.localized_sigma_xy = 0"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.goal_sigma = 0; })),
              HasSubstr("mcl.goal_sigma = 0"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.goal_outlier = 1; })),
              HasSubstr("mcl.goal_outlier = 1 must be in [0, 1)"));
  EXPECT_THAT(message(with([](MclConfig& c) {
                c.goals = MclGoals{{1, 0}, {1, 0}};
              })),
              HasSubstr("mcl.goals.blue.x = 1 must be finite, and the goals apart"));
  EXPECT_THAT(message(with([](MclConfig& c) { c.goal_flip_evidence = -1; })),
              HasSubstr("mcl.goal_flip_evidence = -1"));
  EXPECT_EQ(message(with([](MclConfig& c) { c.goals = MclGoals{}; })), "no error");
  EXPECT_EQ(message(MclConfig{}), "no error");
  EXPECT_THROW(MonteCarloLocalizer(nullptr, {}, 1), csf::Error);
  MonteCarloLocalizer mcl(map, {}, 1);
  EXPECT_THROW(mcl.set_particles({}), csf::Error);
  EXPECT_THROW(mcl.set_particles({{{0, 0, 0}, -1.0}}), csf::Error);
  EXPECT_THROW(mcl.reset_at({}, -1.0, 0.1), csf::Error);
}

// The odometry motion model: the cloud moves by the odometry's motion in each particle's frame,
// spread by σ = a_tt·d + a_tr·|Δθ| + σ_min (and likewise for the heading).
TEST(Mcl, MotionUpdateMovesTheCloudByTheOdometryWithProportionalNoise) {
  MclConfig config;
  config.particles = 4000;
  config.global_particles = 4000;
  MonteCarloLocalizer mcl(small_map(), config, 5);
  mcl.reset_at({1.0, 2.0, kPi / 2}, 0.0, 0.0);
  csf::model::Odometry odometry;
  odometry.pose = {10.0, -3.0, 0.0};  // the odometry frame is its own
  mcl.predict(odometry);              // first reading: no motion
  odometry.pose = {11.0, -3.0, 0.2};  // 1 m forward, turning 0.2 rad
  mcl.predict(odometry);
  double mx = 0, my = 0, mt = 0;
  for (const auto& p : mcl.particles()) {
    mx += p.pose.x;
    my += p.pose.y;
    mt += p.pose.theta;
  }
  const double n = static_cast<double>(mcl.particles().size());
  mx /= n, my /= n, mt /= n;
  double vx = 0, vt = 0;
  for (const auto& p : mcl.particles()) {
    vx += (p.pose.x - mx) * (p.pose.x - mx);
    vt += (p.pose.theta - mt) * (p.pose.theta - mt);
  }
  const double sigma_t = config.alpha_trans_per_trans * 1.0 + config.alpha_trans_per_rot * 0.2 +
                         config.min_trans_sigma;
  const double sigma_r =
      config.alpha_rot_per_rot * 0.2 + config.alpha_rot_per_trans * 1.0 + config.min_rot_sigma;
  // Heading π/2: forward is +y, the robot's left (its sideways noise) is −x.
  EXPECT_NEAR(mx, 1.0, 4 * sigma_t / std::sqrt(n));
  EXPECT_NEAR(my, 3.0, 4 * sigma_t / std::sqrt(n));
  EXPECT_NEAR(mt, kPi / 2 + 0.2, 4 * sigma_r / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(vx / n), sigma_t, 0.1 * sigma_t);
  EXPECT_NEAR(std::sqrt(vt / n), sigma_r, 0.1 * sigma_r);
}

// The estimate is the best cluster's mean, not the mean of a bimodal cloud; a cloud split 60/40
// between a pose and its mirror is not localized.
TEST(Mcl, EstimateIsTheHeaviestClusterNotTheMeanOfTheCloud) {
  MonteCarloLocalizer mcl(small_map(), {}, 9);
  std::vector<Particle> cloud;
  const Pose2D a{-2.0, 1.0, 0.3};
  for (int i = 0; i < 300; ++i) {
    const double d = (i % 10 - 4.5) * 0.01;  // ±4.5 cm, ±0.9°
    cloud.push_back({{a.x + d, a.y - d, a.theta + 0.2 * d}, 1.0});
  }
  for (int i = 0; i < 200; ++i) cloud.push_back({mirror(a), 1.0});
  mcl.set_particles(cloud);
  auto e = mcl.estimate();
  EXPECT_NEAR(e.pose.x, a.x, 1e-9);
  EXPECT_NEAR(e.pose.y, a.y, 1e-9);
  EXPECT_NEAR(e.pose.theta, a.theta, 1e-9);
  EXPECT_FALSE(e.localized);  // the cluster holds 0.6 of the weight
  // The spread of ±4.5 cm in 1 cm steps, plus the 1e-8 floor.
  EXPECT_NEAR(e.covariance(0, 0), 8.25e-4 + 1e-8, 1e-12);
  // The mirror made heavier by weight, not by count: it wins.
  for (std::size_t i = 300; i < cloud.size(); ++i) cloud[i].weight = 9.0;
  mcl.set_particles(cloud);
  e = mcl.estimate();
  EXPECT_NEAR(e.pose.x, -a.x, 1e-9);
  EXPECT_NEAR(std::abs(normalize_angle(e.pose.theta - mirror(a).theta)), 0.0, 1e-9);
  EXPECT_TRUE(e.localized);  // 1800 of 2100: 0.86, one pose
  // Effective sample size (Σw)² / Σw² over the count.
  EXPECT_NEAR(e.quality, 2100.0 * 2100.0 / (300.0 + 200.0 * 81.0) / 500.0, 1e-9);
}

// ---------------------------------------------------------------------------------------------
// The goal update on its own.

// The sighting likelihood is (1 − outlier)·N(wrap(β − β̂); 0, σ_β² + goal_sigma²) + outlier/2π:
// two particles, hand-computed ratio.
TEST(Mcl, GoalSightingWeighsByTheWrappedBearingMixture) {
  MclConfig config;
  config.goals = MclGoals{};  // yellow (−4.5, 0), blue (4.5, 0)
  MonteCarloLocalizer mcl(small_map(), config, 1);
  // All at the centre spot: facing blue (β̂ = 0), turned by 0.3 rad (β̂ = −0.3), facing yellow
  // (β̂ = π); the sighting: blue at β = 0.1, σ_β² = 0.01.
  mcl.set_particles({{{0.0, 0.0, 0.0}, 1.0}, {{0.0, 0.0, 0.3}, 1.0}, {{0.0, 0.0, kPi}, 1.0}});
  GoalPercept percept;
  percept.goals.push_back({csf::model::GoalColour::blue, 0.1, 0.01});
  mcl.correct_goals(percept);
  const double var = 0.01 + 0.1 * 0.1;
  const auto p = [&](double d) {
    return 0.95 * std::exp(-0.5 * d * d / var) / std::sqrt(2 * kPi * var) + 0.05 / (2 * kPi);
  };
  const double p0 = p(0.1), p1 = p(0.4), p2 = p(normalize_angle(0.1 + kPi));
  const double sum = p0 + p1 + p2;
  ASSERT_EQ(mcl.particles().size(), 3u);  // not the tracking count: never resampled
  EXPECT_NEAR(mcl.particles()[0].weight, p0 / sum, 1e-12);
  EXPECT_NEAR(mcl.particles()[1].weight, p1 / sum, 1e-12);
  EXPECT_NEAR(mcl.particles()[2].weight, p2 / sum, 1e-12);
  // The bearing wraps: yellow behind at β = −π + 0.05 is 0.1 from β̂ = π − 0.05 (heading 0.05)
  // and 0.05 from β̂ = π (heading 0); σ_β² = 0, so σ² = goal_sigma².
  mcl.set_particles({{{0.0, 0.0, 0.05}, 1.0}, {{0.0, 0.0, 0.0}, 1.0}});
  percept.goals = {{csf::model::GoalColour::yellow, -kPi + 0.05, 0.0}};
  mcl.correct_goals(percept);
  const double q = [&] {
    const double v = 0.01;
    const auto f = [&](double d) {
      return 0.95 * std::exp(-0.5 * d * d / v) / std::sqrt(2 * kPi * v) + 0.05 / (2 * kPi);
    };
    return f(0.1) / (f(0.1) + f(0.05));
  }();
  EXPECT_NEAR(mcl.particles()[0].weight, q, 1e-12);
  // Without goals in the config, or without sightings, nothing changes.
  MonteCarloLocalizer plain(small_map(), {}, 1);
  plain.set_particles({{{0.0, 0.0, 0.0}, 1.0}, {{0.0, 0.0, kPi}, 3.0}});
  plain.correct_goals(percept);
  EXPECT_DOUBLE_EQ(plain.particles()[0].weight, 0.25);
  mcl.set_particles({{{0.0, 0.0, 0.0}, 1.0}, {{0.0, 0.0, kPi}, 3.0}});
  mcl.correct_goals(GoalPercept{});
  EXPECT_DOUBLE_EQ(mcl.particles()[0].weight, 0.25);
  // A sighting that is not a number is skipped.
  mcl.correct_goals({{}, {{csf::model::GoalColour::blue, std::nan(""), 0.0}}});
  EXPECT_DOUBLE_EQ(mcl.particles()[0].weight, 0.25);
}

// A cloud split 50/50 between the true pose and its mirror: the laser cannot choose, a few goal
// sightings from the true pose do.
TEST(Mcl, GoalSightingsCollapseACloudSplitBetweenThePoseAndItsMirror) {
  MclConfig config;
  config.goals = MclGoals{};
  MonteCarloLocalizer mcl(small_map(), config, 3);
  const Pose2D truth{2.0, 1.0, 0.2};  // the blue goal (4.5, 0) at −0.58 rad: in view
  csf::perception::testing::Noise noise(17);
  std::vector<Particle> cloud;
  for (const Pose2D& centre : {truth, mirror(truth)}) {
    for (int i = 0; i < 250; ++i) {
      cloud.push_back({{centre.x + 0.03 * noise.gaussian(), centre.y + 0.03 * noise.gaussian(),
                        normalize_angle(centre.theta + 0.02 * noise.gaussian())},
                       1.0});
    }
  }
  mcl.set_particles(cloud);
  EXPECT_FALSE(mcl.estimate().localized);  // 0.5 each
  const auto share_near_truth = [&] {
    double w = 0.0;
    for (const auto& p : mcl.particles()) w += close(p.pose, truth, 0.3, 0.3) ? p.weight : 0.0;
    return w;
  };
  std::vector<double> shares;
  for (int i = 0; i < 3; ++i) {
    const auto percept = camera(truth, *config.goals, noise);
    ASSERT_EQ(percept.goals.size(), 1u);
    mcl.correct_goals(percept);
    shares.push_back(share_near_truth());
    std::printf("  after sighting %d: %.6f of the weight at the true pose, %zu particles\n", i + 1,
                shares.back(), mcl.particles().size());
  }
  EXPECT_GT(shares[0], 0.99);  // one sighting already: the mirror loses a factor of hundreds
  EXPECT_GT(shares[2], 0.999999);
  EXPECT_EQ(mcl.resamplings(), 1);   // the effective sample size halved at the first sighting
  EXPECT_EQ(mcl.mirror_flips(), 0);  // half the cloud as is, half mirrored: no evidence either way
  const auto e = mcl.estimate();
  EXPECT_TRUE(close(e.pose, truth, 0.02, 0.01));
  EXPECT_TRUE(e.localized);
  // After the resampling no particle is left at the mirror.
  for (const auto& p : mcl.particles()) EXPECT_TRUE(close(p.pose, truth, 0.3, 0.3));
}

// A cloud that has converged on the mirror (no particle near the true pose, so reweighting
// cannot help) is mirrored as a whole after two sightings from the true pose.
TEST(Mcl, GoalSightingsMirrorACloudThatConvergedOnTheMirror) {
  MclConfig config;
  config.goals = MclGoals{};
  MonteCarloLocalizer mcl(small_map(), config, 6);
  const Pose2D truth{2.0, 1.0, 0.2};
  mcl.reset_at(mirror(truth), 0.03, 0.02);
  csf::perception::testing::Noise noise(8);
  mcl.correct_goals(camera(truth, *config.goals, noise));
  EXPECT_EQ(mcl.mirror_flips(), 0);
  EXPECT_TRUE(close(mcl.estimate().pose, mirror(truth), 0.02, 0.01));
  mcl.correct_goals(camera(truth, *config.goals, noise));
  EXPECT_EQ(mcl.mirror_flips(), 1);
  EXPECT_EQ(mcl.mirror_evidence(), 0.0);
  const auto e = mcl.estimate();
  EXPECT_TRUE(close(e.pose, truth, 0.02, 0.01));
  EXPECT_TRUE(e.localized);
  for (const auto& p : mcl.particles()) EXPECT_TRUE(close(p.pose, truth, 0.3, 0.3));
  // Further sightings from the true pose keep it there.
  for (int i = 0; i < 5; ++i) mcl.correct_goals(camera(truth, *config.goals, noise));
  EXPECT_EQ(mcl.mirror_flips(), 1);
  EXPECT_TRUE(close(mcl.estimate().pose, truth, 0.02, 0.01));
}

// One wrong blob (the other colour where the blue goal is, or a bearing nothing explains) does not
// destroy a converged cloud: the uniform term bounds its effect on every particle alike.
TEST(Mcl, AWrongColourSightingDoesNotDestroyAConvergedCloud) {
  MclConfig config;
  config.goals = MclGoals{};
  MonteCarloLocalizer mcl(small_map(), config, 4);
  const Pose2D truth{2.0, 1.0, 0.2};
  mcl.reset_at(truth, 0.03, 0.02);
  const auto before = mcl.particles();
  GoalPercept wrong;
  const Eigen::Vector2d d = config.goals->blue - truth.position();
  wrong.goals.push_back({csf::model::GoalColour::yellow,
                         normalize_angle(std::atan2(d.y(), d.x()) - truth.theta),
                         kCameraSigma * kCameraSigma});
  mcl.correct_goals(wrong);
  EXPECT_EQ(mcl.resamplings(), 0);
  // It is evidence for the mirror (from there the yellow goal is where blue is seen from here),
  // but one sighting's worth, log(peak / floor) ≈ 6.2, below the flip threshold.
  EXPECT_GT(mcl.mirror_evidence(), 5.0);
  EXPECT_LT(mcl.mirror_evidence(), config.goal_flip_evidence);
  EXPECT_EQ(mcl.mirror_flips(), 0);
  EXPECT_GT(mcl.effective_sample_size(), 0.99 * static_cast<double>(before.size()));
  auto e = mcl.estimate();
  EXPECT_TRUE(close(e.pose, truth, 0.02, 0.01));
  EXPECT_TRUE(e.localized);
  // The same with the goal_outlier term switched off: the evidence for the mirror is no longer
  // bounded (about e^330 for this blob), and one wrong blob mirrors the whole cloud.
  config.goal_outlier = 0.0;
  MonteCarloLocalizer strict(small_map(), config, 4);
  strict.reset_at(truth, 0.03, 0.02);
  strict.correct_goals(wrong);
  std::printf(
      "  wrong colour: effective sample size %.1f of %zu, mirror evidence %.2f; without "
      "the outlier term %lld flip(s)\n",
      mcl.effective_sample_size(), before.size(), mcl.mirror_evidence(),
      static_cast<long long>(strict.mirror_flips()));
  EXPECT_EQ(strict.mirror_flips(), 1);
  EXPECT_TRUE(close(strict.estimate().pose, mirror(truth), 0.02, 0.01));
  // Afterwards a right sighting is used as usual.
  csf::perception::testing::Noise noise(5);
  mcl.correct_goals(camera(truth, *config.goals, noise));
  EXPECT_LT(mcl.mirror_evidence(), 1.0);  // the right sighting took the evidence back
  EXPECT_EQ(mcl.mirror_flips(), 0);
  e = mcl.estimate();
  EXPECT_TRUE(close(e.pose, truth, 0.02, 0.01));
  EXPECT_TRUE(e.localized);
}

}  // namespace
