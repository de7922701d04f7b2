// Warnings from the link graph (DSL.md W101–W104).
#include <fmt/format.h>

#include "checker.hpp"

namespace csf::dsl {

void analyse_links(const Network& network, const Origins& origins, Diagnostics& diagnostics) {
  const std::size_t modules = network.modules.size();

  // W101: a proposition of this file that nothing reads.
  for (Index p = 0; p < network.propositions.size(); ++p) {
    const auto& where = origins.propositions[p];
    if (where.main_file && !origins.proposition_used[p]) {
      diagnostics.warning("W101", where.file, where.range,
                          fmt::format("proposition '{}' is never used", network.propositions[p].name));
    }
  }

  // W102: modules without a path of goal and successor links from any goal.
  std::vector<bool> reached(modules, false);
  std::vector<Index> frontier;
  for (Index k = 0; k < modules; ++k) {
    if (network.goal_link_begin[k] != network.goal_link_begin[k + 1]) {
      reached[k] = true;
      frontier.push_back(k);
    }
  }
  // Activation flows from a module j to k over a link into k whose source is j.
  std::vector<std::vector<Index>> successors_of(modules);
  for (Index k = 0; k < modules; ++k) {
    for (Index l = network.module_link_begin[k]; l < network.module_link_begin[k + 1]; ++l) {
      if (!network.module_links[l].conflictor) successors_of[network.module_links[l].source].push_back(k);
    }
  }
  while (!frontier.empty()) {
    const Index j = frontier.back();
    frontier.pop_back();
    for (Index k : successors_of[j]) {
      if (!reached[k]) {
        reached[k] = true;
        frontier.push_back(k);
      }
    }
  }
  for (Index k = 0; k < modules; ++k) {
    if (!reached[k]) {
      diagnostics.warning("W102", origins.modules[k].file, origins.modules[k].range,
                          fmt::format("module '{}' can receive no activation from any goal (no chain of effects "
                                      "leads to a goal condition)",
                                      network.modules[k].name));
    }
  }

  // W103: a goal whose condition no module has as an effect.
  for (Index g = 0; g < network.goals.size(); ++g) {
    bool achieved = false;
    for (const auto& m : network.modules) {
      for (const auto& e : m.effects) achieved = achieved || e.literal == network.goals[g].condition;
    }
    if (!achieved) {
      diagnostics.warning("W103", origins.goals[g].file, origins.goals[g].range,
                          fmt::format("no module has goal '{}''s condition as an effect", network.goals[g].name));
    }
  }

  // W104: a precondition that nothing can change: neither the world (an input, or a derived
  // proposition over inputs or features) nor any module's effect.
  for (Index k = 0; k < modules; ++k) {
    const auto& pre = network.modules[k].preconditions;
    for (std::size_t i = 0; i < pre.size(); ++i) {
      const Index p = pre[i].proposition;
      if (!origins.proposition_constant[p]) continue;
      bool effect = false;
      for (const auto& m : network.modules) {
        for (const auto& e : m.effects) effect = effect || e.literal.proposition == p;
      }
      if (!effect) {
        const auto& where = origins.preconditions[k][i];
        diagnostics.warning("W104", where.file, where.range,
                            fmt::format("precondition '{}' of module '{}' can never change: it depends on no "
                                        "input or feature and is no module's effect",
                                        network.propositions[p].name, network.modules[k].name));
      }
    }
  }
}

}  // namespace csf::dsl
