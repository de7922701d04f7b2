#pragma once
// Action selection for a player: binds a compiled network's inputs to the world model, refreshes
// the propositions, decides, and reports the selected module with its skill and parameters.
// A new network (e.g. a file edited during a match) is swapped in at the next decision, that is
// at a cycle boundary; a file that fails to compile leaves the running network untouched.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "csf/dsl/compiler.hpp"
#include "csf/dsl/engine.hpp"
#include "csf/player.hpp"

namespace csf::dsl {

/// Reads one value of the world model (a proposition's truth in [0, 1], or a feature in SI).
using ValueSource = std::function<double()>;
/// Finds the source of a name, or nullopt if the world model has no such value.
using Resolver = std::function<std::optional<ValueSource>(const std::string& name)>;

struct SelectedModule {
  std::string module;
  std::string skill;
  const std::vector<RawParameter>* parameters = nullptr;  // owned by the network
};

struct Selection {
  std::vector<SelectedModule> modules;  // what runs now
  bool fresh = false;                   // true: chosen by this decision; false: kept from before
  std::optional<int> iteration;
};

class ActionSelection {
 public:
  /// Throws csf::Error(config_invalid) naming every input proposition or feature the world model
  /// cannot provide.
  ActionSelection(std::shared_ptr<const Network> network, Resolver propositions, Resolver features);

  /// Applies a pending network, refreshes every proposition, runs one decision. With no module
  /// selected, the modules of the last selection keep running (EBN.md).
  const Selection& decide();

  /// Swaps in `network` at the next decide(); the engine starts from zero activations.
  /// Throws csf::Error like the constructor if its inputs cannot be bound (the old one stays).
  void replace(std::shared_ptr<const Network> network);

  /// Compiles `file`; on success the result replaces the network at the next decision, on
  /// failure the running network stays and the diagnostics are returned.
  CompileResult reload(const std::filesystem::path& file, const CompileOptions& options = {});

  const Network& network() const { return engine_.network(); }
  const Engine& engine() const { return engine_; }
  const std::vector<double>& truth() const { return truth_; }
  const Selection& selection() const { return selection_; }
  std::uint64_t swaps() const { return swaps_; }

 private:
  struct Binding {
    std::vector<std::pair<Index, ValueSource>> inputs;
    std::vector<ValueSource> features;
  };
  Binding bind(const Network& network) const;

  Resolver resolve_proposition_;
  Resolver resolve_feature_;
  Engine engine_;
  Binding binding_;
  std::shared_ptr<const Network> pending_;
  Binding pending_binding_;
  std::vector<double> truth_;
  std::vector<double> features_;
  Selection selection_;
  std::uint64_t swaps_ = 0;
};

/// The skill instances a player needs to run `network`: one per module, named after the module,
/// of the module's skill type, with the module's params (SkillSelection names the module).
std::vector<ComponentConfig> skill_instances(const Network& network);

}  // namespace csf::dsl
