#pragma once
// Scripted goalkeeper situations: the plugin loaded by path, a keeper world with a ball that
// has a velocity and opponents with headings, and a closed loop that runs one goalkeeper skill
// through the test kit, moves the keeper by its commands (a differential drive) and records what
// the tests assert on: where it went, how far it strayed from its line and its heading, and
// whether every command kept the limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <csf/goalkeeper/keeper_geometry.hpp>
#include <csf/model/motion.hpp>
#include <csf/skills/test/scripted_world.hpp>
#include <csf/testing/harness.hpp>

namespace csf::goalkeeper::test {

using model::MotionCommand;
using model::Pose2D;
using model::WorldModel;
using testing::ComponentHarness;
using testing::ParameterList;

constexpr double kPeriod = 0.1;                   // s, the harness's default cycle
constexpr double kLineDistance = 0.4;             // m, the skills' default line_distance
constexpr double kHalfPi = std::numbers::pi / 2;  // the line heading is −π/2
constexpr std::uint8_t kKeeperNumber = 1;

inline const testing::PluginUnderTest& plugin() {
  static const testing::PluginUnderTest p(CSF_GOALKEEPER_PLUGIN);
  return p;
}

/// The 2001 field's own goal with the default keeper line (x = −4.1).
inline const KeeperGeometry& goal() {
  static const KeeperGeometry g = keeper_geometry(sim::Field::rules_2001(), kLineDistance);
  return g;
}

/// A keeper pose on its line, facing along it with the sensors towards the field.
inline Pose2D on_line(double y) {
  return {goal().line_x, y, -kHalfPi};
}

struct Ball {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();

  /// Rolls straight for dt seconds, slowing at `deceleration` (the simulator's ball model).
  void roll(double dt, double deceleration = 0.4) {
    const double speed = velocity.norm();
    if (speed == 0.0) return;
    const double t = std::min(dt, speed / deceleration);
    position += velocity / speed * (speed - 0.5 * deceleration * t) * t;
    velocity *= std::max(0.0, speed - deceleration * t) / speed;
  }
};

/// An opponent: its pose (θ its heading).
using Opponent = Pose2D;

/// The heading uncertainty of a ball track that has followed the ball for a while (rad).
constexpr double kBallHeadingSigma = 0.02;

/// The keeper's world: itself at `keeper`, optionally the ball (with its velocity in the track's
/// θ and v) and opponents.
inline WorldModel keeper_world(const Pose2D& keeper, const std::optional<Ball>& ball,
                               const std::vector<Opponent>& opponents = {}) {
  WorldModel w = skills::test::world_of(keeper, kKeeperNumber, {}, opponents);
  if (ball) {
    model::TrackedObject t = skills::test::track({ball->position.x(), ball->position.y(), 0.0},
                                                 model::ObjectIdentity::ball);
    t.state(2) = std::atan2(ball->velocity.y(), ball->velocity.x());
    t.state(3) = ball->velocity.norm();
    t.covariance(2, 2) = kBallHeadingSigma * kBallHeadingSigma;
    w.ball = model::BallEstimate{t};
  }
  return w;
}

/// What a closed-loop run recorded.
struct Outcome {
  Pose2D pose;                        // at the end
  std::vector<Pose2D> trace;          // after every cycle
  double widest_off_line = 0.0;       // m, the largest |x − line_x| after the first turn
  double widest_y = 0.0;              // m, the largest |y|
  double widest_heading_error = 0.0;  // rad, the largest |θ − line heading| after the first turn
  bool limits_kept = true;            // every command within speed and acceleration limits
  int cycles = 0;
};

struct Limits {
  double max_speed = 1.0, max_acceleration = 1.5, max_omega = 3.0, max_angular_acceleration = 6.0;
};

/// Something that moves the keeper besides its own commands (slip, bumps): called after every
/// cycle's motion with the cycle number.
using Disturbance = std::function<void(int, Pose2D&)>;

/// Runs `skill` for `cycles` cycles from `start`; before each cycle `world_at(k, pose)` gives the
/// world the keeper believes in. The off-line and heading figures count from the first cycle
/// in which the keeper is within 0.05 rad of the line heading (the kick-off turn excluded).
inline Outcome run(const std::string& skill, Pose2D start,
                   const std::function<WorldModel(int, const Pose2D&)>& world_at, int cycles,
                   const ParameterList& parameters = {}, const Limits& limits = {},
                   const Disturbance& disturb = {}) {
  ComponentHarness h(plugin().registry(), skill, parameters);
  Outcome r;
  r.pose = start;
  MotionCommand last;
  bool aligned = false;
  for (int k = 0; k < cycles; ++k) {
    h.put(world_at(k, r.pose));
    h.tick();
    const MotionCommand c = h.get<MotionCommand>();
    constexpr double eps = 1e-9;
    if (std::abs(c.v) > limits.max_speed + eps || std::abs(c.omega) > limits.max_omega + eps ||
        std::abs(c.v - last.v) > limits.max_acceleration * kPeriod + eps ||
        std::abs(c.omega - last.omega) > limits.max_angular_acceleration * kPeriod + eps ||
        c.vy != 0.0) {
      r.limits_kept = false;
    }
    last = c;
    r.pose = skills::test::drive(r.pose, c, kPeriod);
    if (disturb) disturb(k, r.pose);
    r.trace.push_back(r.pose);
    const double heading_error = std::abs(model::normalize_angle(r.pose.theta + kHalfPi));
    aligned = aligned || heading_error < 0.05;
    if (aligned) {
      r.widest_off_line = std::max(r.widest_off_line, std::abs(r.pose.x - goal().line_x));
      r.widest_heading_error = std::max(r.widest_heading_error, heading_error);
    }
    r.widest_y = std::max(r.widest_y, std::abs(r.pose.y));
    ++r.cycles;
  }
  return r;
}

/// A world that does not change but for the keeper's own pose.
inline std::function<WorldModel(int, const Pose2D&)> still(std::optional<Ball> ball,
                                                           std::vector<Opponent> opponents = {}) {
  return [ball, opponents](int, const Pose2D& keeper) {
    return keeper_world(keeper, ball, opponents);
  };
}

}  // namespace csf::goalkeeper::test
