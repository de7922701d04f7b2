#pragma once
// The test kit for plugin authors: load a plugin by path, instantiate one of its components with
// parameters, put representations on its blackboard, step a simulated clock, run it, and look at
// what it provided. No simulator, no threads, no sleeps; works with any test framework.
//
//   csf::testing::PluginUnderTest plugin(HELLO_SKILL_PLUGIN);          // path from CMake
//   csf::testing::ComponentHarness h(plugin.registry(), "GoToPose", {{"k_rho", 1.0}});
//   h.put(world);                       // a representation the component requires
//   h.tick();                           // one cycle (a skill is started first)
//   EXPECT_TRUE(h.provided<csf::model::MotionCommand>());
//   EXPECT_NEAR(h.get<csf::model::MotionCommand>().v, 0.5, 1e-9);
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "csf/clock.hpp"
#include "csf/registry.hpp"

namespace csf::testing {

/// Parameter values by name, e.g. {{"k_rho", 1.0}, {"mode", "fast"}}.
using ParameterList = std::vector<std::pair<std::string, ParameterValue>>;

/// A plugin loaded from a file, with its components in a registry of their own.
class PluginUnderTest {
 public:
  /// Loads the file; throws csf::Error (with the loader's message) if it is refused.
  explicit PluginUnderTest(const std::filesystem::path& file);

  const LoadedPlugin& plugin() const { return plugin_; }
  const ComponentRegistry& registry() const { return registry_; }
  bool has_component(const std::string& name) const { return registry_.find(name) != nullptr; }
  /// The declaration of a component; throws csf::Error(unknown_component) if there is none.
  const ComponentSpec& spec(const std::string& name) const { return registry_.get(name).spec; }

 private:
  LoadedPlugin plugin_;
  ComponentRegistry registry_;
};

/// One component instance with its own blackboard and simulated clock.
class ComponentHarness {
 public:
  /// Instantiates and configures; parameters are validated exactly as in a match (csf::Error).
  ComponentHarness(const ComponentRegistry& registry, const std::string& component,
                   const ParameterList& parameters = {},
                   Duration period = std::chrono::milliseconds(100));
  ~ComponentHarness();

  /// Sets a representation the component requires (or provides, to seed last cycle's value).
  /// Throws csf::Error(access_violation) for one it does not declare: a test that feeds the
  /// wrong input should fail loudly.
  template <class T>
  T& put(const T& value) {
    require_declared(representation_id<T>());
    return blackboard_.put(value);
  }
  /// The current value of a declared representation.
  template <class T>
  const T& get() const {
    return blackboard_.get<T>();
  }
  /// Whether the component wrote T during the last tick().
  template <class T>
  bool provided() const {
    return was_provided(representation_id<T>());
  }

  /// Runs one cycle at the clock's current time, then advances the clock by one period. A skill
  /// is started before its first tick. Exceptions from the component propagate.
  void tick();
  /// Runs `n` cycles.
  void tick(int n) {
    for (int i = 0; i < n; ++i) tick();
  }
  void start();  // skills only; tick() calls it when needed
  void stop();   // skills only

  SimulatedClock& clock() { return clock_; }
  void advance(Duration d) { clock_.advance(d); }
  std::uint64_t cycle() const { return cycle_; }
  Duration period() const { return period_; }
  const Parameters& parameters() const { return instance_.parameters; }
  const ComponentSpec& spec() const { return instance_.type->spec; }
  Component& component() { return *instance_.object; }
  Blackboard& blackboard() { return blackboard_; }

 private:
  void require_declared(RepresentationId id) const;
  bool was_provided(RepresentationId id) const;
  Skill& skill();

  ComponentInstance instance_;  // before the blackboard: see csf::Player
  Blackboard blackboard_;
  SimulatedClock clock_;
  Duration period_;
  std::optional<Context> context_;
  std::uint64_t cycle_ = 0;
  bool started_ = false;
  std::vector<RepresentationId> provided_last_tick_;
};

/// Turns a ParameterList into the raw values the kernel validates.
std::vector<RawParameter> to_raw(const ParameterList& parameters);

}  // namespace csf::testing
