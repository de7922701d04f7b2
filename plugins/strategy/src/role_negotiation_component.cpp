// RoleNegotiation: takes the teammates' role announcements from the team inbox, runs one round
// of RoleNegotiator (team-optimal assignment, take a role only if its holder lets go,
// hysteresis) and announces its own role, utilities and wish to change through the role outbox
// every cycle. While communication is down it plays its competence area's role instead.
#include <csf/model/role.hpp>
#include <csf/model/team_message.hpp>
#include <csf/parameter_binding.hpp>
#include <csf/plugin.hpp>

#include "csf/strategy/negotiator.hpp"
#include "csf/strategy/representations.hpp"

namespace {

using csf::strategy::NegotiationConfig;

const csf::ParameterBindings<NegotiationConfig>& bindings() {
  static const auto b =
      csf::ParameterBindings<NegotiationConfig>()
          .real("hysteresis", &NegotiationConfig::hysteresis, "",
                "utility bonus of the current role", {0, 1}, "hysteresis")
          .real("stale_after", &NegotiationConfig::stale_after, "s",
                "a teammate's announcement older than this is ignored", {0.01, 60}, "stale_after");
  return b;
}

class RoleNegotiation final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("RoleNegotiation", csf::ComponentKind::strategy);
    spec.summary("Negotiates the roles with the teammates (or falls back to the area's role)");
    bindings().declare(spec, NegotiationConfig{});
    return spec.requires_<csf::strategy::RoleUtilityEstimate>()
        .requires_<csf::model::TeamInbox>()
        .requires_<csf::strategy::Fallback>()
        .provides<csf::model::RoleState>()
        .provides<csf::model::RoleOutbox>()
        .provides<csf::strategy::Negotiation>();
  }

  void configure(const csf::Parameters& p) override {
    NegotiationConfig config;
    bindings().read(p, config);
    bindings().validate("RoleNegotiation", [&] { config.validate(); });
    negotiator_ = csf::strategy::RoleNegotiator(config);
  }

  void tick(csf::Context& context) override {
    const auto& estimate = context.read<csf::strategy::RoleUtilityEstimate>();
    const auto& fallback = context.read<csf::strategy::Fallback>();
    for (const auto& m : context.read<csf::model::TeamInbox>().messages) {
      negotiator_.receive(m, estimate.player, context.now());
    }
    auto& outbox = context.write<csf::model::RoleOutbox>();
    outbox.messages.clear();
    auto& state = context.write<csf::model::RoleState>();
    auto& status = context.write<csf::strategy::Negotiation>();
    // Not localized: utilities mean nothing; keep the role, announce nothing (teammates let the
    // announcement go stale and plan without this player).
    if (!estimate.valid) return;
    std::optional<csf::model::Role> area_role;
    if (fallback.active && fallback.area) area_role = fallback.area->role;
    if (fallback.active && !fallback.area) area_role = negotiator_.role();  // no area: keep it
    const auto result = negotiator_.round(estimate.player, estimate.goalkeeper, estimate.utility,
                                          context.now(), area_role);
    state.role = negotiator_.role();
    state.since = negotiator_.since();
    state.utility = estimate.utility;
    state.preferred_pose = estimate.preferred_pose;
    status.fallback = result.fallback;
    status.desired = result.decision.desired;
    status.wants_change = result.decision.wants_change;
    status.teammates = result.teammates;
    csf::model::TeamMessage message;
    message.role = negotiator_.announcement(state);
    outbox.messages.push_back(std::move(message));
  }

 private:
  csf::strategy::RoleNegotiator negotiator_;
};

}  // namespace

CSF_COMPONENT(RoleNegotiation);
