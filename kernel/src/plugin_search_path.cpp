#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>

#include "build_paths.hpp"
#include "csf/plugin_loader.hpp"
#include "kernel_location.hpp"

namespace csf {

std::vector<std::filesystem::path> plugin_search_path(
    const std::vector<std::filesystem::path>& explicit_dirs, bool include_defaults) {
  std::vector<std::filesystem::path> path = explicit_dirs;
  if (const char* env = std::getenv("CSF_PLUGIN_PATH"); env != nullptr && *env != '\0') {
    std::stringstream parts(env);
    for (std::string part; std::getline(parts, part, ':');) {
      if (!part.empty()) path.emplace_back(part);
    }
  }
  if (include_defaults) {
    std::error_code ec;
    // The build tree's plugins, when this kernel was loaded from that build tree.
    const std::filesystem::path build_dir = CSF_BUILD_PLUGIN_DIR;
    const std::filesystem::path lib_dir = detail::kernel_library_dir();
    // Only the kernel library of the build tree itself searches there, not an installed copy.
    if (detail::is_build_tree_kernel_dir(lib_dir) && std::filesystem::is_directory(build_dir, ec)) {
      path.push_back(build_dir);
    }
    // <prefix>/lib/csf/plugins beside an installed kernel.
    if (!lib_dir.empty()) {
      const auto installed = lib_dir / "csf" / "plugins";
      if (std::filesystem::is_directory(installed, ec)) path.push_back(installed);
    }
  }
  // Keep the first occurrence of each directory.
  std::vector<std::filesystem::path> unique;
  std::set<std::filesystem::path> seen;
  for (const auto& p : path) {
    std::error_code ec;
    auto canonical = std::filesystem::weakly_canonical(p, ec);
    if (ec) canonical = p;
    if (seen.insert(canonical).second) unique.push_back(p);
  }
  return unique;
}

PluginCandidates find_plugin_files(const std::vector<std::filesystem::path>& entries) {
  PluginCandidates result;
  std::set<std::filesystem::path> seen;
  auto add = [&](const std::filesystem::path& file) {
    std::error_code ec;
    auto canonical = std::filesystem::weakly_canonical(file, ec);
    if (ec) canonical = file;
    if (seen.insert(canonical).second) result.files.push_back(file);
  };
  for (const auto& entry : entries) {
    std::error_code ec;
    if (std::filesystem::is_directory(entry, ec)) {
      std::vector<std::filesystem::path> files;
      for (const auto& f : std::filesystem::directory_iterator(entry, ec)) {
        if (f.path().extension() == ".so") files.push_back(f.path());
      }
      if (ec) {
        result.errors.push_back(
            {entry, ErrorCode::io,
             fmt::format("{}: cannot list directory: {}", entry.string(), ec.message())});
      }
      std::sort(files.begin(), files.end());
      for (const auto& f : files) add(f);
    } else if (std::filesystem::exists(entry, ec)) {
      add(entry);
    } else {
      result.errors.push_back(
          {entry, ErrorCode::io, fmt::format("{}: no such file or directory", entry.string())});
    }
  }
  return result;
}

}  // namespace csf
