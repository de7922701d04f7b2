#pragma once
// Kernel configuration in TOML (format: docs/config.md). Parsing collects every problem with
// its file:line:column; check_config() then checks the players against the loaded components.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "csf/export.hpp"
#include "csf/parameters.hpp"
#include "csf/player.hpp"
#include "csf/transport.hpp"

namespace csf {

struct ConfigProblem {
  SourceLocation where;
  std::string message;
};

struct LinkOverride {
  Address from;
  Address to;
  LinkModel model;
  SourceLocation where;
};

struct PlayerConfig {
  PlayerSetup setup;
  model::TeamId team = 0;
  model::PlayerId number = 1;
  SourceLocation where;
};

struct KernelConfig {
  std::filesystem::path file;  // empty when parsed from a string
  Duration cycle_period = std::chrono::milliseconds(100);
  bool wall_clock = false;
  std::uint64_t seed = 1;
  std::string log_level = "info";
  std::vector<std::filesystem::path> plugin_path;  // resolved against the file's directory
  LinkModel default_link;
  std::vector<LinkOverride> links;
  std::vector<PlayerConfig> players;
};

struct ParsedConfig {
  KernelConfig config;
  std::vector<ConfigProblem> problems;  // empty: the file is valid as far as TOML and keys go
  bool ok() const { return problems.empty(); }
};

/// Reads a file; throws csf::Error(io) if it cannot be read. Syntax errors, unknown keys and
/// wrong value types are problems, not exceptions.
CSF_API ParsedConfig parse_config_file(const std::filesystem::path& file);
CSF_API ParsedConfig parse_config_string(std::string_view text, const std::string& source_name,
                                         const std::filesystem::path& base_dir = {});

/// Checks each player against the registry: components known, parameters valid (all problems,
/// each at the line that set the value), schedule complete. Returns the problems.
CSF_API std::vector<ConfigProblem> check_config(const KernelConfig& config,
                                                const ComponentRegistry& registry);

/// Applies the configuration's [logging] level to the csf logger (a command's --log-level, given
/// explicitly, is applied after this and wins).
CSF_API void apply_logging(const KernelConfig& config);

/// "file:line:col: error: message".
CSF_API std::string format_problem(const ConfigProblem& problem);

}  // namespace csf
