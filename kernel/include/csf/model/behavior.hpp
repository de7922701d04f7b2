#pragma once
// What action selection reads and what it decided. The inputs are the named numbers a behavior
// network uses: input propositions (truth values in [0, 1], e.g. ball_seen) and features (SI
// values, e.g. ball.distance; their quantities are csf::FeatureRegistry::builtin()'s). A
// provider (csf_behavior_inputs' SoccerInputs) writes every name it knows each cycle; action
// selection looks its network's inputs up by name (docs/behavior.md).
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "csf/representation.hpp"
#include "csf/time.hpp"

namespace csf::model {

struct BehaviorInputs {
  TimePoint stamp{};
  std::map<std::string, double, std::less<>> values;

  /// Sets a value; after the first cycle this allocates nothing.
  void set(std::string_view name, double value) {
    if (auto it = values.find(name); it != values.end()) {
      it->second = value;
    } else {
      values.emplace(std::string(name), value);
    }
  }
  std::optional<double> get(std::string_view name) const {
    const auto it = values.find(name);
    return it == values.end() ? std::nullopt : std::optional<double>(it->second);
  }
};

/// The module action selection runs this cycle (for the skill stage, logs and reports).
struct ActionState {
  std::string module;  // empty: none selected yet
  std::string skill;
  double activation = 0.0;     // of the module in the decision that selected it
  bool fresh = false;          // chosen by this cycle's decision (false: kept from before)
  std::uint64_t networks = 1;  // how many networks have run: 1 + successful reloads
};

}  // namespace csf::model

CSF_REPRESENTATION(csf::model::BehaviorInputs, "csf.model.BehaviorInputs");
CSF_REPRESENTATION(csf::model::ActionState, "csf.model.ActionState");
