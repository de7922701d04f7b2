// SoccerInputs: the propositions and features of CS Freiburg's networks, every cycle, from the
// world model, the role, odometry and the command the robot executed (docs/behavior.md).
#include <csf/model/behavior.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/role.hpp>
#include <csf/model/sensors.hpp>
#include <csf/model/team_message.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <csf/skills/skill_parameters.hpp>
#include <optional>

#include "csf/behavior/soccer_inputs.hpp"

namespace {

using csf::ParameterSpec;
using csf::behavior::SoccerInputsConfig;

class SoccerInputs final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    const SoccerInputsConfig d;
    csf::ComponentSpec spec("SoccerInputs", csf::ComponentKind::strategy);
    spec.summary("Computes the propositions and features the behavior networks read");
    csf::skills::declare_field_parameter(spec);
    spec.parameter(ParameterSpec::boolean("bump_defense", d.bump_defense,
                                          "BumpShootDefense switched on for this game"))
        .parameter(ParameterSpec::boolean("opponent_heading_tactics", d.opponent_heading_tactics,
                                          "goalkeeper tactics (e) and (f) switched on"))
        .parameter(ParameterSpec::integer("goalkeeper_number", d.goalkeeper_number,
                                          "shirt number of the own goalkeeper")
                       .range(0, 255))
        .parameter(ParameterSpec::real("have_ball_tolerance", d.have_ball_tolerance, "m",
                                       "margin around the flippers' mouth for have_ball")
                       .range(0, 0.2))
        .parameter(ParameterSpec::real("ball_lost_after", d.ball_lost_after, "s",
                                       "ball_seen is 0 after this long without an observation")
                       .range(0.1, 60))
        .parameter(ParameterSpec::real("stall_min_speed", d.stall_min_speed, "m/s",
                                       "a slower command is never a stall")
                       .range(0.01, 3))
        .parameter(ParameterSpec::real("stall_min_omega", d.stall_min_omega, "rad/s",
                                       "a slower turn command is never a stall")
                       .range(0.01, 20))
        .parameter(ParameterSpec::real("stall_progress", d.stall_progress, "",
                                       "stalled below this share of the commanded speed")
                       .range(0.01, 0.99));
    return spec.requires_<csf::model::WorldModel>()
        .requires_<csf::model::RoleState>()
        .requires_<csf::model::Odometry>()
        .requires_<csf::model::AppliedCommand>()
        .requires_<csf::model::TeamInbox>()
        .provides<csf::model::BehaviorInputs>();
  }

  void configure(const csf::Parameters& p) override {
    SoccerInputsConfig config;
    config.field = csf::skills::field_of(p);
    config.bump_defense = p.boolean("bump_defense");
    config.opponent_heading_tactics = p.boolean("opponent_heading_tactics");
    config.goalkeeper_number = static_cast<std::uint8_t>(p.integer("goalkeeper_number"));
    config.have_ball_tolerance = p.real("have_ball_tolerance");
    config.ball_lost_after = p.real("ball_lost_after");
    config.stall_min_speed = p.real("stall_min_speed");
    config.stall_min_omega = p.real("stall_min_omega");
    config.stall_progress = p.real("stall_progress");
    inputs_.emplace(config);
  }

  void tick(csf::Context& context) override {
    for (const auto& m : context.read<csf::model::TeamInbox>().messages) {
      inputs_->receive(m, context.now());
    }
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
