#include "csf/dsl/compiler.hpp"

#include <fmt/format.h>

#include "checker.hpp"
#include "csf/dsl/parser.hpp"

namespace csf::dsl {

CompileResult compile_text(const std::string& text, const std::string& name,
                           const std::filesystem::path& directory, const CompileOptions& options) {
  CompileResult result;
  auto source = std::make_shared<SourceFile>(name, text);
  ast::File main = parse(source, result.diagnostics);
  LoadedFiles loaded = load_imports(std::move(main), directory, result.diagnostics);
  Origins origins;
  std::shared_ptr<Network> network;
  const bool syntax_ok = !result.diagnostics.has_errors();
  // Names and types are checked even after syntax errors (on what parsed), so one run reports
  // as much as possible; the network is only built from a clean file.
  network = check_and_build(loaded, options, result.diagnostics, origins);
  if (network && options.components) check_skills(*network, origins, *options.components, result.diagnostics);
  if (network && syntax_ok && options.warnings) analyse_links(*network, origins, result.diagnostics);
  result.diagnostics.sort();
  result.files = std::move(loaded.files);
  if (network && !result.diagnostics.has_errors()) result.network = std::move(network);
  return result;
}

CompileResult compile_file(const std::filesystem::path& file, const CompileOptions& options) {
  std::string text;
  if (!read_text(file, text)) {
    CompileResult result;
    std::error_code ec;
    result.diagnostics.error("E006", nullptr, {},
                             fmt::format("cannot read '{}' ({})", file.string(),
                                         std::filesystem::exists(file, ec) ? "unreadable" : "no such file"));
    return result;
  }
  return compile_text(text, file.string(), file.parent_path(), options);
}

}  // namespace csf::dsl
