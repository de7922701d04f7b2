// ActionSelection: runs a player's extended behavior network (docs/behavior.md). Every cycle
// it reads the network's inputs from csf.model.BehaviorInputs, decides (EBN.md) and names the
// module to run in csf.model.SkillSelection; the player has one skill instance per module,
// named after it and configured with the module's params (csf::dsl::skill_instances). With
// `watch`, a changed network file is recompiled between cycles; a file that does not compile,
// or that changes the modules or their params (the skill instances are built at start-up), is
// reported and the running network stays.
#include <fmt/format.h>
#include <csf/dsl/action_selection.hpp>
#include <csf/dsl/compiler.hpp>
#include <csf/error.hpp>
#include <csf/features.hpp>
#include <csf/file_watch.hpp>
#include <csf/log.hpp>
#include <csf/model/behavior.hpp>
#include <csf/model/motion.hpp>
#include <csf/plugin.hpp>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// The diagnostics, one gcc-style line each.
std::string describe(const csf::dsl::Diagnostics& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics.items()) {
    if (!out.empty()) out += '\n';
    out += csf::dsl::render(d);
  }
  return out;
}

// Whether two networks have the same modules (name, skill, params): the skill instances of the
// player were built from the first.
bool same_modules(const csf::dsl::Network& a, const csf::dsl::Network& b) {
  if (a.modules.size() != b.modules.size()) return false;
  for (std::size_t k = 0; k < a.modules.size(); ++k) {
    const auto& x = a.modules[k];
    const auto& y = b.modules[k];
    if (x.name != y.name || x.skill != y.skill || x.parameters.size() != y.parameters.size()) {
      return false;
    }
    for (std::size_t i = 0; i < x.parameters.size(); ++i) {
      if (x.parameters[i].name != y.parameters[i].name ||
          x.parameters[i].value != y.parameters[i].value) {
        return false;
      }
    }
  }
  return true;
}

class ActionSelection final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("ActionSelection", csf::ComponentKind::strategy)
        .summary("Runs the player's behavior network and selects the module (skill) to run")
        .parameter(csf::ParameterSpec::string("network", "", "the .ebn file to run"))
        .parameter(csf::ParameterSpec::boolean(
            "watch", false, "recompile the network when its files change (between cycles)"))
        .requires_<csf::model::BehaviorInputs>()
        .provides<csf::model::SkillSelection>()
        .provides<csf::model::ActionState>();
  }

  void configure(const csf::Parameters& p) override {
    file_ = p.string("network");
    watch_ = p.boolean("watch");
    if (file_.empty()) {
      throw csf::Error(csf::ErrorCode::config_invalid,
                       "ActionSelection: parameter 'network' names no file");
    }
    csf::dsl::CompileResult result = csf::dsl::compile_file(file_);
    if (!result.ok() || !result.network) {
      throw csf::Error(csf::ErrorCode::config_invalid,
                       fmt::format("ActionSelection: network {} does not compile:\n{}",
                                   file_.string(), ::describe(result.diagnostics)));
    }
    if (watch_) files_.watch(files_of(result));
    auto resolver = [this](const csf::FeatureRegistry& known) {
      return [this, &known](const std::string& name) -> std::optional<csf::dsl::ValueSource> {
        if (known.find(name) == nullptr) return std::nullopt;
        return csf::dsl::ValueSource([this, name] { return input(name); });
      };
    };
    selection_.emplace(result.network, resolver(csf::FeatureRegistry::builtin_propositions()),
                       resolver(csf::FeatureRegistry::builtin()));
    network_ = result.network;
  }

  void tick(csf::Context& context) override {
    inputs_ = &context.read<csf::model::BehaviorInputs>();
    if (watch_ && files_.changed()) reload();
    const csf::dsl::Selection& s = selection_->decide();
    auto& state = context.write<csf::model::ActionState>();
    auto& skill = context.write<csf::model::SkillSelection>();
    state.networks = 1 + selection_->swaps();
    if (s.modules.empty()) {  // nothing selected yet: nothing runs
      skill.skill.clear();
      state = {{}, {}, 0.0, false, state.networks};
      return;
    }
    // Modules that share no resource could run together; every CS Freiburg module uses the
    // body, so one runs at a time: the first selected.
    const csf::dsl::SelectedModule& m = s.modules.front();
    skill.skill = m.module;
    state.module = m.module;
    state.skill = m.skill;
    state.fresh = s.fresh;
    const csf::dsl::Index k = selection_->network().find_module(m.module);
    state.activation = selection_->engine().modules().at(k).activation;
  }

 private:
  double input(const std::string& name) const {
    const auto v = inputs_ ? inputs_->get(name) : std::nullopt;
    if (!v) {
      throw csf::Error(csf::ErrorCode::config_invalid,
                       fmt::format("ActionSelection: network input '{}' was not provided this "
                                   "cycle (is SoccerInputs, or another provider, in the setup?)",
                                   name));
    }
    return *v;
  }

  // The network file and every file it includes: what `watch` polls.
  std::vector<fs::path> files_of(const csf::dsl::CompileResult& result) const {
    std::vector<fs::path> paths{file_};
    for (const auto& f : result.files) {
      if (f.source) paths.emplace_back(f.source->name());
    }
    return paths;
  }

  void reload() {
    files_.rearm();  // report a broken version once, not every cycle
    csf::dsl::CompileResult result = csf::dsl::compile_file(file_);
    if (auto paths = files_of(result); paths != files_.files()) files_.watch(std::move(paths));
    if (!result.ok() || !result.network) {
      csf::log::get().error("ActionSelection: {} does not compile; the running network stays:\n{}",
                            file_.string(), ::describe(result.diagnostics));
      return;
    }
    if (!same_modules(*network_, *result.network)) {
      csf::log::get().error(
          "ActionSelection: {} changes the modules or their params; the skills were set up "
          "from the first version, restart to apply. The running network stays.",
          file_.string());
      return;
    }
    try {
      selection_->replace(result.network);
      network_ = result.network;
      csf::log::get().info("ActionSelection: reloaded {}", file_.string());
    } catch (const csf::Error& e) {
      csf::log::get().error("ActionSelection: {}; the running network stays", e.what());
    }
  }

  fs::path file_;
  bool watch_ = false;
  csf::FileWatch files_;
  std::shared_ptr<const csf::dsl::Network> network_;
  std::optional<csf::dsl::ActionSelection> selection_;
  const csf::model::BehaviorInputs* inputs_ = nullptr;
};

}  // namespace

CSF_PLUGIN("csf_action_selection", "0.1.0");
CSF_COMPONENT(ActionSelection);
