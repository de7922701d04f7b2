#pragma once
// Writing a plugin: one CSF_PLUGIN per shared library, one CSF_COMPONENT per component.
//
//   // my_plugin.cpp
//   #include <csf/plugin.hpp>
//   CSF_PLUGIN("my_skills", "1.2.0");
//
//   // go_to_pose.cpp
//   #include <csf/plugin.hpp>
//   class GoToPose : public csf::Skill { ... static csf::ComponentSpec describe(); ... };
//   CSF_COMPONENT(GoToPose);
//
// The library exports exactly one C symbol, csf_plugin_entry, returning a csf_plugin_descriptor.
// The loader checks magic, ABI version and compiler tag before touching anything C++ in it.
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "csf/abi.hpp"
#include "csf/component.hpp"

namespace csf {

/// How the kernel learns about and creates one component type of a plugin.
struct ComponentFactory {
  ComponentSpec (*describe)();
  Component* (*create)();
  bool is_skill;
};

namespace detail {
// One list per shared object: hidden visibility keeps the dynamic linker from merging the lists
// of several plugins (or of a plugin and the executable) into one.
__attribute__((visibility("hidden"))) inline std::vector<const ComponentFactory*>&
local_component_factories() {
  static std::vector<const ComponentFactory*> factories;
  return factories;
}

template <class T>
const ComponentFactory* factory_of() {
  static_assert(std::is_base_of_v<Component, T>, "a component derives from csf::Component");
  static const ComponentFactory factory{
      []() -> ComponentSpec { return T::describe(); },
      []() -> Component* { return new T(); },
      std::is_base_of_v<Skill, T>,
  };
  return &factory;
}

template <class T>
struct ComponentRegistration {
  ComponentRegistration() { local_component_factories().push_back(factory_of<T>()); }
};
}  // namespace detail
}  // namespace csf

extern "C" {
/// Layout fixed forever up to and including compiler_tag: the loader reads those fields from a
/// plugin of any version. The rest is valid only when abi_version and compiler_tag match.
struct csf_plugin_descriptor {
  std::uint64_t magic;
  std::uint32_t abi_version;
  std::uint32_t descriptor_size;
  const char* compiler_tag;
  const char* plugin_name;
  const char* plugin_version;
  std::size_t component_count;
  const csf::ComponentFactory* const* components;
};
typedef const csf_plugin_descriptor* (*csf_plugin_entry_fn)(void);
}

#define CSF_PLUGIN_ENTRY_SYMBOL "csf_plugin_entry"

#define CSF_PLUGIN(Name, Version)                                                                  \
  extern "C" __attribute__((visibility("default"))) const csf_plugin_descriptor* csf_plugin_entry( \
      void) {                                                                                      \
    static const csf_plugin_descriptor descriptor{                                                 \
        CSF_PLUGIN_MAGIC,                                                                          \
        CSF_ABI_VERSION,                                                                           \
        sizeof(csf_plugin_descriptor),                                                             \
        CSF_COMPILER_TAG,                                                                          \
        Name,                                                                                      \
        Version,                                                                                   \
        ::csf::detail::local_component_factories().size(),                                         \
        ::csf::detail::local_component_factories().data()};                                        \
    return &descriptor;                                                                            \
  }                                                                                                \
  static_assert(true, "CSF_PLUGIN needs a semicolon")

#define CSF_COMPONENT_CONCAT_IMPL(a, b) a##b
#define CSF_COMPONENT_CONCAT(a, b) CSF_COMPONENT_CONCAT_IMPL(a, b)
#define CSF_COMPONENT(Type)                                              \
  namespace {                                                            \
  const ::csf::detail::ComponentRegistration<Type> CSF_COMPONENT_CONCAT( \
      csf_component_registration_, __LINE__){};                          \
  }                                                                      \
  static_assert(true, "CSF_COMPONENT needs a semicolon")
