// The network's `params` block: the engine parameters of EBN.md with their ranges.
#include <fmt/format.h>

#include <map>

#include "checker.hpp"
#include "csf/suggest.hpp"

namespace csf::dsl {

namespace {

struct Setting {
  const char* name;
  double min, max;
  bool integer;
  double EngineParameters::*real;
  int EngineParameters::*whole;
};

constexpr Setting kSettings[] = {
    {"gamma", 0.0, 1.0, false, &EngineParameters::gamma, nullptr},
    {"delta", 0.0, 1.0, false, &EngineParameters::delta, nullptr},
    {"beta", 0.0, 0.999, false, &EngineParameters::beta, nullptr},
    {"theta", 1e-5, 1000.0, false, &EngineParameters::theta, nullptr},
    {"theta_decay", 0.0, 1000.0, false, &EngineParameters::theta_decay, nullptr},
    {"sigmoid_gain", 1e-3, 1000.0, false, &EngineParameters::sigmoid_gain, nullptr},
    {"sigmoid_offset", -1000.0, 1000.0, false, &EngineParameters::sigmoid_offset, nullptr},
    {"max_iterations", 1, 10000, true, nullptr, &EngineParameters::max_iterations},
};

}  // namespace

void apply_network_parameters(const std::vector<const ast::ParamsBlock*>& blocks, const SourceFilePtr& file,
                              EngineParameters& out, Diagnostics& diagnostics) {
  std::map<std::string, SourceRange> seen;
  std::vector<std::string> names{"transfer"};
  for (const auto& s : kSettings) names.emplace_back(s.name);
  for (const auto* block : blocks) {
    for (const auto& a : block->assignments) {
      const std::string& key = a.name.text;
      if (auto it = seen.find(key); it != seen.end()) {
        auto& d = diagnostics.error("E003", file, a.name.range, fmt::format("network parameter '{}' is set twice", key));
        d.notes.push_back({"first set here", file, it->second});
        continue;
      }
      seen.emplace(key, a.name.range);
      if (key == "transfer") {
        if (a.value.kind != ast::Value::Kind::identifier && a.value.kind != ast::Value::Kind::string) {
          diagnostics.error("E005", file, a.value.range, "'transfer' is identity or sigmoid");
        } else if (a.value.text == "identity" || a.value.text == "sigmoid") {
          out.transfer = a.value.text == "sigmoid" ? Transfer::sigmoid : Transfer::identity;
        } else {
          diagnostics.error("E004", file, a.value.range,
                            fmt::format("'transfer' is identity or sigmoid, not '{}'{}", a.value.text,
                                        did_you_mean(a.value.text, {"identity", "sigmoid"})));
        }
        continue;
      }
      const Setting* setting = nullptr;
      for (const auto& s : kSettings) {
        if (key == s.name) setting = &s;
      }
      if (setting == nullptr) {
        diagnostics.error("E002", file, a.name.range,
                          fmt::format("unknown network parameter '{}'{}; parameters: transfer, gamma, delta, "
                                      "beta, theta, theta_decay, max_iterations, sigmoid_gain, sigmoid_offset",
                                      key, did_you_mean(key, names)));
        continue;
      }
      if (a.value.kind != ast::Value::Kind::number || !a.value.number.unit.empty() ||
          (setting->integer && !a.value.number.integer)) {
        diagnostics.error("E005", file, a.value.range,
                          fmt::format("'{}' must be a plain {}", key, setting->integer ? "integer" : "number"));
        continue;
      }
      const double v = a.value.number.value;
      if (v < setting->min || v > setting->max) {
        diagnostics.error("E004", file, a.value.range,
                          fmt::format("'{}' = {} is out of range; allowed: [{}, {}]", key, a.value.number.text,
                                      setting->min, setting->max));
        continue;
      }
      if (setting->integer) out.*(setting->whole) = static_cast<int>(v);
      else out.*(setting->real) = v;
    }
  }
}

}  // namespace csf::dsl
