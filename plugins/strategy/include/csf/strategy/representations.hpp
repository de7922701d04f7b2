#pragma once
// What the strategy components hand each other on the blackboard (docs/strategy.md):
//   CompetenceFallback → csf.strategy.Fallback          (communication state, competence area)
//   RoleUtilities      → csf.strategy.RoleUtilityEstimate (preferred poses and eq. 16 utilities)
//   RoleNegotiation    → csf.model.RoleState, csf.model.RoleOutbox, csf.strategy.Negotiation
#include <array>
#include <optional>

#include <csf/model/role.hpp>
#include <csf/model/team_message.hpp>
#include <csf/representation.hpp>

#include "csf/strategy/competence.hpp"

namespace csf::strategy {

/// Whether the global model still arrives; while it does not, the player keeps to its area.
struct Fallback {
  bool active = false;                   // communication is considered down
  std::optional<TimePoint> last_global;  // arrival of the last global model (none yet: unset)
  std::optional<CompetenceArea> area;    // this player's area, if the file has one
  bool inside = false;                   // the robot is inside its area now
};

/// This player's view of the roles: preferred pose and utility of each (index by model::Role).
struct RoleUtilityEstimate {
  TimePoint stamp{};
  model::PlayerId player = 0;
  bool goalkeeper = false;  // never negotiates: its role is always goalkeeper
  bool valid = false;       // false while not localized: nothing to announce
  std::array<double, model::kRoleCount> utility{};
  std::array<model::Pose2D, model::kRoleCount> preferred_pose{};
};

/// How the last negotiation round went, for action selection and diagnostics.
struct Negotiation {
  bool fallback = false;  // the role came from the competence area, not from negotiation
  model::Role desired = model::Role::none;
  bool wants_change = false;
  std::size_t teammates = 0;  // fresh field-player announcements used
};

}  // namespace csf::strategy

CSF_REPRESENTATION(csf::strategy::Fallback, "csf.strategy.Fallback");
CSF_REPRESENTATION(csf::strategy::RoleUtilityEstimate, "csf.strategy.RoleUtilityEstimate");
CSF_REPRESENTATION(csf::strategy::Negotiation, "csf.strategy.Negotiation");
