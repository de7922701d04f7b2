// csf lint: check network files; diagnostics gcc-style (with a caret excerpt on a terminal) or
// as JSON. Exit 0 no errors, 1 errors (warnings too with --werror), 2 usage or I/O problems.
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "commands.hpp"
#include "csf/dsl/compiler.hpp"
#include "csf/registry.hpp"
#include "network_tools.hpp"

namespace csf::app {

int lint_command(const LintOptions& options) {
  std::optional<ComponentRegistry> registry;
  if (!options.plugin_dirs.empty()) {
    registry.emplace();
    if (!load_plugins_for_checks(*registry, options.plugin_dirs)) return 2;
  }
  dsl::CompileOptions compile;
  compile.components = registry ? &*registry : nullptr;
  std::vector<dsl::Diagnostic> all;
  bool io_problem = false;
  for (const auto& file : options.files) {
    dsl::CompileResult result = dsl::compile_file(file, compile);
    if (options.werror) result.diagnostics.promote_warnings();
    for (const auto& d : result.diagnostics.items()) {
      if (d.code == "E006" && d.file == nullptr)
        io_problem = true;  // the file itself is unreadable
      all.push_back(d);
    }
  }
  std::size_t errors = 0, warnings = 0;
  for (const auto& d : all) (d.severity == dsl::Severity::error ? errors : warnings)++;
  if (options.format == OutputFormat::json) {
    std::cout << dsl::to_json(all) << "\n";
  } else {
    const dsl::RenderOptions render = terminal_render_options(STDERR_FILENO);
    for (const auto& d : all) std::cerr << dsl::render(d, render);
    std::cerr << fmt::format("{} file{} checked: {} error{}, {} warning{}\n", options.files.size(),
                             options.files.size() == 1 ? "" : "s", errors, errors == 1 ? "" : "s",
                             warnings, warnings == 1 ? "" : "s");
  }
  if (io_problem) return 2;
  return errors > 0 ? 1 : 0;
}

}  // namespace csf::app
