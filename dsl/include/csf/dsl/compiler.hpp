#pragma once
// From `.ebn` text to a csf::dsl::Network: load the file and its imports, parse, check names,
// types and units, ranges, the skills against the plugins' declarations (when given), analyse
// the link graph for warnings, and build the immutable network.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "csf/dsl/ast.hpp"
#include "csf/dsl/diagnostics.hpp"
#include "csf/dsl/network.hpp"
#include "csf/features.hpp"

namespace csf {
class ComponentRegistry;
}

namespace csf::dsl {

struct CompileOptions {
  const FeatureRegistry* features = &FeatureRegistry::builtin();
  /// With plugins loaded (csf lint --plugins): skills and their parameters are checked (E007).
  const ComponentRegistry* components = nullptr;
  bool warnings = true;
};

struct CompileResult {
  std::shared_ptr<const Network> network;  // null if there are errors or the file has no network
  Diagnostics diagnostics;
  std::vector<ast::File> files;  // the main file first, then every import
  bool ok() const { return !diagnostics.has_errors(); }
};

/// Reads and compiles a file. An unreadable main file is reported as E006 at no position.
CompileResult compile_file(const std::filesystem::path& file, const CompileOptions& options = {});
/// Compiles text (imports are resolved against `directory`).
CompileResult compile_text(const std::string& text, const std::string& name,
                           const std::filesystem::path& directory, const CompileOptions& options = {});

}  // namespace csf::dsl
