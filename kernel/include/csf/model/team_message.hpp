#pragma once
// Messages between teammates and the global sensor integration. Every message carries team,
// sender, sequence number and send time (stamped by the transport endpoint).
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "csf/model/role.hpp"
#include "csf/model/world_model.hpp"

namespace csf::model {

using TeamId = std::uint8_t;
using PlayerId = std::uint8_t;
/// The off-field global sensor integration uses this player id.
inline constexpr PlayerId kGlobalIntegrator = 0;

struct MessageHeader {
  TeamId team = 0;
  PlayerId sender = 0;
  std::uint64_t sequence = 0;  // per sender, from 1
  TimePoint sent{};
};

/// A player's observations, for the global sensor integration (paper section III-C).
struct Observations {
  TrackedObject self;
  std::optional<TrackedObject> ball;
  std::vector<TrackedObject> players;
};

/// Role negotiation (paper section IV-B): this player's role and utilities.
struct RoleAnnouncement {
  RoleState state;
  // The sender's own negotiation says another role is better for it: a teammate may take the
  // sender's current role although the sender still holds it (paper IV-B, "the pursuing player
  // signals that it actually wants to change its role").
  bool wants_change = false;
};

/// The most waypoints a path announcement may carry (a planner's path after simplification has
/// a handful; a followed path densified for the controller can have a hundred).
inline constexpr std::size_t kMaxPathWaypoints = 64;

/// Prioritized path coordination (paper IV-C): where the sender is going. Sent every cycle
/// while a path-following skill runs; a teammate that hears nothing for a while forgets it.
struct PathAnnouncement {
  Role role = Role::none;  // decides the priority (active > strategic > support)
  // Field frame, m; the first is the sender's position. At most kMaxPathWaypoints: a sender
  // thins a longer path, a receiver refuses it.
  std::vector<Eigen::Vector2d> waypoints;
  double speed = 0.0;  // m/s it means to move along the path at
};

/// A supporter waiting for a pass (WaitForPass, paper V-B): where it waits. Sent every cycle
/// while it waits; the teammate with the ball may pass (PassBall).
struct PassRequest {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // field frame, m
};

/// The fused world model, sent back to the players.
struct GlobalModel {
  std::optional<TrackedObject> ball;  // predicted to the time the model was made
  // When an observation was last fused into the ball: the track may be held for seconds after
  // the team lost sight of it (the fusion's track_timeout). Unset: as fresh as the ball's stamp.
  std::optional<TimePoint> ball_observed;
  std::vector<TrackedObject> players;
};

struct TeamMessage {
  MessageHeader header;
  std::optional<Observations> observations;
  std::optional<RoleAnnouncement> role;
  std::optional<GlobalModel> global;
  std::optional<PathAnnouncement> path;
  std::optional<PassRequest> pass_request;
};

/// Messages received since the last cycle (written by the host), and to be sent (read by it).
struct TeamInbox {
  std::vector<TeamMessage> messages;
};
struct TeamOutbox {
  std::vector<TeamMessage> messages;  // headers are stamped when sent
};
/// A second outbox, for role negotiation (docs/strategy.md): every representation has one
/// provider, and TeamOutbox is the observation reporter's. The host sends both the same way.
struct RoleOutbox {
  std::vector<TeamMessage> messages;  // headers are stamped when sent
};

/// A third outbox, for the running skill's messages: its current path (a path-following skill),
/// its pass request (WaitForPass). A skill output, so it is empty in every cycle no such skill
/// runs. The host sends it like the others.
struct SkillOutbox {
  std::vector<TeamMessage> messages;  // headers are stamped when sent
};

/// The teammates' current paths as this player last heard them (provided by csf_strategy's
/// PathSharing from the team inbox; docs/strategy.md).
struct TeammatePath {
  PlayerId player = 0;
  TimePoint sent{};  // the sender's time stamp of the announcement
  PathAnnouncement path;
};
struct TeamPaths {
  std::vector<TeammatePath> paths;  // one per teammate heard recently, by player number
};

}  // namespace csf::model

CSF_REPRESENTATION(csf::model::TeamMessage, "csf.model.TeamMessage");
CSF_REPRESENTATION(csf::model::GlobalModel, "csf.model.GlobalModel");
CSF_REPRESENTATION(csf::model::TeamInbox, "csf.model.TeamInbox");
CSF_REPRESENTATION(csf::model::TeamOutbox, "csf.model.TeamOutbox");
CSF_REPRESENTATION(csf::model::RoleOutbox, "csf.model.RoleOutbox");
CSF_REPRESENTATION(csf::model::SkillOutbox, "csf.model.SkillOutbox");
CSF_REPRESENTATION(csf::model::TeamPaths, "csf.model.TeamPaths");
