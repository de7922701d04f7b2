// CompetenceFallback: watches the arrival of the global model in the team inbox and, when it is
// older than `timeout`, says that communication is down and which competence area this player
// keeps to (RoleUtilities clamps the preferred poses into it, RoleNegotiation takes the area's
// role). Areas from the `areas` file (docs/strategy.md).
#include <csf/config.hpp>
#include <csf/error.hpp>
#include <csf/model/team_message.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <csf/shipped_data.hpp>

#include <chrono>
#include <optional>

#include "csf/strategy/communication_watch.hpp"
#include "csf/strategy/representations.hpp"

namespace {

using csf::strategy::Fallback;

class CompetenceFallback final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    using P = csf::ParameterSpec;
    return csf::ComponentSpec("CompetenceFallback", csf::ComponentKind::strategy)
        .summary("Detects missing global models and limits the player to its competence area")
        .parameter(P::real("timeout", 1.0, "s", "a global model older than this: fall back")
                       .range(0.05, 60.0))
        .parameter(P::string(
            "areas",
            (csf::shipped_data_dir(csf::ShippedData::strategy) / "competence_areas.toml").string(),
            "competence areas file"))
        .parameter(P::integer("player", 0, "own shirt number; 0: the world model's").range(0, 255))
        .requires_<csf::model::TeamInbox>()
        .requires_<csf::model::WorldModel>()
        .provides<Fallback>();
  }

  void configure(const csf::Parameters& p) override {
    watch_.emplace(std::chrono::duration_cast<csf::Duration>(
        std::chrono::duration<double>(p.real("timeout"))));
    areas_ = csf::strategy::load_competence_areas(p.string("areas"));  // throws with file:line
    player_ = static_cast<csf::model::PlayerId>(p.integer("player"));
  }

  void tick(csf::Context& context) override {
    const auto& inbox = context.read<csf::model::TeamInbox>();
    const auto& world = context.read<csf::model::WorldModel>();
    bool global = false;
    for (const auto& m : inbox.messages) global = global || m.global.has_value();
    auto& out = context.write<Fallback>();
    out.active = watch_->update(context.now(), global);
    out.last_global = watch_->last_global();
    const auto player = player_ != 0 ? player_ : world.self.player;
    const auto* area = areas_.of(player);
    out.area = area != nullptr ? std::optional(*area) : std::nullopt;
    out.inside = area != nullptr && area->contains(world.self.position());
  }

 private:
  std::optional<csf::strategy::CommunicationWatch> watch_;
  csf::strategy::CompetenceAreas areas_;
  csf::model::PlayerId player_ = 0;
};

}  // namespace

CSF_COMPONENT(CompetenceFallback);
