#pragma once
// The five stages of one player cycle (docs/kernel.md "Cycle stages", after the paper):
// sensors, filters, strategy, action selection, the selected skill. Which stage a component is
// in is derived from what it already declares — its kind and what it requires and provides — so
// that time can be summed per stage for any set of components, user plugins included, without a
// list of names and without another field in the plugin ABI.
#include <array>
#include <cstddef>
#include <vector>

#include "csf/component.hpp"
#include "csf/export.hpp"

namespace csf {

/// In the order a cycle runs them.
enum class CycleStage { sensors, filters, strategy, action_selection, skill };
inline constexpr std::size_t kCycleStageCount = 5;
inline constexpr std::array<CycleStage, kCycleStageCount> kCycleStages{
    CycleStage::sensors, CycleStage::filters, CycleStage::strategy, CycleStage::action_selection,
    CycleStage::skill};
/// "sensors", "filters", "strategy", "action_selection", "skill".
CSF_API const char* to_string(CycleStage stage);

/// The stage of each of one player's components (same order as `specs`, skills included):
///  - kind sensor → sensors, filter → filters, skill → skill: the kind says it;
///  - a component providing csf.model.SkillSelection (a decider) → action_selection; so does a
///    strategy or other component whose outputs are all read, inside the player, only by
///    deciders (and by at least one): it computes the decision's inputs, as SoccerInputs
///    computes the network's propositions. One step only: what feeds those inputs is strategy;
///  - every other strategy or other component → strategy (role utilities, negotiation, ...).
/// A component whose outputs only the host reads (an outbox) stays with its kind.
CSF_API std::vector<CycleStage> cycle_stages(const std::vector<const ComponentSpec*>& specs);

}  // namespace csf
