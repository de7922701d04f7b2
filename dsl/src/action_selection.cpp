#include "csf/dsl/action_selection.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "csf/error.hpp"

namespace csf::dsl {

ActionSelection::ActionSelection(std::shared_ptr<const Network> network, Resolver propositions,
                                 Resolver features)
    : resolve_proposition_(std::move(propositions)),
      resolve_feature_(std::move(features)),
      engine_(network),
      binding_(bind(*network)) {
  truth_.assign(network->propositions.size(), 0.0);
  features_.assign(network->features.size(), 0.0);
}

ActionSelection::Binding ActionSelection::bind(const Network& network) const {
  Binding binding;
  std::string missing;
  for (Index p = 0; p < network.propositions.size(); ++p) {
    if (!network.propositions[p].input) continue;
    if (auto source = resolve_proposition_(network.propositions[p].name)) {
      binding.inputs.emplace_back(p, std::move(*source));
    } else {
      missing += fmt::format("{}proposition '{}'", missing.empty() ? "" : ", ",
                             network.propositions[p].name);
    }
  }
  for (const auto& name : network.features) {
    if (auto source = resolve_feature_(name)) {
      binding.features.push_back(std::move(*source));
    } else {
      missing += fmt::format("{}feature '{}'", missing.empty() ? "" : ", ", name);
    }
  }
  if (!missing.empty()) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("network '{}' ({}) reads what the world model does not provide: {}",
                            network.name, network.file, missing));
  }
  return binding;
}

void ActionSelection::replace(std::shared_ptr<const Network> network) {
  pending_binding_ = bind(*network);  // throws before anything changes
  pending_ = std::move(network);
}

CompileResult ActionSelection::reload(const std::filesystem::path& file,
                                      const CompileOptions& options) {
  CompileResult result = compile_file(file, options);
  if (!result.network) return result;
  try {
    replace(result.network);
  } catch (const Error& e) {
    result.diagnostics.error("E002", nullptr, {}, e.what());
  }
  return result;
}

const Selection& ActionSelection::decide() {
  if (pending_) {
    engine_ = Engine(std::move(pending_));
    binding_ = std::move(pending_binding_);
    pending_.reset();
    truth_.assign(engine_.network().propositions.size(), 0.0);
    features_.assign(engine_.network().features.size(), 0.0);
    selection_ = {};
    ++swaps_;
  }
  for (const auto& [index, source] : binding_.inputs)
    truth_[index] = std::clamp(source(), 0.0, 1.0);
  for (std::size_t f = 0; f < binding_.features.size(); ++f) features_[f] = binding_.features[f]();
  evaluate_propositions(engine_.network(), truth_, features_);
  const Decision decision = engine_.decide(truth_);
  if (decision.selected.empty()) {
    selection_.fresh = false;
    selection_.iteration.reset();
    return selection_;
  }
  const Network& net = engine_.network();
  selection_.modules.clear();
  for (Index k : decision.selected) {
    selection_.modules.push_back(
        {net.modules[k].name, net.modules[k].skill, &net.modules[k].parameters});
  }
  selection_.fresh = true;
  selection_.iteration = decision.iteration;
  return selection_;
}

std::vector<ComponentConfig> skill_instances(const Network& network) {
  std::vector<ComponentConfig> out;
  for (const Module& m : network.modules) out.push_back({m.skill, m.parameters, m.name});
  return out;
}

}  // namespace csf::dsl
