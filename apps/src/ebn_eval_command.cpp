// csf ebn eval: run decisions of a network on a state given as JSON, without a robot.
//   STATE.json: {"propositions": {name: value}, "features": {name: value}}
// Inputs missing from the state are 0; every feature the network reads must be given.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "csf/dsl/engine.hpp"
#include "csf/suggest.hpp"
#include "network_tools.hpp"

namespace csf::app {

namespace {

using nlohmann::json;

json module_json(const dsl::Network& net, dsl::Index k, const dsl::ModuleActivation& m) {
  return {{"name", net.modules[k].name},      {"skill", net.modules[k].skill},
          {"activation", m.activation},       {"per_goal", m.per_goal},
          {"executability", m.executability}, {"h", m.h}};
}

json names(const dsl::Network& net, const std::vector<dsl::Index>& modules) {
  json out = json::array();
  for (auto k : modules) out.push_back(net.modules[k].name);
  return out;
}

json thresholds_json(const dsl::Network& net, const std::vector<double>& thresholds) {
  json out = json::object();
  for (std::size_t r = 0; r < thresholds.size(); ++r) out[net.resources[r].name] = thresholds[r];
  return out;
}

// Reads the state into truth and feature vectors; returns an error message or "".
std::string read_state(const json& state, const dsl::Network& net, std::vector<double>& truth,
                       std::vector<double>& features) {
  if (!state.is_object())
    return "the state must be a JSON object with \"propositions\" and \"features\"";
  for (const auto& [key, value] : state.items()) {
    if (key != "propositions" && key != "features") {
      return fmt::format("unknown key \"{}\" in the state{}", key,
                         did_you_mean(key, {"propositions", "features"}));
    }
    if (!value.is_object()) return fmt::format("\"{}\" must be an object of name: number", key);
  }
  truth.assign(net.propositions.size(), 0.0);
  std::vector<std::string> input_names;
  for (const auto& p : net.propositions) input_names.push_back(p.name);
  if (state.contains("propositions")) {
    for (const auto& [name, value] : state["propositions"].items()) {
      const dsl::Index i = net.find_proposition(name);
      if (i == dsl::kNotFound) {
        return fmt::format("the network has no proposition '{}'{}", name,
                           did_you_mean(name, input_names));
      }
      if (!net.propositions[i].input) {
        return fmt::format("proposition '{}' is derived: give the features it is computed from",
                           name);
      }
      if (!value.is_number() && !value.is_boolean())
        return fmt::format("proposition '{}' must be a number in [0, 1]", name);
      const double v = value.is_boolean() ? (value.get<bool>() ? 1.0 : 0.0) : value.get<double>();
      if (!(v >= 0.0 && v <= 1.0))
        return fmt::format("proposition '{}' = {} is outside [0, 1]", name, v);
      truth[i] = v;
    }
  }
  features.assign(net.features.size(), std::nan(""));
  if (state.contains("features")) {
    for (const auto& [name, value] : state["features"].items()) {
      auto it = std::find(net.features.begin(), net.features.end(), name);
      if (it == net.features.end()) continue;  // a feature this network does not read
      if (!value.is_number()) return fmt::format("feature '{}' must be a number (SI units)", name);
      features[static_cast<std::size_t>(it - net.features.begin())] = value.get<double>();
    }
  }
  std::string missing;
  for (std::size_t f = 0; f < features.size(); ++f) {
    if (std::isnan(features[f])) missing += (missing.empty() ? "" : ", ") + net.features[f];
  }
  if (!missing.empty()) return "the state lacks features the network reads: " + missing;
  return {};
}

}  // namespace

int ebn_eval_command(const EbnEvalOptions& options) {
  int status = 0;
  const auto network = compile_for_tool(options.file, status);
  if (!network) return status;
  std::ifstream in(options.state);
  if (!in) {
    fmt::print(stderr, "error: {}: cannot open the state file\n", options.state.string());
    return 2;
  }
  json state;
  try {
    state = json::parse(in);
  } catch (const json::parse_error& e) {
    fmt::print(stderr, "error: {}: not valid JSON: {}\n", options.state.string(), e.what());
    return 1;
  }
  std::vector<double> truth, features;
  if (const std::string problem = read_state(state, *network, truth, features); !problem.empty()) {
    fmt::print(stderr, "error: {}: {}\n", options.state.string(), problem);
    return 1;
  }
  dsl::evaluate_propositions(*network, truth, features);

  dsl::Engine engine(network);
  engine.set_tracing(options.trace);
  json decisions = json::array();
  dsl::Decision last;
  for (int i = 0; i < options.decisions; ++i) {
    last = engine.decide(truth);
    decisions.push_back({{"selected", names(*network, last.selected)},
                         {"iteration", last.iteration ? json(*last.iteration) : json(nullptr)}});
  }
  json out{{"network", network->name}};
  out["goals"] = json::array();
  for (std::size_t g = 0; g < network->goals.size(); ++g) {
    out["goals"].push_back(
        {{"name", network->goals[g].name}, {"motivation", engine.motivations()[g]}});
  }
  out["propositions"] = json::object();
  for (std::size_t p = 0; p < network->propositions.size(); ++p)
    out["propositions"][network->propositions[p].name] = truth[p];
  out["modules"] = json::array();
  for (dsl::Index k = 0; k < network->modules.size(); ++k)
    out["modules"].push_back(module_json(*network, k, engine.modules()[k]));
  out["selected"] = names(*network, last.selected);
  out["iteration"] = last.iteration ? json(*last.iteration) : json(nullptr);
  out["theta"] = last.thresholds.empty() ? json(nullptr) : json(last.thresholds[0]);
  out["thresholds"] = thresholds_json(*network, last.thresholds);
  if (options.decisions > 1) out["decisions"] = decisions;
  if (options.trace) {
    out["trace"] = json::array();
    for (const auto& it : last.trace) {
      json modules = json::array();
      for (dsl::Index k = 0; k < it.modules.size(); ++k)
        modules.push_back(module_json(*network, k, it.modules[k]));
      out["trace"].push_back(
          {{"iteration", it.iteration},
           {"theta", it.thresholds.empty() ? json(nullptr) : json(it.thresholds[0])},
           {"thresholds", thresholds_json(*network, it.thresholds)},
           {"modules", modules},
           {"executed", names(*network, it.executed)}});
    }
  }
  std::cout << out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  return 0;
}

}  // namespace csf::app
