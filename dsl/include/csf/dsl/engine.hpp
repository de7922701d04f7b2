#pragma once
// The extended-behavior-network engine: exactly the semantics of shared/EBN.md (spreading with
// per-goal absmax, inertia β, identity or sigmoid transfer, executability, resources with their
// own thresholds, decisions of up to max_iterations iterations).
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "csf/dsl/network.hpp"

namespace csf::dsl {

/// Everything about one module after an iteration.
struct ModuleActivation {
  double activation = 0.0;      // a_k
  std::vector<double> per_goal;  // a_kg, one per goal
  double executability = 0.0;   // e_k
  double h = 0.0;               // a_k · e_k
};

/// The state after one iteration and its selection pass (for --trace and the GUI).
struct IterationRecord {
  int iteration = 0;  // 1-based within the decision
  std::vector<ModuleActivation> modules;
  std::vector<double> thresholds;  // θ_ρ per resource as used in this pass (before any reset)
  std::vector<Index> executed;     // modules executed in this pass
};

struct Decision {
  std::vector<Index> selected;    // modules executed, in selection order; empty: none
  std::optional<int> iteration;   // 1-based iteration of the selection; nullopt if none
  std::vector<double> thresholds;  // θ_ρ per resource in the pass that selected (or the last)
  std::vector<IterationRecord> trace;  // filled when tracing is on
};

class Engine {
 public:
  explicit Engine(std::shared_ptr<const Network> network);

  /// Activations to 0, every threshold to θ.
  void reset();

  /// One decision: τ given per proposition index (inputs and derived alike; see Evaluator for
  /// computing derived ones), then {iteration, pass} until some module executes or
  /// max_iterations passes have run. Activations and thresholds persist to the next decision.
  Decision decide(std::span<const double> truth);

  void set_tracing(bool on) { tracing_ = on; }

  const Network& network() const { return *network_; }
  const std::shared_ptr<const Network>& shared_network() const { return network_; }
  /// m_g per goal, as of the last decision.
  const std::vector<double>& motivations() const { return motivations_; }
  /// State of every module after the last iteration.
  const std::vector<ModuleActivation>& modules() const { return modules_; }
  const std::vector<double>& thresholds() const { return thresholds_; }

 private:
  // Working memory of decide(), sized in the constructor so that decide() does not allocate
  // when tracing is off.
  struct Scratch {
    std::vector<double> goal_base;    // per module and goal: absmax over goal links alone
    std::vector<double> link_weight;  // per module link: its candidate is link_weight · σ(a_jg)
    std::vector<Index> candidates;            // modules that pass every threshold they face
    std::vector<std::int64_t> free_units;     // per resource, in this pass
    std::vector<std::uint8_t> used, blocked;  // per resource: taken / blocked by θ in this pass
  };
  void prepare(std::span<const double> truth);  // what stays fixed during one decision
  void iterate();
  std::vector<Index> selection_pass(std::vector<double>& thresholds_used);

  std::shared_ptr<const Network> network_;
  bool tracing_ = false;
  std::vector<double> motivations_;
  std::vector<ModuleActivation> modules_;
  std::vector<double> previous_per_goal_;  // flattened a_kg^{t-1}, module-major
  std::vector<double> thresholds_;
  Scratch scratch_;
};

/// Evaluates derived propositions: given input truths (by proposition index) and feature
/// values (by Network::features index), fills in every derived proposition in dependency order.
void evaluate_propositions(const Network& network, std::span<double> truth,
                           std::span<const double> features);

}  // namespace csf::dsl
