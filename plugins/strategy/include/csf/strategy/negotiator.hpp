#pragma once
// One player's side of role negotiation over time: it remembers each teammate's latest
// announcement (forgotten after `stale_after`), runs one decide() round per cycle, and keeps
// the role state it announces. No kernel: the RoleNegotiation component and the tests drive it.
#include <map>
#include <optional>

#include <csf/model/team_message.hpp>
#include <csf/time.hpp>

#include "csf/strategy/negotiation.hpp"

namespace csf::strategy {

struct NegotiationConfig {
  // Utility added to a player's current role. 0.15: in 2 × 150 s matches against the rushers
  // (seeds 1–4) roles are then kept 5–8 s (active) and 6–8 s (strategic), as in the paper's
  // Table I (5.4, 5.7 s); 0.1 kept them 2.9 and 4.2 s, 0.25 more than 20 s.
  double hysteresis = 0.15;
  double stale_after = 0.5;  // s: an announcement older than this is ignored (5 lost cycles)
  /// Throws csf::Error(parameter_range) naming the member.
  void validate() const;
};

/// The outcome of one round.
struct RoundResult {
  Decision decision;
  bool fallback = false;
  std::size_t teammates = 0;  // fresh field-player announcements used
};

class RoleNegotiator {
 public:
  explicit RoleNegotiator(NegotiationConfig config = {}) : config_(config) {}

  /// Takes a teammate's announcement (messages without one, or from `self`, are ignored).
  void receive(const model::TeamMessage& message, model::PlayerId self, TimePoint arrived);

  /// One round at `now` for the player `self` with its utilities. A goalkeeper always holds
  /// Role::goalkeeper. With `fallback_role` set (communication down) the player takes that role
  /// without negotiating; otherwise decide() against the fresh announcements.
  RoundResult round(model::PlayerId self, bool goalkeeper, const Utilities& utility, TimePoint now,
                    std::optional<model::Role> fallback_role = std::nullopt);

  model::Role role() const { return role_; }
  TimePoint since() const { return since_; }
  /// The announcement of the last round, for the team message.
  model::RoleAnnouncement announcement(const model::RoleState& state) const;
  const NegotiationConfig& config() const { return config_; }

 private:
  struct Heard {
    Announcement announcement;
    TimePoint sent{};
    TimePoint arrived{};
  };
  NegotiationConfig config_;
  std::map<model::PlayerId, Heard> heard_;  // ordered: deterministic rounds
  model::Role role_ = model::Role::none;
  TimePoint since_{};
  bool wants_change_ = false;
  model::Role wanted_ = model::Role::none;  // the role asked for while wants_change_
};

}  // namespace csf::strategy
