// RoleNegotiator (csf/strategy/negotiator.hpp).
#include "csf/strategy/negotiator.hpp"

#include <chrono>
#include <vector>

#include <csf/error.hpp>

namespace csf::strategy {

using model::Role;

void NegotiationConfig::validate() const {
  if (!(hysteresis >= 0.0 && hysteresis <= 1.0)) {
    throw Error(ErrorCode::parameter_range, "hysteresis must be in [0, 1]");
  }
  if (!(stale_after > 0.0)) {
    throw Error(ErrorCode::parameter_range, "stale_after must be positive");
  }
}

void RoleNegotiator::receive(const model::TeamMessage& message, model::PlayerId self,
                             TimePoint arrived) {
  if (!message.role || message.header.sender == self ||
      message.header.sender == model::kGlobalIntegrator) {
    return;
  }
  auto [it, first] = heard_.try_emplace(message.header.sender);
  Heard& heard = it->second;
  // Out-of-order delivery (jitter): an older announcement must not replace a newer one.
  if (!first && message.header.sent < heard.sent) return;
  heard.sent = message.header.sent;
  heard.announcement.candidate.player = message.header.sender;
  heard.announcement.candidate.current = message.role->state.role;
  heard.announcement.candidate.utility = message.role->state.utility;
  heard.announcement.wants_change = message.role->wants_change;
  heard.arrived = arrived;
}

RoundResult RoleNegotiator::round(model::PlayerId self, bool goalkeeper, const Utilities& utility,
                                  TimePoint now, std::optional<Role> fallback_role) {
  RoundResult out;
  Role next = role_;
  if (goalkeeper) {
    next = Role::goalkeeper;
    out.decision = {Role::goalkeeper, Role::goalkeeper, false};
    out.fallback = fallback_role.has_value();  // the keeper keeps to its area all the same
  } else if (fallback_role) {
    next = *fallback_role;
    out.fallback = true;
    out.decision = {next, next, false};
  } else {
    const auto stale =
        std::chrono::duration_cast<Duration>(std::chrono::duration<double>(config_.stale_after));
    std::vector<Announcement> fresh;
    for (const auto& [player, heard] : heard_) {
      const Role r = heard.announcement.candidate.current;
      if (now - heard.arrived > stale || r == Role::goalkeeper) continue;
      fresh.push_back(heard.announcement);
    }
    // A goalkeeper or none as the current role of a field player (after a fall-back to a
    // goalkeeper area, or at start) earns no hysteresis: it is simply not a field role.
    const Candidate me{self, role_ == Role::goalkeeper ? Role::none : role_, utility};
    const auto committed = wants_change_ ? std::optional(wanted_) : std::nullopt;
    out.decision = decide(me, fresh, config_.hysteresis, committed);
    out.teammates = fresh.size();
    next = out.decision.role;
  }
  if (next != role_) since_ = now;
  role_ = next;
  wants_change_ = out.decision.wants_change;
  wanted_ = out.decision.desired;
  return out;
}

model::RoleAnnouncement RoleNegotiator::announcement(const model::RoleState& state) const {
  model::RoleAnnouncement a;
  a.state = state;
  a.wants_change = wants_change_;
  return a;
}

}  // namespace csf::strategy
