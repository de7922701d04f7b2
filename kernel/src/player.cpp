#include "csf/player.hpp"

#include <fmt/format.h>

#include <chrono>
#include <optional>
#include <set>

#include "csf/log.hpp"
#include "csf/model/motion.hpp"
#include "csf/schedule.hpp"

namespace csf {

struct Player::Unit {
  ComponentInstance instance;
  std::string name;        // the instance's (ComponentConfig::instance_name())
  std::uint64_t runs = 0;  // ticks (timings())
  std::int64_t total_ns = 0;
  std::optional<Context> context;           // bound once the blackboard has every slot
  CycleStage stage = CycleStage::strategy;  // set once every component is instantiated
  const ComponentSpec& spec() const { return instance.type->spec; }
};

namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);
const std::string kSkillStage = "<skills>";

// Runs `fn`, turning any exception into a failure of `component` in the report.
template <class Fn>
bool guarded(CycleReport& report, const std::string& player, const std::string& component,
             Fn&& fn) {
  try {
    fn();
    return true;
  } catch (const std::exception& e) {
    report.failures.push_back({component, e.what()});
  } catch (...) {
    report.failures.push_back({component, "unknown exception (not derived from std::exception)"});
  }
  log::get().error("player {}: component '{}' failed in cycle {}: {}", player, component,
                   report.cycle, report.failures.back().message);
  return false;
}

}  // namespace

Player::Player(const ComponentRegistry& registry, const PlayerSetup& setup) : name_(setup.name) {
  auto fail = [&](const Error& e) -> Error {
    return Error(e.code(), fmt::format("player '{}': {}", name_, e.what()));
  };
  try {
    for (const auto& c : setup.components) {
      ComponentInstance instance = registry.instantiate(c.type, c.parameters);
      if (instance.type->spec.kind() == ComponentKind::skill) {
        throw Error(ErrorCode::config_invalid,
                    fmt::format("'{}' is a skill; list it under skills, not components", c.type));
      }
      units_.push_back(Unit{std::move(instance), c.instance_name(), 0, 0, std::nullopt});
    }
    std::set<std::string> skill_instances;
    for (const auto& c : setup.skills) {
      ComponentInstance instance = registry.instantiate(c.type, c.parameters);
      if (instance.type->spec.kind() != ComponentKind::skill) {
        throw Error(ErrorCode::config_invalid,
                    fmt::format("'{}' is a {} component, not a skill; list it under components",
                                c.type, to_string(instance.type->spec.kind())));
      }
      if (!skill_instances.insert(c.instance_name()).second) {
        throw Error(ErrorCode::config_invalid,
                    fmt::format("two skills are named '{}'; give each instance its own name",
                                c.instance_name()));
      }
      skills_.push_back(Unit{std::move(instance), c.instance_name(), 0, 0, std::nullopt});
    }

    // The schedule: every component, plus the skill stage as one node that requires the
    // selection and what any skill requires, and provides what any skill provides.
    std::vector<ScheduleNode> nodes;
    for (const auto& u : units_) {
      ScheduleNode node{u.name, u.spec().kind(), {}, {}};
      for (const auto& r : u.spec().required()) node.required.push_back(r.id);
      for (const auto& r : u.spec().provided()) node.provided.push_back(r.id);
      nodes.push_back(std::move(node));
    }
    if (!skills_.empty()) {
      ScheduleNode stage{kSkillStage, ComponentKind::skill, {}, {}};
      std::set<RepresentationId> required, provided;
      required.insert(representation_id<model::SkillSelection>());
      for (const auto& s : skills_) {
        for (const auto& r : s.spec().required()) required.insert(r.id);
        for (const auto& r : s.spec().provided()) {
          if (provided.insert(r.id).second) skill_outputs_.push_back(r);
        }
      }
      stage.required.assign(required.begin(), required.end());
      stage.provided.assign(provided.begin(), provided.end());
      nodes.push_back(std::move(stage));
    }
    std::vector<RepresentationId> inputs;
    for (const auto& name : setup.inputs) {
      const RepresentationId id = find_representation(name);
      if (id == kNoRepresentation) {
        throw Error(ErrorCode::config_invalid,
                    fmt::format("unknown input representation '{}'", name));
      }
      inputs.push_back(id);
    }
    order_ = build_schedule(nodes, inputs);
    std::vector<const ComponentSpec*> specs;
    for (auto* list : {&units_, &skills_}) {
      for (const auto& u : *list) specs.push_back(&u.spec());
    }
    const auto stages = cycle_stages(specs);
    std::size_t k = 0;
    for (auto* list : {&units_, &skills_}) {
      for (auto& u : *list) u.stage = stages[k++];
    }
  } catch (const Error& e) {
    throw fail(e);
  }

  // Every slot, then a context per component bound to it.
  blackboard_.ensure(RepresentationRef::of<model::SkillSelection>());
  for (auto* list : {&units_, &skills_}) {
    for (const auto& u : *list) {
      for (const auto& r : u.spec().required()) blackboard_.ensure(r);
      for (const auto& r : u.spec().provided()) blackboard_.ensure(r);
    }
  }
  for (auto* list : {&units_, &skills_}) {
    for (auto& u : *list) u.context.emplace(blackboard_, u.spec(), TimePoint{}, Duration{}, 0);
  }
}

