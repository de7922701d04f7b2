// csf config check FILE: TOML syntax, keys and types, then plugins, components, parameters and
// each player's schedule. Every problem is printed as file:line:col: error: message.
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "csf/config.hpp"
#include "csf/registry.hpp"

namespace csf::app {

int config_check_command(const ConfigCheckOptions& options) {
  ParsedConfig parsed;
  try {
    parsed = parse_config_file(options.file);
  } catch (const Error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  }
  std::vector<ConfigProblem> problems = parsed.problems;
  std::size_t plugin_count = 0;
  if (parsed.ok()) {
    std::vector<std::filesystem::path> dirs = options.plugin_paths;
    dirs.insert(dirs.end(), parsed.config.plugin_path.begin(), parsed.config.plugin_path.end());
    ComponentRegistry registry;
    for (const auto& e : registry.load_all(plugin_search_path(dirs))) {
      problems.push_back({{}, e.message});
    }
    plugin_count = registry.plugins().size();
    const auto found = check_config(parsed.config, registry);
    problems.insert(problems.end(), found.begin(), found.end());
  }
  if (options.format == OutputFormat::json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& p : problems) {
      out.push_back({{"file", p.where.file.empty() ? options.file.string() : p.where.file},
                     {"line", p.where.line},
                     {"column", p.where.column},
                     {"severity", "error"},
                     {"message", p.message}});
    }
    std::cout << out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } else {
    for (const auto& p : problems) fmt::print(stderr, "{}\n", format_problem(p));
    if (problems.empty()) {
      fmt::print("{}: ok ({} players, {} plugins)\n", options.file.string(),
                 parsed.config.players.size(), plugin_count);
    }
  }
  return problems.empty() ? 0 : 1;
}

}  // namespace csf::app
