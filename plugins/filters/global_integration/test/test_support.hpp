#pragma once
// Shared by the csf_global_integration tests: the plugins loaded by path, and observation
// messages built the way the ObservationReporter builds them (eqs. 7–8 for the ball, Σ_s for
// the players), with seeded noise where a test wants it.
#include <csf/global_integration/status.hpp>
#include <csf/model/team_message.hpp>
#include <csf/perception/ball_observation.hpp>
#include <csf/testing/harness.hpp>

#include <chrono>
#include <cmath>
#include <random>

namespace csf::global_integration::test {

inline const testing::PluginUnderTest& plugin() {
  static const testing::PluginUnderTest loaded(CSF_GLOBAL_INTEGRATION_PLUGIN);
  return loaded;
}

inline TimePoint at_seconds(double s) {
  return TimePoint(std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s)));
}

inline model::TrackedObject pose_object(const model::Pose2D& p) {
  model::TrackedObject o;
  o.identity = model::ObjectIdentity::self;
  o.state << p.x, p.y, p.theta, 0.0, 0.0;
  o.covariance.setZero();
  o.covariance.diagonal() << 4e-4, 4e-4, 3e-4, 2.5e-3, 1e-2;  // 2 cm, 1°, odometry σ's
  return o;
}

/// A seen player at a global position, position-only Σ_s (ObservationReporter, heading unknown).
inline model::TrackedObject seen_player(double x, double y) {
  model::TrackedObject o;
  o.state << x, y, 0.0, 0.0, 0.0;
  o.covariance.setZero();
  o.covariance.diagonal() << 0.01, 0.01, 3.29, 100.0, 100.0;
  return o;
}

/// The ball sighting of a robot at `observer` seeing the ball at `ball`, with eqs. 7–8; with a
/// generator, range and bearing get the noise eq. 7 describes.
inline model::TrackedObject ball_sighting(const model::Pose2D& observer,
                                          const Eigen::Vector2d& ball,
                                          std::mt19937* noise = nullptr) {
  const Eigen::Vector2d d = ball - observer.position();
  double range = d.norm();
  double bearing = model::normalize_angle(std::atan2(d.y(), d.x()) - observer.theta);
  if (noise != nullptr) {
    std::normal_distribution<double> n(0.0, 1.0);
    range += std::sqrt(range) * 0.1 * n(*noise);
    bearing += 0.0175 * n(*noise);
  }
  const auto o = perception::BallObservation::from_percept(observer, range, bearing);
  model::TrackedObject b;
  b.identity = model::ObjectIdentity::ball;
  b.state = o.mean;
  b.covariance = o.covariance;
  return b;
}

inline model::TeamMessage observation_message(int sender, std::uint64_t sequence, TimePoint sent,
                                              const model::Observations& o) {
  model::TeamMessage m;
  m.header.sender = static_cast<model::PlayerId>(sender);
  m.header.sequence = sequence;
  m.header.sent = sent;
  m.observations = o;
  return m;
}

inline model::Observations observations(const model::Pose2D& pose,
                                        std::optional<model::TrackedObject> ball = std::nullopt,
                                        std::vector<model::TrackedObject> players = {}) {
  model::Observations o;
  o.self = pose_object(pose);
  o.ball = std::move(ball);
  o.players = std::move(players);
  return o;
}

/// The last message the component sent with a global model, if it sent one this tick.
inline std::optional<model::GlobalModel> sent_model(const testing::ComponentHarness& h) {
  const auto& out = h.get<model::TeamOutbox>().messages;
  if (out.empty() || !out.back().global) return std::nullopt;
  return *out.back().global;
}

inline const RobotStatus* robot_status(const GlobalIntegrationStatus& s, int robot) {
  for (const auto& r : s.robots)
    if (r.robot == robot) return &r;
  return nullptr;
}

}  // namespace csf::global_integration::test
