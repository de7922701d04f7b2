#pragma once
// Scripted situations for the skill tests: world models put together from poses, and the
// robots moved by the commands the skills produce (a differential drive, exact arc
// integration), so a skill can be run in a closed loop through the test kit without the
// simulator.
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include <csf/model/geometry.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/planning/planner.hpp>

namespace csf::skills::test {

/// A robot executing `cmd` for `dt` seconds (in ten sub-steps).
inline model::Pose2D drive(model::Pose2D pose, const model::MotionCommand& cmd, double dt) {
  constexpr int kSub = 10;
  const double h = dt / kSub;
  for (int i = 0; i < kSub; ++i) {
    const double mid = pose.theta + cmd.omega * h / 2.0;
    pose.x += (cmd.v * std::cos(mid) - cmd.vy * std::sin(mid)) * h;
    pose.y += (cmd.v * std::sin(mid) + cmd.vy * std::cos(mid)) * h;
    pose.theta = model::normalize_angle(pose.theta + cmd.omega * h);
  }
  return pose;
}

inline model::TrackedObject track(const model::Pose2D& pose, model::ObjectIdentity identity,
                                  std::uint8_t player = 0) {
  model::TrackedObject t;
  t.identity = identity;
  t.player = player;
  t.state << pose.x, pose.y, pose.theta, 0.0, 0.0;
  return t;
}

struct Robot {
  model::Pose2D pose;
  std::uint8_t player = 0;  // shirt number (teammates)
};

/// The world as player `self_number` at `self` would believe it with perfect perception.
inline model::WorldModel world_of(const model::Pose2D& self, std::uint8_t self_number,
                                  const std::vector<Robot>& teammates = {},
                                  const std::vector<model::Pose2D>& opponents = {},
                                  std::optional<Eigen::Vector2d> ball = std::nullopt) {
  model::WorldModel w;
  w.localized = true;
  w.self = track(self, model::ObjectIdentity::self, self_number);
  for (const auto& t : teammates) {
    w.teammates.push_back({track(t.pose, model::ObjectIdentity::teammate, t.player)});
  }
  for (const auto& o : opponents) {
    w.opponents.push_back({track(o, model::ObjectIdentity::opponent)});
  }
  if (ball) {
    w.ball = model::BallEstimate{track({ball->x(), ball->y(), 0.0}, model::ObjectIdentity::ball)};
  }
  return w;
}

/// OMPL's seed is process-wide and only counts before the first sampling run; ctest runs each
/// test in its own process, so seeding at the start of every test makes each one repeatable.
inline void seed() {
  planning::seed_sampling(20020101);
}

}  // namespace csf::skills::test
