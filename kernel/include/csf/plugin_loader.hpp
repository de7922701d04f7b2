#pragma once
// Finding and loading plugins. Every file that is looked at either loads or produces one
// PluginError naming the file and the reason: nothing is skipped silently.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "csf/error.hpp"
#include "csf/export.hpp"
#include "csf/plugin.hpp"

namespace csf {

/// An open shared library. Components created from it hold a shared_ptr to it, so the handle
/// is closed only when the last object it made is gone; the code stays mapped until exit
/// (RTLD_NODELETE, docs/plugins.md "Library lifetime").
class CSF_API SharedLibrary {
 public:
  /// Throws csf::Error (plugin_not_a_library / plugin_open_failed) naming the file.
  static std::shared_ptr<SharedLibrary> open(const std::filesystem::path& file);
  ~SharedLibrary();
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  /// The address of a symbol, or nullptr.
  void* symbol(const char* name) const;
  const std::filesystem::path& path() const { return path_; }

 private:
  SharedLibrary(std::filesystem::path path, void* handle)
      : path_(std::move(path)), handle_(handle) {}
  std::filesystem::path path_;
  void* handle_;
};

/// One component type offered by a loaded plugin (or registered in-process by a test).
struct ComponentType {
  ComponentSpec spec;
  const ComponentFactory* factory = nullptr;
  std::shared_ptr<SharedLibrary> library;  // null for in-process registrations
  std::string plugin_name;
  std::string plugin_version;
  std::filesystem::path plugin_file;  // empty for in-process registrations
};

/// A successfully loaded plugin and the component types it declares.
struct LoadedPlugin {
  std::filesystem::path file;
  std::string name;
  std::string version;
  std::string compiler_tag;
  std::uint32_t abi_version = 0;
  std::shared_ptr<SharedLibrary> library;
  std::vector<ComponentType> components;
};

/// A file that was refused.
struct PluginError {
  std::filesystem::path file;
  ErrorCode code;
  std::string message;  // "<file>: <reason>"
};

/// Opens one file and checks its descriptor. Throws csf::Error whose message names the file.
CSF_API LoadedPlugin load_plugin(const std::filesystem::path& file);

/// The kernel's own ABI facts, for messages and `csf --version`.
CSF_API const char* kernel_compiler_tag();
CSF_API std::uint32_t kernel_abi_version();

/// Where plugins are looked for, in order: explicit directories (command line, configuration),
/// CSF_PLUGIN_PATH (colon-separated), then the build tree's plugin directory and the installed
/// one (when they exist).
CSF_API std::vector<std::filesystem::path> plugin_search_path(
    const std::vector<std::filesystem::path>& explicit_dirs, bool include_defaults = true);

/// The shared-library candidates in a list of directories or files: every "*.so" file of a
/// directory (sorted), every file given directly. A missing entry is reported as an error.
struct PluginCandidates {
  std::vector<std::filesystem::path> files;
  std::vector<PluginError> errors;
};
CSF_API PluginCandidates find_plugin_files(const std::vector<std::filesystem::path>& entries);

}  // namespace csf
