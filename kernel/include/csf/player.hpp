#pragma once
// One player: its component instances, their schedule, its blackboard, and the skill stage.
//
// Non-skill components run every cycle in schedule order. Skills form one stage: the player
// reads csf::model::SkillSelection (written by action selection or by the host) and runs the
// skill instance of that name only, calling stop()/start() when the selection changes; before
// it runs, the representations skills provide (the motion command) are reset to their defaults,
// so a skill sets what it wants and nothing stale is repeated. A component that throws is reported
// with its name and message, its writes of this cycle are forgotten (Context::updated<T>() is false
// for its readers, who still run), and the next cycle runs it again. A skill that throws is
// stopped and its outputs are reset to the defaults: the robot stops.
#include <cstdint>
#include <string>
#include <vector>

#include "csf/blackboard.hpp"
#include "csf/cycle_stages.hpp"
#include "csf/export.hpp"
#include "csf/registry.hpp"

namespace csf {

struct ComponentConfig {
  std::string type;                      // registered component name
  std::vector<RawParameter> parameters;  // validated against the type's declaration
  // The instance's name: what SkillSelection names, what reports say. Empty: the type. Lets one
  // skill type run as several instances with different parameters (one per network module).
  std::string name = {};
  const std::string& instance_name() const { return name.empty() ? type : name; }
};

struct PlayerSetup {
  std::string name;
  std::vector<ComponentConfig> components;  // kinds other than skill
  std::vector<ComponentConfig> skills;      // kind skill; selected by instance name
  std::vector<std::string> inputs;          // representations the host writes (by name)
};

struct ComponentFailure {
  std::string component;
  std::string message;
};

/// Where a player's cycles spend their time (steady clock around each tick; start/stop of a
/// skill count to it).
struct ComponentTiming {
  std::string component;  // instance name
  std::uint64_t runs = 0;
  std::int64_t total_ns = 0;
  CycleStage stage = CycleStage::strategy;  // csf::cycle_stages() of the player's components
  double mean_us() const { return runs ? static_cast<double>(total_ns) / 1e3 / runs : 0.0; }
};

struct CycleReport {
  std::uint64_t cycle = 0;
  TimePoint time{};
  std::string skill;  // the skill that ran, empty if none
  std::vector<ComponentFailure> failures;
  bool ok() const { return failures.empty(); }
};

class CSF_API Player {
 public:
  /// Instantiates, configures and schedules. Throws csf::Error naming the player and the problem
  /// (unknown component, bad parameters, a kind in the wrong list, missing/duplicate provider,
  /// cycle, unknown input).
  Player(const ComponentRegistry& registry, const PlayerSetup& setup);
  ~Player();
  Player(const Player&) = delete;
  Player& operator=(const Player&) = delete;

  CycleReport run_cycle(TimePoint now, Duration period);

  const std::string& name() const { return name_; }
  Blackboard& blackboard() { return blackboard_; }
  const Blackboard& blackboard() const { return blackboard_; }
  /// Component names in the order they run ("<skills>" marks the skill stage).
  std::vector<std::string> schedule() const;
  /// The skill instances' names, in setup order.
  std::vector<std::string> skill_names() const;
  const std::string& active_skill() const;
  std::uint64_t cycles_run() const { return cycle_; }
  /// Per component (schedule order) and then per skill instance: runs, time so far and stage.
  std::vector<ComponentTiming> timings() const;

 private:
  struct Unit;  // a scheduled component with its context
  void run_skill_stage(CycleReport& report, TimePoint now, Duration period);
  void reset_skill_outputs();

  std::string name_;
  // Declared before the blackboard: the blackboard's values are destroyed first, while the
  // libraries holding their destructors are still loaded by the component instances.
  std::vector<Unit> units_;
  std::vector<Unit> skills_;
  std::vector<std::size_t> order_;  // into units_; units_.size() stands for the skill stage
  std::vector<RepresentationRef> skill_outputs_;
  Blackboard blackboard_;
  std::size_t active_skill_ = static_cast<std::size_t>(-1);
  std::uint64_t cycle_ = 0;
};

}  // namespace csf
