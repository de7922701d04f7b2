#include "csf/registry.hpp"

#include <fmt/format.h>

#include "component_checks.hpp"
#include "csf/log.hpp"
#include "csf/suggest.hpp"

namespace csf {

void ComponentDeleter::operator()(Component* component) const noexcept {
  delete component;  // runs the plugin's destructor: the library must still be loaded here
  // `library` is released when this deleter is destroyed, after the object.
}

std::string ComponentRegistry::add_type(ComponentType type) {
  const std::string name = type.spec.name();
  if (auto it = types_.find(name); it != types_.end()) {
    const auto& first = it->second->plugin_file;
    const std::string origin = first.empty() ? it->second->plugin_name : first.string();
    const std::string self =
        type.plugin_file.empty() ? type.plugin_name : type.plugin_file.string();
    return fmt::format("{}: component '{}' is already provided by {}", self, name, origin);
  }
  types_.emplace(name, std::make_shared<const ComponentType>(std::move(type)));
  return {};
}

std::vector<PluginError> ComponentRegistry::add(const LoadedPlugin& plugin) {
  std::vector<PluginError> errors;
  LoadedPlugin accepted = plugin;  // lists only what was registered from it
  accepted.components.clear();
  for (const auto& type : plugin.components) {
    if (auto error = add_type(type); !error.empty()) {
      errors.push_back({plugin.file, ErrorCode::duplicate_component, error});
    } else {
      accepted.components.push_back(type);
    }
  }
  plugins_.push_back(std::move(accepted));
  return errors;
}

std::vector<PluginError> ComponentRegistry::load_all(
    const std::vector<std::filesystem::path>& search_path) {
  PluginCandidates candidates = find_plugin_files(search_path);
  std::vector<PluginError> errors = std::move(candidates.errors);
  for (const auto& file : candidates.files) {
    try {
      LoadedPlugin plugin = load_plugin(file);
      log::get().debug("loaded plugin {} {} from {} ({} components)", plugin.name, plugin.version,
                       file.string(), plugin.components.size());
      auto refused = add(plugin);
      errors.insert(errors.end(), refused.begin(), refused.end());
    } catch (const Error& e) {
      errors.push_back({file, e.code(), e.what()});
    }
  }
  return errors;  // the caller reports them: a command prints, a match refuses to start
}

void ComponentRegistry::add_builtin(const ComponentFactory& factory, std::string origin) {
  ComponentType type;
  type.spec = factory.describe();
  if (const std::string problem = detail::check_declaration(type.spec, factory.is_skill);
      !problem.empty()) {
    throw Error(ErrorCode::plugin_bad_descriptor, origin + ": " + problem);
  }
  type.factory = &factory;
  type.plugin_name = std::move(origin);
  type.plugin_version = "builtin";
  if (auto error = add_type(std::move(type)); !error.empty()) {
    throw Error(ErrorCode::duplicate_component, error);
  }
}

const ComponentType* ComponentRegistry::find(const std::string& name) const {
  auto it = types_.find(name);
  return it == types_.end() ? nullptr : it->second.get();
}

const ComponentType& ComponentRegistry::get(const std::string& name) const {
  if (const ComponentType* type = find(name)) return *type;
  std::vector<std::string> names;
  for (const auto& [n, t] : types_) names.push_back(n);
  throw Error(ErrorCode::unknown_component,
              fmt::format("unknown component '{}'{}", name, did_you_mean(name, names)));
}

std::vector<const ComponentType*> ComponentRegistry::types() const {
  std::vector<const ComponentType*> result;
  for (const auto& [name, type] : types_) result.push_back(type.get());
  return result;
}

ComponentInstance ComponentRegistry::instantiate(const std::string& name,
                                                 const std::vector<RawParameter>& raw) const {
  const ComponentType& type = get(name);
  ComponentInstance instance;
  instance.type = types_.at(name);
  instance.parameters = Parameters::validate_or_throw(name, type.spec.parameters(), raw);
  instance.object = ComponentPtr(type.factory->create(), ComponentDeleter{type.library});
  try {
    instance.object->configure(instance.parameters);
  } catch (const std::exception& e) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("{}: configure() failed: {}", name, e.what()));
  }
  return instance;
}

}  // namespace csf
