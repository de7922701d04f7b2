#pragma once
// Messages between teammates and the global sensor integration. Every message carries team,
// sender, sequence number and send time (stamped by the transport endpoint).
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

/// The fused world model, sent back to the players.
struct GlobalModel {
  std::optional<TrackedObject> ball;
  std::vector<TrackedObject> players;
};

struct TeamMessage {
  MessageHeader header;
  std::optional<Observations> observations;
  std::optional<RoleAnnouncement> role;
  std::optional<GlobalModel> global;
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

}  // namespace csf::model

CSF_REPRESENTATION(csf::model::TeamMessage, "csf.model.TeamMessage");
CSF_REPRESENTATION(csf::model::GlobalModel, "csf.model.GlobalModel");
CSF_REPRESENTATION(csf::model::TeamInbox, "csf.model.TeamInbox");
CSF_REPRESENTATION(csf::model::TeamOutbox, "csf.model.TeamOutbox");
CSF_REPRESENTATION(csf::model::RoleOutbox, "csf.model.RoleOutbox");
