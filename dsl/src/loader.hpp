#pragma once
// Loading a file and, recursively, its imports (paths relative to the importing file). Import
// problems (missing, unreadable, cycles, a network in an imported file) are E006.
#include <filesystem>
#include <vector>

#include "csf/dsl/ast.hpp"
#include "csf/dsl/diagnostics.hpp"

namespace csf::dsl {

struct LoadedFiles {
  std::vector<ast::File> files;  // [0] is the main file
  /// Declaration order: every file after the files it imports, the main file last.
  std::vector<std::size_t> order;
};

/// `main` is already parsed; its imports are resolved against `directory`.
LoadedFiles load_imports(ast::File main, const std::filesystem::path& directory, Diagnostics& diagnostics);

/// Reads a whole file; false if it cannot be read.
bool read_text(const std::filesystem::path& file, std::string& text);

}  // namespace csf::dsl
