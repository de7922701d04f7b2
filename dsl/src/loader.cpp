#include "loader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "csf/dsl/parser.hpp"

namespace csf::dsl {

bool read_text(const std::filesystem::path& file, std::string& text) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return false;
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  std::stringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return static_cast<bool>(in) || in.eof();
}

namespace {

class Loader {
 public:
  Loader(LoadedFiles& out, Diagnostics& diagnostics) : out_(out), diagnostics_(diagnostics) {}

  void visit(std::size_t index, const std::filesystem::path& directory, const std::string& key) {
    stack_.push_back(key);
    // Copy what is needed: out_.files grows while imports load.
    std::vector<ast::Import> imports;
    for (const auto& item : out_.files[index].items) {
      if (const auto* import = std::get_if<ast::Import>(&item)) imports.push_back(*import);
    }
    const SourceFilePtr source = out_.files[index].source;
    for (const auto& import : imports) {
      const std::filesystem::path path = directory / import.path;
      std::error_code ec;
      std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
      if (ec) canonical = path.lexically_normal();
      const std::string import_key = canonical.string();
      if (auto cycle = std::find(stack_.begin(), stack_.end(), import_key); cycle != stack_.end()) {
        std::string chain;
        for (auto it = cycle; it != stack_.end(); ++it) chain += std::filesystem::path(*it).filename().string() + " -> ";
        chain += canonical.filename().string();
        diagnostics_.error("E006", source, import.range, fmt::format("import cycle: {}", chain));
        continue;
      }
      if (loaded_.count(import_key)) continue;
      std::string text;
      if (!read_text(path, text)) {
        diagnostics_.error("E006", source, import.range,
                           fmt::format("cannot read imported file '{}' ({})", import.path,
                                       std::filesystem::exists(path, ec) ? "unreadable" : "no such file"));
        continue;
      }
      // Messages name an imported file the way the importer's directory plus the path reads.
      auto file_source = std::make_shared<SourceFile>(path.lexically_normal().string(), std::move(text));
      ast::File file = parse(file_source, diagnostics_);
      for (const auto& item : file.items) {
        if (const auto* network = std::get_if<ast::Network>(&item)) {
          diagnostics_.error("E006", file_source, network->name.range,
                             fmt::format("imported file '{}' defines a network; an imported file may "
                                         "only declare propositions and resources",
                                         import.path));
        }
      }
      const std::size_t child = out_.files.size();
      out_.files.push_back(std::move(file));
      loaded_[import_key] = child;
      visit(child, path.parent_path(), import_key);
    }
    stack_.pop_back();
    out_.order.push_back(index);
  }

 private:
  LoadedFiles& out_;
  Diagnostics& diagnostics_;
  std::map<std::string, std::size_t> loaded_;
  std::vector<std::string> stack_;
};

}  // namespace

LoadedFiles load_imports(ast::File main, const std::filesystem::path& directory, Diagnostics& diagnostics) {
  LoadedFiles out;
  std::error_code ec;
  const std::string key = std::filesystem::weakly_canonical(
                              directory / std::filesystem::path(main.source->name()).filename(), ec)
                              .string();
  out.files.push_back(std::move(main));
  Loader(out, diagnostics).visit(0, directory, key);
  return out;
}

}  // namespace csf::dsl
