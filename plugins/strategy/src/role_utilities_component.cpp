// RoleUtilities: this player's preferred pose for each field-player role from the potential
// fields (csf::fields, paper IV-A) and its utility by eq. 16 (csf/strategy/utility.hpp). The
// active teammate the fields need (the supporter backs it) is the one whose latest announcement
// in the team inbox says active. While communication is down (csf.strategy.Fallback) the poses
// are clamped into the player's competence area (or, while it is still outside, replaced by the
// nearest point inside), so the utilities rate where it may go. With `watch`, changed field files
// are read again between cycles (as ActionSelection does for networks); a version that does not
// parse or is invalid is reported once and the running fields stay.
#include <fmt/format.h>

#include <csf/config.hpp>
#include <csf/error.hpp>
#include <csf/fields/preferred_pose.hpp>
#include <csf/fields/role_fields.hpp>
#include <csf/fields/situation.hpp>
#include <csf/file_watch.hpp>
#include <csf/log.hpp>
#include <csf/model/team_message.hpp>
#include <csf/model/world_model.hpp>
#include <csf/parameter_binding.hpp>
#include <csf/plugin.hpp>
#include <csf/shipped_data.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <vector>

#include "csf/strategy/representations.hpp"
#include "csf/strategy/utility.hpp"

namespace {

using csf::model::Role;
using csf::strategy::UtilityConfig;

struct Settings {
  UtilityConfig utility;
  std::int64_t player = 0;             // 0: the world model's self.player
  std::int64_t goalkeeper_number = 1;  // this shirt number is the keeper
  double area_margin = 0.35;           // m, kept from a competence area's edges (≈ a radius)
};

const csf::ParameterBindings<Settings>& bindings() {
  using B = csf::ParameterBindings<Settings>;
  static const auto b =
      B().real(
             "w_d", [](Settings& s) -> double& { return s.utility.w_d; }, "",
             "weight of the distance term", {0, 1}, "w_d")
          .real(
              "w_tr", [](Settings& s) -> double& { return s.utility.w_tr; }, "",
              "weight of turning towards the target", {0, 1}, "w_tr")
          .real(
              "w_o", [](Settings& s) -> double& { return s.utility.w_o; }, "",
              "weight of the objects between", {0, 1}, "w_o")
          .real(
              "w_tp", [](Settings& s) -> double& { return s.utility.w_tp; }, "",
              "weight of turning at the target", {0, 1}, "w_tp")
          .real("distance_zero", [](Settings& s) -> double& { return s.utility.distance.zero; },
                "m", "distance rated 0 (0 m rates 1)", {0.1, 100})
          .real("turn_zero", [](Settings& s) -> double& { return s.utility.turn_to_target.zero; },
                "rad", "turn towards the target rated 0", {0.01, 3.2})
          .real("turn_at_target_zero",
                [](Settings& s) -> double& { return s.utility.turn_at_target.zero; }, "rad",
                "turn at the target rated 0", {0.01, 3.2})
          .real("clearance_full", [](Settings& s) -> double& { return s.utility.clearance.full; },
                "m", "clearance of the way rated 1", {0, 10})
          .real("clearance_zero", [](Settings& s) -> double& { return s.utility.clearance.zero; },
                "m", "clearance of the way rated 0", {0, 10})
          .real(
              "importance_active",
              [](Settings& s) -> double& { return s.utility.importance_active; }, "",
              "utility scale of the active role", {0, 1}, "importance_active")
          .real(
              "importance_strategic",
              [](Settings& s) -> double& { return s.utility.importance_strategic; }, "",
              "utility scale of the strategic role", {0, 1}, "importance_strategic")
          .real(
              "importance_support",
              [](Settings& s) -> double& { return s.utility.importance_support; }, "",
              "utility scale of the support role", {0, 1}, "importance_support")
          .real(
              "at_target", [](Settings& s) -> double& { return s.utility.at_target; }, "m",
              "closer than this the target counts as reached", {0, 1}, "at_target")
          .real("area_margin", &Settings::area_margin, "m",
                "distance kept from a competence area's edges", {0, 2})
          .integer("player", &Settings::player, "own shirt number; 0: the world model's", {0, 255})
          .integer("goalkeeper_number", &Settings::goalkeeper_number,
                   "the keeper's shirt number (0: none)", {0, 255});
  return b;
}

class RoleUtilities final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("RoleUtilities", csf::ComponentKind::strategy);
    spec.summary("Preferred pose and eq. 16 utility of each role, from this player's view");
    bindings().declare(spec, Settings{});
    spec.parameter(csf::ParameterSpec::string(
        "fields", csf::shipped_data_dir(csf::ShippedData::role_fields).string(),
        "directory of active/strategic/support.toml"));
    spec.parameter(csf::ParameterSpec::boolean(
        "watch", false, "read the field files again when they change (between cycles)"));
    return spec.requires_<csf::model::WorldModel>()
        .requires_<csf::model::TeamInbox>()
        .requires_<csf::strategy::Fallback>()
        .provides<csf::strategy::RoleUtilityEstimate>();
  }

  void configure(const csf::Parameters& p) override {
    bindings().read(p, settings_);
    bindings().validate("RoleUtilities", [&] { settings_.utility.validate(); });
    dir_ = p.string("fields");
    if (p.boolean("watch")) watch_.emplace(csf::fields::role_field_files(dir_));
    auto loaded = csf::fields::load_role_fields(dir_);
    if (!loaded.ok()) {
      throw csf::Error(csf::ErrorCode::config_invalid,
                       "RoleUtilities: the role fields cannot be read:" + describe(loaded));
    }
    fields_ = std::move(*loaded.fields);
  }

  void tick(csf::Context& context) override {
    if (watch_ && watch_->changed()) reload();
    const auto& world = context.read<csf::model::WorldModel>();
    const auto& fallback = context.read<csf::strategy::Fallback>();
    const auto self = settings_.player != 0 ? static_cast<csf::model::PlayerId>(settings_.player)
                                            : world.self.player;
    for (const auto& m : context.read<csf::model::TeamInbox>().messages) {
      if (m.role && m.header.sender != self) roles_[m.header.sender] = m.role->state.role;
    }
    auto& out = context.write<csf::strategy::RoleUtilityEstimate>();
    out = {};
    out.stamp = context.now();
    out.player = self;
    out.goalkeeper = settings_.goalkeeper_number != 0 && self == settings_.goalkeeper_number;
    if (!world.localized) return;
    out.valid = true;
    const auto* area = fallback.active && fallback.area ? &*fallback.area : nullptr;
    const csf::model::Pose2D robot = world.self.pose();
    // In the fall-back a pose is clamped into the area; a player still outside it first goes
    // the shortest way in (the nearest point of the area), not across it to the clamped pose.
    auto limit = [&](const csf::model::Pose2D& p) {
      if (area == nullptr) return p;
      if (!area->contains(robot.position())) {
        const auto in = area->clamp(robot, settings_.area_margin);
        return csf::model::Pose2D{in.x, in.y, p.theta};
      }
      return area->clamp(p, settings_.area_margin);
    };
    if (out.goalkeeper) {  // keeps its own skills' positions; only its area is given
      out.preferred_pose[static_cast<std::size_t>(Role::goalkeeper)] = limit(robot);
      return;
    }
    const auto situation = csf::fields::situation_of(
        world, active_teammate(world), static_cast<std::uint8_t>(settings_.goalkeeper_number));
    const auto poses = csf::fields::preferred_poses(fields_, situation);
    std::vector<Eigen::Vector2d> objects;
    for (const auto* list : {&world.teammates, &world.opponents}) {
      for (const auto& p : *list) objects.push_back(p.track.position());
    }
    for (const auto& [role, pose] : {std::pair{Role::active, poses.active.pose},
                                     std::pair{Role::strategic, poses.strategic.pose},
                                     std::pair{Role::support, poses.support.pose}}) {
      const auto target = limit(pose);
      const auto terms =
          csf::strategy::utility_terms(robot, target, objects, settings_.utility.at_target);
      const auto i = static_cast<std::size_t>(role);
      out.utility[i] = csf::strategy::role_utility(role, terms, settings_.utility);
      out.preferred_pose[i] = target;
    }
  }

 private:
  static std::string describe(const csf::fields::LoadedRoleFields& loaded) {
    std::string out;
    for (const auto& problem : loaded.problems) out += "\n" + csf::format_problem(problem);
    return out;
  }

  // All three files or none: a half-applied edit could pair a new active field with an old
  // support field that was written against the other.
  void reload() {
    watch_->rearm();  // report a broken version once, not every cycle
    auto loaded = csf::fields::load_role_fields(dir_);
    if (!loaded.ok()) {
      csf::log::get().error(
          "RoleUtilities: the fields in {} cannot be read; the running fields stay:{}",
          dir_.string(), describe(loaded));
      return;
    }
    fields_ = std::move(*loaded.fields);
    csf::log::get().info("RoleUtilities: reloaded the fields in {}", dir_.string());
  }

  // The index into world.teammates of the teammate that last announced the active role.
  std::optional<std::size_t> active_teammate(const csf::model::WorldModel& world) const {
    for (std::size_t i = 0; i < world.teammates.size(); ++i) {
      const auto it = roles_.find(world.teammates[i].track.player);
      if (it != roles_.end() && it->second == Role::active) return i;
    }
    return std::nullopt;
  }

  Settings settings_;
  std::filesystem::path dir_;
  std::optional<csf::FileWatch> watch_;  // set with `watch`
  csf::fields::RoleFields fields_;
  std::map<csf::model::PlayerId, Role> roles_;  // each teammate's latest announced role
};

}  // namespace

CSF_COMPONENT(RoleUtilities);
