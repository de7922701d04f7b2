// PathSharing: the teammates' current paths from the team inbox, for prioritized path
// coordination (paper IV-C). A path-following skill sends its own path through
// csf.model.SkillOutbox and reads the teammates' here (docs/strategy.md, "Path sharing").
#include <csf/log.hpp>
#include <csf/model/team_message.hpp>
#include <csf/parameter_binding.hpp>
#include <csf/plugin.hpp>

#include "csf/strategy/path_book.hpp"

namespace {

using csf::strategy::PathSharingConfig;

const csf::ParameterBindings<PathSharingConfig>& bindings() {
  static const auto b =
      csf::ParameterBindings<PathSharingConfig>()
          .real("stale_after", &PathSharingConfig::stale_after, "s",
                "a teammate's path older than this is forgotten", {0.01, 60}, "stale_after")
          .integer("max_waypoints", &PathSharingConfig::max_waypoints,
                   "an announcement with more waypoints is refused", {1, 100000}, "max_waypoints")
          .real("max_speed", &PathSharingConfig::max_speed, "m/s",
                "an announcement with a faster speed is refused", {0.01, 100}, "max_speed")
          .real("max_coordinate", &PathSharingConfig::max_coordinate, "m",
                "an announcement with a waypoint farther from the centre is refused", {1, 1000},
                "max_coordinate");
  return b;
}

class PathSharing final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("PathSharing", csf::ComponentKind::strategy);
    spec.summary("Keeps the teammates' announced paths for path coordination");
    bindings().declare(spec, PathSharingConfig{});
    return spec.requires_<csf::model::TeamInbox>().provides<csf::model::TeamPaths>();
  }

  void configure(const csf::Parameters& p) override {
    PathSharingConfig config;
    bindings().read(p, config);
    bindings().validate("PathSharing", [&] { config.validate(); });
    book_ = csf::strategy::PathBook(config);
  }

  void tick(csf::Context& context) override {
    for (const auto& m : context.read<csf::model::TeamInbox>().messages) {
      // Refused paths are dropped (the coordination goes on without them); the first and every
      // hundredth is logged, so a teammate sending garbage cannot flood the log.
      if (!book_.receive(m, context.now()) &&
          (book_.refused() == 1 || book_.refused() % 100 == 0)) {
        csf::log::get().warn("PathSharing: refused the path of player {} ({} so far): {}",
                             m.header.sender, book_.refused(),
                             csf::strategy::path_problem(*m.path, book_.config()));
      }
    }
    context.write<csf::model::TeamPaths>() = book_.fresh(context.now());
  }

 private:
  csf::strategy::PathBook book_;
};

}  // namespace

CSF_COMPONENT(PathSharing);
