#pragma once
// Role negotiation (paper IV-B) as plain logic: the assignment of the field-player roles that
// maximises the team's summed utility, with a hysteresis bonus on each player's current role,
// and the rule that a player only takes the role it is assigned if nobody holds it or its holder
// signals that it wants to change. The RoleNegotiation component feeds it the announcements.
#include <array>
#include <optional>
#include <span>
#include <vector>

#include <csf/model/role.hpp>
#include <csf/model/team_message.hpp>

namespace csf::strategy {

using Utilities = std::array<double, model::kRoleCount>;

/// One field player as the negotiation sees it: its announced (or, for self, computed)
/// utilities and the role it currently holds.
struct Candidate {
  model::PlayerId player = 0;
  model::Role current = model::Role::none;
  Utilities utility{};
};

/// Another player's latest announcement.
struct Announcement {
  Candidate candidate;
  bool wants_change = false;
};

/// The role of each candidate (same order) in the assignment that maximises
///   Σ utility[role] + hysteresis·[role == current].
/// Roles: active, strategic, support, and support again for every field player beyond three;
/// fewer than three players leave the least valuable roles open. Ties go to the assignment that
/// gives the more important roles to the lower player ids. Brute force: at most 4! orders.
std::vector<model::Role> best_assignment(std::span<const Candidate> candidates, double hysteresis);

struct Decision {
  model::Role role = model::Role::none;     // what the player holds after this round
  model::Role desired = model::Role::none;  // what the team optimum gives it
  bool wants_change = false;                // desired differs from what it holds
};

/// One round for player `self` (its current role in self.current) against the teammates'
/// announcements (field players only, fresh ones only: the caller drops stale and goalkeeper
/// announcements). It takes `desired` at once if nobody holds it. If somebody does, it keeps
/// its role and signals that it wants to change, and takes the role in a later round if it
/// still desires it, every holder signals that it wants to change too, and it had signalled in
/// the round before (`committed`: the role it asked for then). Asking first makes both sides
/// of a swap switch in the same round: a player never moves into a role before its holder can
/// know that it will, which would leave two players in one role for a cycle.
Decision decide(const Candidate& self, std::span<const Announcement> teammates, double hysteresis,
                std::optional<model::Role> committed = std::nullopt);

}  // namespace csf::strategy
