#pragma once
// Parameters that many skills share, declared and read in one place so every skill spells,
// documents and range-checks them alike (docs/skills.md, "Common parameters").
//
//   field      enumeration "2001" | "2002"   the rules variant: walls, goals and poles
//   max_speed  m/s                           the translational speed limit while driving
//   coordinate bool                          prioritized path coordination (paper IV-C)
//   plan_budget s                            the planner's time budget per query
//   plan_iterations                          > 0: an iteration bound instead (repeatable runs)
//   safety_margin m                          added to the robot radius when checking paths
#include <csf/component.hpp>
#include <csf/parameters.hpp>
#include <csf/sim/field.hpp>

#include "csf/skills/navigator.hpp"

namespace csf::skills {

/// Declares `field`.
void declare_field_parameter(ComponentSpec& spec);
/// The field of the `field` parameter.
sim::Field field_of(const Parameters& parameters);

/// Declares `field`, `max_speed` (with the given default), `coordinate`, `plan_budget` and
/// `safety_margin`.
void declare_navigation_parameters(ComponentSpec& spec, double default_max_speed);
/// A skill that drives on a coordinated path (GoToPos, GoToBall, LeavePenaltyArea,
/// WaitForPass): the navigation parameters, and what a Navigator needs and gives — requires
/// WorldModel, RoleState (priority) and TeamPaths, provides MotionCommand and SkillOutbox (its
/// path announcement).
void declare_navigating_skill(ComponentSpec& spec, double default_max_speed);

/// The navigator's configuration from those parameters (defaults for the rest).
NavigatorConfig navigator_config(const Parameters& parameters);

}  // namespace csf::skills
