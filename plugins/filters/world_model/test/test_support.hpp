#pragma once
// Shared by the csf_world_model tests: the plugin loaded by path, and scripted inputs.
#include <csf/model/localization.hpp>
#include <csf/model/sensors.hpp>
#include <csf/model/team_message.hpp>
#include <csf/testing/harness.hpp>

#include <chrono>
#include <vector>

namespace csf::world_model::test {

inline const testing::PluginUnderTest& plugin() {
  static const testing::PluginUnderTest loaded(CSF_WORLD_MODEL_PLUGIN);
  return loaded;
}

inline TimePoint at_seconds(double s) {
  return TimePoint(std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s)));
}

inline model::SelfLocalization localized_at(const model::Pose2D& pose, bool localized = true) {
  model::SelfLocalization s;
  s.pose = pose;
  s.covariance = Eigen::Vector3d(0.02 * 0.02, 0.02 * 0.02, 0.0175 * 0.0175).asDiagonal();
  s.localized = localized;
  return s;
}

inline model::BallPercept ball_percept(double range, double heading) {
  model::BallPercept b;
  b.seen = true;
  b.range = range;
  b.heading = heading;
  return b;
}

inline model::TrackedObject object_at(double x, double y, model::ObjectIdentity identity,
                                      std::uint8_t player, TimePoint stamp, std::uint32_t id) {
  model::TrackedObject o;
  o.id = id;
  o.identity = identity;
  o.player = player;
  o.stamp = stamp;
  o.state << x, y, 0.0, 0.0, 0.0;
  o.covariance = model::TrackCovariance::Identity() * 0.01;
  return o;
}

/// LocalWorldModel with these parameters, loaded from the plugin.
inline testing::ComponentHarness local_world_model(const testing::ParameterList& parameters = {}) {
  return testing::ComponentHarness(plugin().registry(), "LocalWorldModel", parameters);
}

/// The laser's player percepts of players at `global` positions, seen from `pose`.
inline model::PlayerPercepts percepts_of(const model::Pose2D& pose,
                                         const std::vector<Eigen::Vector2d>& global) {
  model::PlayerPercepts p;
  for (const auto& g : global) p.players.push_back({pose.to_local(g), 0.4});
  return p;
}

/// An inbox with one global-model message from the integrator, sent at `sent`.
inline model::TeamInbox global_message(const model::GlobalModel& global, TimePoint sent) {
  model::TeamMessage m;
  m.header.sender = model::kGlobalIntegrator;
  m.header.sequence = 1;
  m.header.sent = sent;
  m.global = global;
  return model::TeamInbox{{m}};
}

}  // namespace csf::world_model::test
