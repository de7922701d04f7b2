#pragma once
// Shared by the Monte-Carlo localization tests (mcl_*_test.cpp): the maps, the simulated camera,
// and SimRun — robot 0 driving a loop in the simulator while the filter sees its odometry, laser
// and (optionally) goal sightings at 10 Hz.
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
#include <csf/localization/field_maps.hpp>
#include <csf/sim/field.hpp>
#include <csf/sim/field_outline.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

#include "perception/perception_test_util.hpp"

namespace mcl_test {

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
// The map, as the MonteCarloLocalization plugin builds it (csf/localization/field_maps.hpp): the
// wall faces a robot can see, every pole the rules place, the reachable space and the wall
// blocks.
inline std::shared_ptr<const LikelihoodField> map_of(const csf::sim::Field& field) {
  return csf::localization::likelihood_map(field);
}

inline MclRegion region_of(const csf::sim::Rect& r) {
  return {r.x_min, r.y_min, r.x_max, r.y_max};
}

inline Pose2D mirror(const Pose2D& p) {
  return {-p.x, -p.y, normalize_angle(p.theta + kPi)};
}

inline double position_error(const Pose2D& a, const Pose2D& b) {
  return (a.position() - b.position()).norm();
}
inline double heading_error(const Pose2D& a, const Pose2D& b) {
  return std::abs(normalize_angle(a.theta - b.theta));
}
// The goal centres of `field` for the filter's config.
inline MclGoals goals_of(const csf::sim::Field& field) {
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
inline GoalPercept camera(const Pose2D& pose, const MclGoals& goals,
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

inline bool close(const Pose2D& estimate, const Pose2D& truth, double metres = 0.10,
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
  // Starts the filter around a known pose instead of globally.
  void start_at(const Pose2D& pose) { mcl_.reset_at(pose, 0.05, 0.05); }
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

inline MclConfig own_half_start(const csf::sim::Field& field) {
  MclConfig c;
  c.region = region_of(field.half(csf::sim::End::own));
  c.recovery_region = region_of(field.playing_area());
  return c;
}

inline void report(const char* what, const SimRun& run, std::optional<double> settled, double from,
                   bool mirrored = false) {
  const auto e = run.errors_from(settled.value_or(from), mirrored);
  std::printf(
      "  %s: settled within 10 cm / 5 deg after %.1f s; then mean error %.1f mm / %.2f "
      "deg, max %.1f mm / %.2f deg, localized %d of %d cycles\n",
      what, settled ? *settled - from : -1.0, e.mean_position * 1000, e.mean_heading / kDeg,
      e.max_position * 1000, e.max_heading / kDeg, e.localized, e.count);
}

// A map of one segment (0,0)–(1,0) and one circle of radius 0.5 at (3,0).
inline std::shared_ptr<const LikelihoodField> small_map(LikelihoodFieldConfig config = {}) {
  return std::make_shared<const LikelihoodField>(
      std::vector<StaticSegment>{{{0.0, 0.0}, {1.0, 0.0}}},
      std::vector<StaticCircle>{{{3.0, 0.0}, 0.5}}, config);
}

}  // namespace mcl_test
