// csf plugins: every component of every plugin on the search path, and every refused file.
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "csf/registry.hpp"

namespace csf::app {

namespace {

std::string join_representations(const std::vector<RepresentationRef>& refs) {
  std::string text;
  for (const auto& r : refs) text += (text.empty() ? "" : ", ") + representation_name(r.id);
  return text.empty() ? "-" : text;
}

nlohmann::json to_json(const ParameterValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

nlohmann::json parameter_json(const ParameterSpec& p) {
  nlohmann::json j{
      {"name", p.name}, {"type", to_string(p.type)},    {"default", to_json(p.default_value)},
      {"unit", p.unit}, {"description", p.description}, {"allowed", p.allowed()}};
  j["min"] = p.min ? nlohmann::json(*p.min) : nlohmann::json(nullptr);
  j["max"] = p.max ? nlohmann::json(*p.max) : nlohmann::json(nullptr);
  if (p.type == ParameterType::enumeration) j["choices"] = p.choices;
  return j;
}

nlohmann::json component_json(const ComponentType& c) {
  nlohmann::json j{{"name", c.spec.name()},
                   {"kind", to_string(c.spec.kind())},
                   {"summary", c.spec.summary()},
                   {"plugin", c.plugin_name},
                   {"plugin_version", c.plugin_version},
                   {"file", c.plugin_file.string()},
                   {"parameters", nlohmann::json::array()},
                   {"requires", nlohmann::json::array()},
                   {"provides", nlohmann::json::array()}};
  for (const auto& p : c.spec.parameters()) j["parameters"].push_back(parameter_json(p));
  for (const auto& r : c.spec.required()) j["requires"].push_back(representation_name(r.id));
  for (const auto& r : c.spec.provided()) j["provides"].push_back(representation_name(r.id));
  return j;
}

void print_text(const std::vector<std::filesystem::path>& path, const ComponentRegistry& registry,
                const std::vector<PluginError>& errors) {
  std::string searched;
  for (const auto& p : path) searched += (searched.empty() ? "" : ":") + p.string();
  fmt::print("Search path: {}\n", searched.empty() ? "(empty)" : searched);
  if (registry.plugins().empty()) fmt::print("No plugins found.\n");
  for (const auto& plugin : registry.plugins()) {
    fmt::print("\nplugin {} {}  ({})\n", plugin.name, plugin.version, plugin.file.string());
    for (const auto& c : plugin.components) {
      fmt::print("  {} [{}]{}{}\n", c.spec.name(), to_string(c.spec.kind()),
                 c.spec.summary().empty() ? "" : " — ", c.spec.summary());
      for (const auto& p : c.spec.parameters()) {
        fmt::print("    param {}: {} = {}; allowed {}{}{}\n", p.name, to_string(p.type),
                   to_string(p.default_value), p.allowed(), p.description.empty() ? "" : " — ",
                   p.description);
      }
      fmt::print("    requires: {}\n    provides: {}\n", join_representations(c.spec.required()),
                 join_representations(c.spec.provided()));
    }
  }
  if (!errors.empty()) {
    fmt::print(stderr, "\n{} file(s) refused:\n", errors.size());
    for (const auto& e : errors) fmt::print(stderr, "  error: {}\n", e.message);
  }
}

}  // namespace

int plugins_command(const PluginsOptions& options) {
  const auto path = plugin_search_path(options.paths, options.defaults);
  ComponentRegistry registry;
  const auto errors = registry.load_all(path);
  if (options.format == OutputFormat::json) {
    nlohmann::json out{{"search_path", nlohmann::json::array()},
                       {"plugins", nlohmann::json::array()},
                       {"errors", nlohmann::json::array()}};
    for (const auto& p : path) out["search_path"].push_back(p.string());
    for (const auto& plugin : registry.plugins()) {
      nlohmann::json pj{{"name", plugin.name},
                        {"version", plugin.version},
                        {"file", plugin.file.string()},
                        {"abi_version", plugin.abi_version},
                        {"compiler_tag", plugin.compiler_tag},
                        {"components", nlohmann::json::array()}};
      for (const auto& c : plugin.components) pj["components"].push_back(component_json(c));
      out["plugins"].push_back(pj);
    }
    for (const auto& e : errors) {
      out["errors"].push_back(
          {{"file", e.file.string()}, {"code", to_string(e.code)}, {"message", e.message}});
    }
    std::cout << out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } else {
    print_text(path, registry, errors);
  }
  // A search-path entry that does not exist is an I/O problem (2); a refused plugin is bad input
  // (1).
  for (const auto& e : errors) {
    if (e.code == ErrorCode::io) return 2;
  }
  return errors.empty() ? 0 : 1;
}

}  // namespace csf::app
