// SoccerInputs: the propositions and features of CS Freiburg's networks, every cycle, from the
// world model, the role, odometry and the command the robot executed (docs/behavior.md).
#include <csf/model/behavior.hpp>
#include <csf/model/game_state.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/role.hpp>
#include <csf/model/sensors.hpp>
#include <csf/model/team_message.hpp>
#include <csf/model/world_model.hpp>
#include <csf/parameter_binding.hpp>
#include <csf/plugin.hpp>
#include <csf/skills/skill_parameters.hpp>
#include <optional>

#include "csf/behavior/soccer_inputs.hpp"

namespace {

using csf::behavior::SoccerInputsConfig;

// The configuration's figures as parameters (the field is its own: a rules variant, not a
// member one sets).
const csf::ParameterBindings<SoccerInputsConfig>& bindings() {
  using C = SoccerInputsConfig;
  static const auto b =
      csf::ParameterBindings<C>()
          .boolean("bump_defense", &C::bump_defense, "BumpShootDefense switched on for this game")
          .boolean("opponent_heading_tactics", &C::opponent_heading_tactics,
                   "goalkeeper tactics (e) and (f) switched on")
          .integer("goalkeeper_number", &C::goalkeeper_number, "shirt number of the own goalkeeper",
                   {0, 255})
          .real("have_ball_tolerance", &C::have_ball_tolerance, "m",
                "margin around the flippers' mouth for have_ball", {0, 0.2}, "have_ball_tolerance")
          .real("ball_lost_after", &C::ball_lost_after, "s",
                "ball_seen is 0 after this long without an observation", {0.1, 60},
                "ball_lost_after")
          .real("stall_min_speed", &C::stall_min_speed, "m/s", "a slower command is never a stall",
                {0.01, 3}, "stall_min_speed")
          .real("stall_min_omega", &C::stall_min_omega, "rad/s",
                "a slower turn command is never a stall", {0.01, 20}, "stall_min_omega")
          .real("stall_progress", &C::stall_progress, "",
                "stalled below this share of the commanded speed", {0.01, 0.99}, "stall_progress")
          .real("kick_off_radius", &C::kick_off_radius, "m",
                "a kick-off is over once the ball has left this circle around the centre spot",
                {0.05, 3}, "kick_off_radius")
          .real("kick_off_time", &C::kick_off_time, "s",
                "a kick-off is over this long after the whistle at the latest", {0.1, 60},
                "kick_off_time");
  return b;
}

class SoccerInputs final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("SoccerInputs", csf::ComponentKind::strategy);
    spec.summary("Computes the propositions and features the behavior networks read");
    csf::skills::declare_field_parameter(spec);
    bindings().declare(spec, SoccerInputsConfig{});
    return spec.requires_<csf::model::WorldModel>()
        .requires_<csf::model::RoleState>()
        .requires_<csf::model::Odometry>()
        .requires_<csf::model::AppliedCommand>()
        .requires_<csf::model::TeamInbox>()
        .requires_<csf::model::GameState>()
        .provides<csf::model::BehaviorInputs>();
  }

  void configure(const csf::Parameters& p) override {
    SoccerInputsConfig config;
    config.field = csf::skills::field_of(p);
    bindings().read(p, config);
    bindings().validate("SoccerInputs", [&] { config.validate(); });
    inputs_.emplace(config);
  }

  void tick(csf::Context& context) override {
    for (const auto& m : context.read<csf::model::TeamInbox>().messages) {
      inputs_->receive(m, context.now());
    }
    inputs_->referee(context.read<csf::model::GameState>());
    // Odometry of this cycle only: a stale one would read as standing still.
    const auto* odometry =
        context.updated<csf::model::Odometry>() ? &context.read<csf::model::Odometry>() : nullptr;
    inputs_->update(context.read<csf::model::WorldModel>(), context.read<csf::model::RoleState>(),
                    odometry, &context.read<csf::model::AppliedCommand>(), context.now(),
                    context.write<csf::model::BehaviorInputs>());
  }

 private:
  std::optional<csf::behavior::SoccerInputs> inputs_;
};

}  // namespace

CSF_PLUGIN("csf_behavior_inputs", "0.1.0");
CSF_COMPONENT(SoccerInputs);
