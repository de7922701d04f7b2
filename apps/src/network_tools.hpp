#pragma once
// What the network subcommands share: loading plugins for E007 checks, terminal detection.
#include <filesystem>
#include <vector>

#include "csf/dsl/diagnostics.hpp"
#include "csf/dsl/network.hpp"
#include "csf/registry.hpp"

namespace csf::app {

/// Loads every plugin in `dirs` (only these); prints refused files to stderr; false if any was.
bool load_plugins_for_checks(ComponentRegistry& registry, const std::vector<std::filesystem::path>& dirs);

/// Caret excerpts and colour when `fd` is a terminal (colour unless NO_COLOR is set).
dsl::RenderOptions terminal_render_options(int fd);

/// Compiles a network for a tool command; prints the diagnostics to stderr. Null on errors.
std::shared_ptr<const dsl::Network> compile_for_tool(const std::filesystem::path& file, int& exit_status);

}  // namespace csf::app
