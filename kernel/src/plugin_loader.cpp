#include "csf/plugin_loader.hpp"

#include "component_checks.hpp"

#include <fmt/format.h>

#include <cstring>
#include <set>

namespace csf {

const char* kernel_compiler_tag() {
  return CSF_COMPILER_TAG;
}
std::uint32_t kernel_abi_version() {
  return CSF_ABI_VERSION;
}

namespace {

[[noreturn]] void refuse(const std::filesystem::path& file, ErrorCode code,
                         const std::string& why) {
  throw Error(code, fmt::format("{}: {}", file.string(), why));
}

}  // namespace

namespace detail {

std::string check_declaration(const ComponentSpec& spec, bool is_skill) {
  if (spec.name().empty()) return "a component has no name";
  if ((spec.kind() == ComponentKind::skill) != is_skill) {
    return fmt::format("component '{}' {}", spec.name(),
                       is_skill ? "derives from csf::Skill but declares another kind"
                                : "declares kind skill but does not derive from csf::Skill");
  }
  // A declaration that contradicts itself is the author's bug; say which parameter.
  std::vector<RawParameter> defaults;
  for (const auto& p : spec.parameters()) defaults.push_back({p.name, p.default_value, {}});
  std::vector<ParameterProblem> problems;
  Parameters::validate(spec.name(), spec.parameters(), defaults, problems);
  if (!problems.empty()) return "invalid default value: " + problems.front().message;
  return {};
}

}  // namespace detail

LoadedPlugin load_plugin(const std::filesystem::path& file) {
  auto library = SharedLibrary::open(file);
  void* entry = library->symbol(CSF_PLUGIN_ENTRY_SYMBOL);
  if (entry == nullptr) {
    refuse(file, ErrorCode::plugin_no_entry_point,
           fmt::format("no entry point '{}' (not a csf plugin, or CSF_PLUGIN(...) is missing)",
                       CSF_PLUGIN_ENTRY_SYMBOL));
  }
  const auto entry_fn = reinterpret_cast<csf_plugin_entry_fn>(entry);
  const csf_plugin_descriptor* d = entry_fn();
  if (d == nullptr)
    refuse(file, ErrorCode::plugin_bad_descriptor, "entry point returned no descriptor");
  if (d->magic != CSF_PLUGIN_MAGIC) {
    refuse(file, ErrorCode::plugin_bad_magic,
           fmt::format("wrong magic number {:#018x} (expected {:#018x}): not a csf plugin "
                       "descriptor",
                       d->magic, CSF_PLUGIN_MAGIC));
  }
  if (d->abi_version != CSF_ABI_VERSION) {
    refuse(file, ErrorCode::plugin_abi_mismatch,
           fmt::format("built for kernel ABI version {}, this kernel has ABI version {}; rebuild "
                       "the plugin against this csf",
                       d->abi_version, CSF_ABI_VERSION));
  }
  const char* tag = d->compiler_tag != nullptr ? d->compiler_tag : "(none)";
  if (std::strcmp(tag, CSF_COMPILER_TAG) != 0) {
    refuse(file, ErrorCode::plugin_compiler_mismatch,
           fmt::format("built with compiler tag '{}', this kernel with '{}'; rebuild the plugin "
                       "with the kernel's compiler and standard library",
                       tag, CSF_COMPILER_TAG));
  }
  if (d->descriptor_size < sizeof(csf_plugin_descriptor) || d->plugin_name == nullptr ||
      d->plugin_version == nullptr || (d->component_count > 0 && d->components == nullptr)) {
    refuse(file, ErrorCode::plugin_bad_descriptor,
           "malformed descriptor (size, name or components)");
  }

  LoadedPlugin plugin;
  plugin.file = file;
  plugin.name = d->plugin_name;
  plugin.version = d->plugin_version;
  plugin.compiler_tag = tag;
  plugin.abi_version = d->abi_version;
  plugin.library = library;
  std::set<std::string> names;
  for (std::size_t i = 0; i < d->component_count; ++i) {
    const ComponentFactory* factory = d->components[i];
    if (factory == nullptr || factory->describe == nullptr || factory->create == nullptr) {
      refuse(file, ErrorCode::plugin_bad_descriptor,
             fmt::format("component #{} has no factory", i));
    }
    ComponentType type;
    try {
      type.spec = factory->describe();
    } catch (const std::exception& e) {
      refuse(file, ErrorCode::plugin_bad_descriptor,
             fmt::format("component #{} could not describe itself: {}", i, e.what()));
    }
    const std::string& name = type.spec.name();
    if (name.empty())
      refuse(file, ErrorCode::plugin_bad_descriptor, fmt::format("component #{} has no name", i));
    if (!names.insert(name).second) {
      refuse(file, ErrorCode::duplicate_component,
             fmt::format("component name '{}' is registered twice in this plugin", name));
    }
    if (const std::string problem = detail::check_declaration(type.spec, factory->is_skill);
        !problem.empty()) {
      refuse(file, ErrorCode::plugin_bad_descriptor, problem);
    }
    type.factory = factory;
    type.library = library;
    type.plugin_name = plugin.name;
    type.plugin_version = plugin.version;
    type.plugin_file = file;
    plugin.components.push_back(std::move(type));
  }
  return plugin;
}

}  // namespace csf