Player::~Player() = default;

std::vector<std::string> Player::schedule() const {
  std::vector<std::string> names;
  for (std::size_t i : order_) names.push_back(i < units_.size() ? units_[i].name : kSkillStage);
  return names;
}

std::vector<ComponentTiming> Player::timings() const {
  std::vector<ComponentTiming> out;
  for (std::size_t i : order_) {
    if (i < units_.size()) {
      out.push_back({units_[i].name, units_[i].runs, units_[i].total_ns, units_[i].stage});
    }
  }
  for (const auto& s : skills_) out.push_back({s.name, s.runs, s.total_ns, s.stage});
  return out;
}

std::vector<std::string> Player::skill_names() const {
  std::vector<std::string> names;
  for (const auto& s : skills_) names.push_back(s.name);
  return names;
}

const std::string& Player::active_skill() const {
  static const std::string none;
  return active_skill_ == kNone ? none : skills_[active_skill_].name;
}

CycleReport Player::run_cycle(TimePoint now, Duration period) {
  CycleReport report;
  report.cycle = cycle_;
  report.time = now;
  for (std::size_t i : order_) {
    if (i == units_.size()) {
      run_skill_stage(report, now, period);
      continue;
    }
    Unit& u = units_[i];
    u.context->set_time(now, period, cycle_);
    const auto began = std::chrono::steady_clock::now();
    const bool ok = guarded(report, name_, u.name, [&] { u.instance.object->tick(*u.context); });
    u.total_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::steady_clock::now() - began)
                      .count();
    ++u.runs;
    if (!ok) {
      // Its outputs may be half-written: readers must not take them for this cycle's.
      for (const auto& r : u.spec().provided()) blackboard_.clear_stamp(r.id);
    }
  }
  ++cycle_;
  // What the host writes between cycles counts as written in the next one.
  blackboard_.begin_cycle(cycle_);
  return report;
}

void Player::reset_skill_outputs() {
  for (const auto& r : skill_outputs_) {
    void* fresh = r.ops->create();
    r.ops->copy(blackboard_.get(r.id), fresh);
    r.ops->destroy(fresh);
    blackboard_.mark_written(r.id);
  }
}

void Player::run_skill_stage(CycleReport& report, TimePoint now, Duration period) {
  const std::string& wanted = blackboard_.get<model::SkillSelection>().skill;
  std::size_t next = kNone;
  if (!wanted.empty()) {
    for (std::size_t s = 0; s < skills_.size(); ++s) {
      if (skills_[s].name == wanted) next = s;
    }
    if (next == kNone) {
      report.failures.push_back(
          {kSkillStage,
           fmt::format("selected skill '{}' is not one of this player's skills", wanted)});
      log::get().error("player {}: {}", name_, report.failures.back().message);
    }
  }
  auto skill = [&](std::size_t s) -> Skill& {
    return static_cast<Skill&>(*skills_[s].instance.object);
  };
  auto context = [&](std::size_t s) -> Context& {
    skills_[s].context->set_time(now, period, cycle_);
    return *skills_[s].context;
  };
  if (next != active_skill_ && active_skill_ != kNone) {
    const std::size_t old = active_skill_;
    active_skill_ = kNone;
    guarded(report, name_, skills_[old].name, [&] { skill(old).stop(context(old)); });
  }
  // Every cycle starts from the defaults (a stopped robot, no kick): a skill sets what it wants,
  // and nothing another skill set earlier, or this one set last cycle, is repeated by accident.
  reset_skill_outputs();
  if (next == kNone) return;
  const std::string& name = skills_[next].name;
  if (active_skill_ != next) {
    if (!guarded(report, name_, name, [&] { skill(next).start(context(next)); })) {
      reset_skill_outputs();
      return;
    }
    active_skill_ = next;
  }
  report.skill = name;
  const auto began = std::chrono::steady_clock::now();
  const bool ticked = guarded(report, name_, name, [&] { skill(next).tick(context(next)); });
  skills_[next].total_ns +=
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - began)
          .count();
  ++skills_[next].runs;
  if (!ticked) {
    // Stop the failed skill; selecting it again restarts it.
    active_skill_ = kNone;
    guarded(report, name_, name, [&] { skill(next).stop(context(next)); });
    reset_skill_outputs();
  }
}

}  // namespace csf
