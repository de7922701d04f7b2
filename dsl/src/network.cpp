#include "csf/dsl/network.hpp"

#include <algorithm>

namespace csf::dsl {

namespace {

template <typename T>
Index find_by_name(const std::vector<T>& items, const std::string& name) {
  auto it = std::find_if(items.begin(), items.end(), [&](const T& t) { return t.name == name; });
  return it == items.end() ? kNotFound : static_cast<Index>(it - items.begin());
}

Literal negation(Literal l) {
  return Literal{l.proposition, !l.negated};
}

}  // namespace

// Parameters are not called `name`: that is a member of Network.
Index Network::find_proposition(const std::string& key) const {
  return find_by_name(propositions, key);
}
Index Network::find_module(const std::string& key) const {
  return find_by_name(modules, key);
}
Index Network::find_goal(const std::string& key) const {
  return find_by_name(goals, key);
}

void build_links(Network& network) {
  const auto module_count = static_cast<Index>(network.modules.size());
  const auto goal_count = static_cast<Index>(network.goals.size());
  network.goal_links.clear();
  network.module_links.clear();
  network.goal_link_begin.assign(1, 0);
  network.module_link_begin.assign(1, 0);
  network.goal_link_begin.reserve(module_count + 1);
  network.module_link_begin.reserve(module_count + 1);

  // Links are stored by target module k; within k by effect, then by goal or source module
  // (then by the source's precondition), so the engine's absmax tie-breaking is reproducible.
  for (Index k = 0; k < module_count; ++k) {
    for (const Effect& effect : network.modules[k].effects) {
      for (Index g = 0; g < goal_count; ++g) {
        const Literal& condition = network.goals[g].condition;
        if (effect.literal == condition) {
          network.goal_links.push_back({g, effect.expectation, false});
        } else if (effect.literal == negation(condition)) {
          network.goal_links.push_back({g, effect.expectation, true});
        }
      }
    }
    for (const Effect& effect : network.modules[k].effects) {
      for (Index j = 0; j < module_count; ++j) {
        if (j == k) continue;  // EBN has no self-links
        for (const Literal& q : network.modules[j].preconditions) {
          if (effect.literal == q) {
            network.module_links.push_back({j, q, effect.expectation, false});
          } else if (effect.literal == negation(q)) {
            network.module_links.push_back({j, q, effect.expectation, true});
          }
        }
      }
    }
    network.goal_link_begin.push_back(static_cast<Index>(network.goal_links.size()));
    network.module_link_begin.push_back(static_cast<Index>(network.module_links.size()));
  }
}

}  // namespace csf::dsl
