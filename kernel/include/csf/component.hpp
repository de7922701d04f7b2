#pragma once
// The component model. A component declares, in code, its name, kind, parameters and the
// representations it requires and provides (B-Human style), and is then run once per cycle:
//
//   class GoToPose : public csf::Skill {
//    public:
//     static csf::ComponentSpec describe() {
//       return csf::ComponentSpec("GoToPose", csf::ComponentKind::skill)
//           .summary("Drives to a target pose with a proportional controller")
//           .parameter(csf::ParameterSpec::real("k_rho", 0.8, "1/s", "distance gain").range(0, 5))
//           .requires_<csf::model::WorldModel>()
//           .provides<csf::model::MotionCommand>();
//     }
//     void configure(const csf::Parameters& p) override { k_rho_ = p.real("k_rho"); }
//     void tick(csf::Context& ctx) override {
//       const auto& world = ctx.read<csf::model::WorldModel>();
//       auto& command = ctx.write<csf::model::MotionCommand>();
//       ...
//     }
//   };
//   CSF_COMPONENT(GoToPose);
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "csf/blackboard.hpp"
#include "csf/export.hpp"
#include "csf/parameters.hpp"
#include "csf/representation.hpp"
#include "csf/time.hpp"

namespace csf {

/// Kinds, in the order the cycle runs them when requires/provides leave a choice.
enum class ComponentKind { sensor, filter, strategy, other, skill };
CSF_API const char* to_string(ComponentKind kind);

class CSF_API ComponentSpec {
 public:
  ComponentSpec() = default;
  ComponentSpec(std::string name, ComponentKind kind) : name_(std::move(name)), kind_(kind) {}

  ComponentSpec& summary(std::string text) {
    summary_ = std::move(text);
    return *this;
  }
  ComponentSpec& parameter(ParameterSpec spec) {
    parameters_.push_back(std::move(spec));
    return *this;
  }
  // "requires" is a C++20 keyword, hence the underscore.
  template <class T>
  ComponentSpec& requires_() {
    requires_list_.push_back(RepresentationRef::of<T>());
    return *this;
  }
  template <class T>
  ComponentSpec& provides() {
    provides_list_.push_back(RepresentationRef::of<T>());
    return *this;
  }

  const std::string& name() const { return name_; }
  ComponentKind kind() const { return kind_; }
  const std::string& summary() const { return summary_; }
  const std::vector<ParameterSpec>& parameters() const { return parameters_; }
  const std::vector<RepresentationRef>& required() const { return requires_list_; }
  const std::vector<RepresentationRef>& provided() const { return provides_list_; }
  const ParameterSpec* find_parameter(std::string_view name) const;

 private:
  std::string name_;
  ComponentKind kind_ = ComponentKind::other;
  std::string summary_;
  std::vector<ParameterSpec> parameters_;
  std::vector<RepresentationRef> requires_list_;
  std::vector<RepresentationRef> provides_list_;
};

/// What a component sees while it runs: time, the cycle, and the blackboard through its
/// declaration. Reading something not required (or provided), or writing something not
/// provided, throws csf::Error(access_violation) naming the component and the representation.
class CSF_API Context {
 public:
  Context(Blackboard& blackboard, const ComponentSpec& spec, TimePoint now, Duration period,
          std::uint64_t cycle);

  template <class T>
  const T& read() const {
    const RepresentationId id = representation_id<T>();
    check_read(id);
    return *static_cast<const T*>(blackboard_->get(id));
  }
  /// Marks the representation as written this cycle and returns it for writing.
  template <class T>
  T& write() {
    const RepresentationId id = representation_id<T>();
    check_write(id);
    blackboard_->mark_written(id);
    return *static_cast<T*>(blackboard_->get(id));
  }
  /// Whether a required representation was written in this cycle: by its provider, which did
  /// not fail (the player forgets the writes of a component that throws), or by the host
  /// between the last cycle and this one. Lets a filter tell fresh data from last cycle's.
  template <class T>
  bool updated() const {
    const RepresentationId id = representation_id<T>();
    check_read(id);
    return blackboard_->written_this_cycle(id);
  }

  TimePoint now() const { return now_; }
  Duration period() const { return period_; }
  std::uint64_t cycle() const { return cycle_; }
  const std::string& component() const { return spec_->name(); }

  // Re-targets the context (the player reuses one per component).
  void set_time(TimePoint now, Duration period, std::uint64_t cycle) {
    now_ = now;
    period_ = period;
    cycle_ = cycle;
  }

 private:
  void check_read(RepresentationId id) const;
  void check_write(RepresentationId id) const;
  [[noreturn]] void deny(RepresentationId id, const char* what) const;

  Blackboard* blackboard_;
  const ComponentSpec* spec_;
  std::vector<std::uint8_t> access_;  // per RepresentationId: bit 1 = read, bit 2 = write
  TimePoint now_;
  Duration period_;
  std::uint64_t cycle_;
};

/// Base of every component. configure() is called once, before the first tick, with validated
/// parameters; tick() once per cycle.
class CSF_API Component {
 public:
  virtual ~Component();
  virtual void configure(const Parameters& parameters);
  virtual void tick(Context& context) = 0;
};

/// A basic skill: started when action selection switches to it, ticked once per cycle while it
/// is selected (producing a motion command), stopped when selection switches away.
class CSF_API Skill : public Component {
 public:
  ~Skill() override;
  virtual void start(Context& context);
  virtual void stop(Context& context);
};

}  // namespace csf
