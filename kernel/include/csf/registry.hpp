#pragma once
// The component registry: every component type known to this process, by unique name, from
// loaded plugins or registered in-process (tests, mocks). Creating an instance validates its
// parameters and keeps the plugin library loaded for the instance's lifetime.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "csf/export.hpp"
#include "csf/plugin_loader.hpp"

namespace csf {

/// Deletes a component with its own (plugin) code, then releases the library that code is in.
struct CSF_API ComponentDeleter {
  std::shared_ptr<SharedLibrary> library;
  void operator()(Component* component) const noexcept;
};
using ComponentPtr = std::unique_ptr<Component, ComponentDeleter>;

/// A configured component instance.
struct ComponentInstance {
  std::shared_ptr<const ComponentType> type;  // shared: an instance may outlive its registry
  ComponentPtr object;
  Parameters parameters;
};

class CSF_API ComponentRegistry {
 public:
  ComponentRegistry() = default;
  ComponentRegistry(const ComponentRegistry&) = delete;
  ComponentRegistry& operator=(const ComponentRegistry&) = delete;

  /// Adds every component of a loaded plugin. A name already known is refused with an error
  /// naming both files; the other components of the plugin are still added, and the error is
  /// returned (empty vector = all added).
  std::vector<PluginError> add(const LoadedPlugin& plugin);

  /// Loads every candidate file of the search path; returns what was refused.
  std::vector<PluginError> load_all(const std::vector<std::filesystem::path>& search_path);

  /// Registers a component type compiled into this process (tests and mocks, BT.CPP style).
  template <class T>
  void add_builtin(std::string origin = "builtin") {
    add_builtin(*detail::factory_of<T>(), std::move(origin));
  }
  void add_builtin(const ComponentFactory& factory, std::string origin);

  const ComponentType* find(const std::string& name) const;
  /// Like find() but throws csf::Error(unknown_component) with a "did you mean" suggestion.
  const ComponentType& get(const std::string& name) const;
  std::vector<const ComponentType*> types() const;
  const std::vector<LoadedPlugin>& plugins() const { return plugins_; }

  /// Instantiates and configures a component; parameters are validated first (csf::Error with
  /// every problem). A component whose configure() throws is reported the same way.
  ComponentInstance instantiate(const std::string& name,
                                const std::vector<RawParameter>& raw) const;

 private:
  std::string add_type(ComponentType type);  // returns an error message or ""
  std::vector<LoadedPlugin> plugins_;
  std::map<std::string, std::shared_ptr<const ComponentType>> types_;
};

}  // namespace csf
