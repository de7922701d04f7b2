#include "network_tools.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "csf/dsl/compiler.hpp"

namespace csf::app {

bool load_plugins_for_checks(ComponentRegistry& registry,
                             const std::vector<std::filesystem::path>& dirs) {
  const auto errors = registry.load_all(plugin_search_path(dirs, false));
  for (const auto& e : errors) fmt::print(stderr, "error: {}\n", e.message);
  return errors.empty();
}

dsl::RenderOptions terminal_render_options(int fd) {
  const bool tty = ::isatty(fd) != 0;
  return {tty, tty && std::getenv("NO_COLOR") == nullptr};
}

std::shared_ptr<const dsl::Network> compile_for_tool(const std::filesystem::path& file,
                                                     int& exit_status) {
  dsl::CompileResult result = dsl::compile_file(file);
  const dsl::RenderOptions render = terminal_render_options(STDERR_FILENO);
  for (const auto& d : result.diagnostics.items()) {
    if (d.severity == dsl::Severity::error) std::cerr << dsl::render(d, render);
  }
  if (!result.network) {
    bool io = false;
    for (const auto& d : result.diagnostics.items())
      io = io || (d.code == "E006" && d.file == nullptr);
    if (!io && !result.diagnostics.has_errors()) {
      fmt::print(stderr, "error: {} declares no network\n", file.string());
    }
    exit_status = io ? 2 : 1;
    return nullptr;
  }
  exit_status = 0;
  return result.network;
}

}  // namespace csf::app
