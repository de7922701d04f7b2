#include "csf/testing/harness.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace csf::testing {

std::vector<RawParameter> to_raw(const ParameterList& parameters) {
  std::vector<RawParameter> raw;
  for (const auto& [name, value] : parameters) raw.push_back({name, value, {}});
  return raw;
}

PluginUnderTest::PluginUnderTest(const std::filesystem::path& file) : plugin_(load_plugin(file)) {
  const auto refused = registry_.add(plugin_);
  if (!refused.empty()) throw Error(refused.front().code, refused.front().message);
}

ComponentHarness::ComponentHarness(const ComponentRegistry& registry, const std::string& component,
                                   const ParameterList& parameters, Duration period)
    : instance_(registry.instantiate(component, to_raw(parameters))), period_(period) {
  for (const auto& r : spec().required()) blackboard_.ensure(r);
  for (const auto& r : spec().provided()) blackboard_.ensure(r);
  context_.emplace(blackboard_, spec(), clock_.now(), period_, cycle_);
}

bool ComponentHarness::was_provided(RepresentationId id) const {
  return std::find(provided_last_tick_.begin(), provided_last_tick_.end(), id) !=
         provided_last_tick_.end();
}

ComponentHarness::~ComponentHarness() {
  if (started_) {
    try {
      stop();
    } catch (...) {
      // A destructor must not throw; a test that cares calls stop() itself.
    }
  }
}

void ComponentHarness::require_declared(RepresentationId id) const {
  for (const auto* list : {&spec().required(), &spec().provided()}) {
    for (const auto& r : *list) {
      if (r.id == id) return;
    }
  }
  throw Error(ErrorCode::access_violation,
              fmt::format("component '{}' neither requires nor provides '{}'", spec().name(),
                          representation_name(id)));
}

Skill& ComponentHarness::skill() {
  if (spec().kind() != ComponentKind::skill) {
    throw Error(ErrorCode::config_invalid, fmt::format("component '{}' is a {}, not a skill",
                                                       spec().name(), to_string(spec().kind())));
  }
  return static_cast<Skill&>(*instance_.object);
}

void ComponentHarness::start() {
  context_->set_time(clock_.now(), period_, cycle_);
  skill().start(*context_);
  started_ = true;
}

void ComponentHarness::stop() {
  context_->set_time(clock_.now(), period_, cycle_);
  started_ = false;
  skill().stop(*context_);
}

void ComponentHarness::tick() {
  // As in a player: what put() wrote since the last tick counts as written in this cycle
  // (Context::updated<T>() sees it), but not as provided by the component.
  provided_last_tick_.clear();
  for (const auto& r : spec().provided()) blackboard_.clear_stamp(r.id);
  if (spec().kind() == ComponentKind::skill && !started_) start();
  context_->set_time(clock_.now(), period_, cycle_);
  instance_.object->tick(*context_);
  for (const auto& r : spec().provided()) {
    if (blackboard_.written_this_cycle(r.id)) provided_last_tick_.push_back(r.id);
  }
  ++cycle_;
  blackboard_.begin_cycle(cycle_);
  clock_.advance(period_);
}

}  // namespace csf::testing
