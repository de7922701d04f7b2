#include "csf/cycle_stages.hpp"

#include "csf/model/motion.hpp"

namespace csf {

const char* to_string(CycleStage stage) {
  switch (stage) {
    case CycleStage::sensors:
      return "sensors";
    case CycleStage::filters:
      return "filters";
    case CycleStage::strategy:
      return "strategy";
    case CycleStage::action_selection:
      return "action_selection";
    case CycleStage::skill:
      return "skill";
  }
  return "?";
}

namespace {

bool provides(const ComponentSpec& spec, RepresentationId id) {
  for (const auto& r : spec.provided()) {
    if (r.id == id) return true;
  }
  return false;
}

// Whether every reader of specs[k]'s outputs (other than itself) is a decider, and there is at
// least one.
bool feeds_only_deciders(std::size_t k, const std::vector<const ComponentSpec*>& specs,
                         const std::vector<bool>& decider) {
  bool read = false;
  for (const auto& out : specs[k]->provided()) {
    for (std::size_t j = 0; j < specs.size(); ++j) {
      if (j == k) continue;
      for (const auto& in : specs[j]->required()) {
        if (in.id != out.id) continue;
        if (!decider[j]) return false;
        read = true;
      }
    }
  }
  return read;
}

}  // namespace

std::vector<CycleStage> cycle_stages(const std::vector<const ComponentSpec*>& specs) {
  const RepresentationId selection = representation_id<model::SkillSelection>();
  std::vector<CycleStage> stages;
  std::vector<bool> decider;
  for (const ComponentSpec* spec : specs) {
    decider.push_back(spec->kind() != ComponentKind::skill && provides(*spec, selection));
    switch (spec->kind()) {
      case ComponentKind::sensor:
        stages.push_back(CycleStage::sensors);
        break;
      case ComponentKind::filter:
        stages.push_back(CycleStage::filters);
        break;
      case ComponentKind::skill:
        stages.push_back(CycleStage::skill);
        break;
      case ComponentKind::strategy:
      case ComponentKind::other:
        stages.push_back(provides(*spec, selection) ? CycleStage::action_selection
                                                    : CycleStage::strategy);
        break;
    }
  }
  // One step back from the deciders only: going further would pull in the whole strategy of a
  // player whose skills read no strategy output (the keeper's: its RoleUtilities feed only
  // RoleNegotiation, whose role feeds only SoccerInputs).
  for (std::size_t k = 0; k < specs.size(); ++k) {
    if (stages[k] == CycleStage::strategy && feeds_only_deciders(k, specs, decider)) {
      stages[k] = CycleStage::action_selection;
    }
  }
  return stages;
}

}  // namespace csf
