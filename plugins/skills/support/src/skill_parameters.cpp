// Shared skill parameters (csf/skills/skill_parameters.hpp).
#include "csf/skills/skill_parameters.hpp"

#include <csf/model/motion.hpp>
#include <csf/model/role.hpp>
#include <csf/model/team_message.hpp>
#include <csf/model/world_model.hpp>

namespace csf::skills {

void declare_field_parameter(ComponentSpec& spec) {
  spec.parameter(ParameterSpec::enumeration("field", "2001", {"2001", "2002"},
                                            "rules variant: 2001 walls, 2002 poles"));
}

sim::Field field_of(const Parameters& parameters) {
  return sim::Field::of_rules(parameters.string("field"));
}

void declare_navigation_parameters(ComponentSpec& spec, double default_max_speed) {
  declare_field_parameter(spec);
  spec.parameter(ParameterSpec::real("max_speed", default_max_speed, "m/s",
                                     "translational speed limit while driving")
                     .range(0.05, 3.0))
      .parameter(ParameterSpec::boolean("coordinate", true,
                                        "slow down for higher-priority teammates' paths"))
      .parameter(ParameterSpec::real("plan_budget", 0.005, "s", "planner time per query")
                     .range(0.0005, 0.1))
      .parameter(ParameterSpec::integer("plan_iterations", 0,
                                        "0: plan_budget bounds each query; > 0: this many "
                                        "planner iterations instead (no clock: runs repeat)")
                     .range(0, 100000))
      .parameter(ParameterSpec::real("safety_margin", 0.05, "m",
                                     "added to the robot radius when checking paths")
                     .range(0.0, 0.5));
}

void declare_navigating_skill(ComponentSpec& spec, double default_max_speed) {
  declare_navigation_parameters(spec, default_max_speed);
  spec.requires_<model::WorldModel>()
      .requires_<model::RoleState>()
      .requires_<model::TeamPaths>()
      .provides<model::MotionCommand>()
      .provides<model::SkillOutbox>();
}

NavigatorConfig navigator_config(const Parameters& parameters) {
  NavigatorConfig config;
  config.follower.limits.max_speed = parameters.real("max_speed");
  config.coordinate = parameters.boolean("coordinate");
  config.planner.time_budget_s = parameters.real("plan_budget");
  config.planner.max_iterations = static_cast<int>(parameters.integer("plan_iterations"));
  config.planner.safety_margin = parameters.real("safety_margin");
  config.coordination.safety_margin = parameters.real("safety_margin");
  return config;
}

}  // namespace csf::skills
