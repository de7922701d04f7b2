// Properties of the engine over random networks and random states (rapidcheck): declaration
// order does not matter, activations stay bounded, inexecutable modules never run, and a reset
// engine replays exactly.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "csf/dsl/engine.hpp"
#include "csf/dsl/network.hpp"

namespace csf::dsl {
namespace {

// rapidcheck scales integer ranges by its size parameter (size 0: always the minimum); reals
// are drawn at full size so that they are spread over the range and exact ties stay unlikely.
constexpr std::int64_t kScale = std::int64_t{1} << 40;

rc::Gen<double> real_in(double lo, double hi) {
  return rc::gen::map(
      rc::gen::resize(100, rc::gen::inRange<std::int64_t>(0, kScale + 1)),
      [lo, hi](std::int64_t i) { return lo + (hi - lo) * (static_cast<double>(i) / kScale); });
}

rc::Gen<double> unit() {
  return real_in(0.0, 1.0);
}

struct Scenario {
  std::shared_ptr<Network> network;
  std::vector<std::vector<double>> truths;  // one state per decision
};

std::ostream& operator<<(std::ostream& os, const Literal& l) {
  return os << (l.negated ? "not p" : "p") << l.proposition;
}

std::ostream& operator<<(std::ostream& os, const Scenario& s) {
  const Network& n = *s.network;
  const EngineParameters& p = n.parameters;
  os << "gamma " << p.gamma << " delta " << p.delta << " beta " << p.beta << " theta " << p.theta
     << " decay " << p.theta_decay << " max_iterations " << p.max_iterations
     << (p.transfer == Transfer::sigmoid ? " sigmoid" : " identity") << "\n";
  for (const Goal& g : n.goals) {
    os << "goal " << g.name << ": " << g.condition << " importance " << g.importance
       << " relevance";
    for (const Literal& l : g.relevance) os << " " << l;
    os << "\n";
  }
  for (const Module& m : n.modules) {
    os << "module " << m.name << ": pre";
    for (const Literal& l : m.preconditions) os << " " << l;
    os << "; effects";
    for (const Effect& e : m.effects) os << " " << e.literal << " " << e.expectation;
    os << "; uses";
    for (const ResourceUse& u : m.uses) os << " r" << u.resource << " " << u.units;
    os << "\n";
  }
  for (const auto& truth : s.truths) {
    os << "state";
    for (double t : truth) os << " " << t;
    os << "\n";
  }
  return os;
}

rc::Gen<Scenario> scenarios(bool allow_sigmoid) {
  return rc::gen::exec([allow_sigmoid] {
    auto network = std::make_shared<Network>();
    Network& n = *network;
    EngineParameters& p = n.parameters;
    // γ, δ ≤ 1 and β < 1: the range in which the activation bound below holds.
    p.gamma = *unit();
    p.delta = *unit();
    p.beta = *real_in(0.0, 0.95);
    p.theta = *real_in(0.05, 1.0);
    p.theta_decay = *real_in(0.01, 0.5);
    p.max_iterations = *rc::gen::inRange(1, 11);
    if (allow_sigmoid && *rc::gen::arbitrary<bool>()) {
      p.transfer = Transfer::sigmoid;
      p.sigmoid_gain = *real_in(1.0, 10.0);
      p.sigmoid_offset = *unit();
    }

    const int propositions = *rc::gen::inRange(1, 9);
    for (int i = 0; i < propositions; ++i)
      n.propositions.push_back({"p" + std::to_string(i), true, {}});
    const auto literal = [&] {
      return Literal{*rc::gen::inRange<Index>(0, static_cast<Index>(propositions)),
                     *rc::gen::arbitrary<bool>()};
    };
    const auto literals = [&](int lo, int hi) {
      std::vector<Literal> out(static_cast<std::size_t>(*rc::gen::inRange(lo, hi + 1)));
      for (Literal& l : out) l = literal();
      return out;
    };

    const int resources = *rc::gen::inRange(1, 4);
    for (int r = 0; r < resources; ++r) {
      n.resources.push_back({r == 0 ? "body" : "r" + std::to_string(r), *rc::gen::inRange(1, 3)});
    }

    const int goals = *rc::gen::inRange(1, 4);
    for (int g = 0; g < goals; ++g) {
      n.goals.push_back({"g" + std::to_string(g), literal(), *unit(), literals(0, 2)});
    }

    const int modules = *rc::gen::inRange(1, 11);
    for (int k = 0; k < modules; ++k) {
      Module m;
      m.name = "m" + std::to_string(k);
      m.preconditions = literals(0, 3);
      const int effects = *rc::gen::inRange(1, 4);
      for (int e = 0; e < effects; ++e) m.effects.push_back({literal(), *unit()});
      const auto first = *rc::gen::inRange<Index>(0, static_cast<Index>(resources));
      m.uses.push_back({first, *rc::gen::inRange<std::int64_t>(1, 3)});
      const auto second = *rc::gen::inRange<Index>(0, static_cast<Index>(resources));
      if (second != first) m.uses.push_back({second, *rc::gen::inRange<std::int64_t>(1, 3)});
      n.modules.push_back(std::move(m));
    }
    build_links(n);

    Scenario s{network, {}};
    const int decisions = *rc::gen::inRange(1, 8);
    for (int d = 0; d < decisions; ++d) {
      std::vector<double> truth(static_cast<std::size_t>(propositions));
      for (double& t : truth) t = *unit();
      s.truths.push_back(std::move(truth));
    }
    return s;
  });
}

// Exact ties in h let the declaration order decide (EBN.md), which is the one way permuted
// networks may legitimately part ways.
bool has_h_tie(const Engine& engine) {
  const auto& m = engine.modules();
  for (std::size_t a = 0; a < m.size(); ++a) {
    for (std::size_t b = a + 1; b < m.size(); ++b) {
      if (m[a].h >= 0.01 && m[a].h == m[b].h) return true;
    }
  }
  return false;
}

RC_GTEST_PROP(EngineProperties, DeclarationOrderDoesNotChangeActivations, ()) {
  const Scenario s = *scenarios(true);
  const Network& original = *s.network;
  const std::size_t count = original.modules.size();

  // permuted.modules[i] is original.modules[order[i]].
  std::vector<Index> order(count);
  for (std::size_t i = 0; i < count; ++i) order[i] = static_cast<Index>(i);
  for (std::size_t i = 0; i + 1 < count; ++i) {
    const auto j = *rc::gen::resize(100, rc::gen::inRange(i, count));
    std::swap(order[i], order[j]);
  }
  auto permuted = std::make_shared<Network>(original);
  for (std::size_t i = 0; i < count; ++i) permuted->modules[i] = original.modules[order[i]];
  build_links(*permuted);

  Engine reference(s.network);
  Engine shuffled(permuted);
  for (const auto& truth : s.truths) {
    const Decision d1 = reference.decide(truth);
    const Decision d2 = shuffled.decide(truth);
    // Whether some module executes does not depend on order, so the iteration counts agree.
    RC_ASSERT(d1.iteration == d2.iteration);
    for (std::size_t i = 0; i < count; ++i) {
      const ModuleActivation& a = reference.modules()[order[i]];
      const ModuleActivation& b = shuffled.modules()[i];
      RC_ASSERT(std::abs(a.activation - b.activation) <= 1e-9);
      for (std::size_t g = 0; g < a.per_goal.size(); ++g) {
        RC_ASSERT(std::abs(a.per_goal[g] - b.per_goal[g]) <= 1e-9);
      }
    }
    if (reference.thresholds() != shuffled.thresholds()) {
      // Different modules executed, which only a tie allows; later decisions may then differ.
      RC_ASSERT(has_h_tie(reference));
      RC_TAG("stopped at an h tie");
      break;
    }
  }
}

RC_GTEST_PROP(EngineProperties, ActivationsStayBounded, ()) {
  // Identity transfer, γ, δ ≤ 1, c = max(γ, δ), M_g = the largest m_g seen so far. By induction
  // over iterations: every candidate is at most c·M_g in magnitude (goal links: c·m_g·ex;
  // module links: c·|a_jg|·ex·τ-factor, with |a_jg| ≤ c·M_g and every factor in [0, 1]), so
  // |a_kg| ≤ c·M_g; then |a_k| ≤ β·|a_k| + c·Σ_g M_g gives |a_k| ≤ c·Σ_g M_g / (1 − β).
  const Scenario s = *scenarios(false);
  const EngineParameters& p = s.network->parameters;
  const double c = std::max(p.gamma, p.delta);
  const std::size_t goals = s.network->goals.size();
  std::vector<double> max_motivation(goals, 0.0);

  Engine engine(s.network);
  engine.set_tracing(true);
  for (int round = 0; round < 5; ++round) {  // many decisions: the same states, five times
    for (const auto& truth : s.truths) {
      const Decision d = engine.decide(truth);
      double sum = 0.0;
      for (std::size_t g = 0; g < goals; ++g) {
        max_motivation[g] = std::max(max_motivation[g], engine.motivations()[g]);
        sum += max_motivation[g];
      }
      const double activation_bound = c * sum / (1.0 - p.beta) + 1e-9;
      for (const IterationRecord& record : d.trace) {
        for (const ModuleActivation& m : record.modules) {
          RC_ASSERT(std::abs(m.activation) <= activation_bound);
          for (std::size_t g = 0; g < goals; ++g) {
            RC_ASSERT(std::abs(m.per_goal[g]) <= c * max_motivation[g] + 1e-12);
          }
        }
      }
    }
  }
}

RC_GTEST_PROP(EngineProperties, InexecutableModuleIsNeverSelected, ()) {
  Scenario s = *scenarios(true);
  Network& n = *s.network;
  // Make one module inexecutable in every state: one of its preconditions is always false.
  const auto z = *rc::gen::inRange<Index>(0, static_cast<Index>(n.modules.size()));
  Module& doomed = n.modules[z];
  if (doomed.preconditions.empty()) {
    doomed.preconditions.push_back({0, *rc::gen::arbitrary<bool>()});
    build_links(n);
  }
  const Literal never = doomed.preconditions.front();
  for (auto& truth : s.truths) truth[never.proposition] = never.negated ? 1.0 : 0.0;

  Engine engine(s.network);
  for (int round = 0; round < 3; ++round) {
    for (const auto& truth : s.truths) {
      const Decision d = engine.decide(truth);
      RC_ASSERT(engine.modules()[z].executability == 0.0);
      RC_ASSERT(engine.modules()[z].h == 0.0);
      RC_ASSERT(std::find(d.selected.begin(), d.selected.end(), z) == d.selected.end());
      // And whatever runs met every rule of the selection pass.
      for (Index k : d.selected) {
        const ModuleActivation& m = engine.modules()[k];
        RC_ASSERT(m.executability > 0.0);
        RC_ASSERT(m.h >= 0.01);
        for (const ResourceUse& use : n.modules[k].uses) {
          RC_ASSERT(m.h >= d.thresholds[use.resource]);
        }
      }
    }
  }
}

RC_GTEST_PROP(EngineProperties, ResetThenReplayGivesTheSameDecisions, ()) {
  const Scenario s = *scenarios(true);
  Engine engine(s.network);
  const auto run = [&] {
    std::vector<Decision> decisions;
    std::vector<std::vector<double>> activations;
    for (const auto& truth : s.truths) {
      decisions.push_back(engine.decide(truth));
      std::vector<double> a;
      for (const ModuleActivation& m : engine.modules()) a.push_back(m.activation);
      activations.push_back(std::move(a));
    }
    return std::pair{decisions, activations};
  };
  const auto [first, first_activations] = run();
  engine.reset();
  const auto [second, second_activations] = run();
  RC_ASSERT(first_activations == second_activations);
  RC_ASSERT(first.size() == second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    RC_ASSERT(first[i].selected == second[i].selected);
    RC_ASSERT(first[i].iteration == second[i].iteration);
    RC_ASSERT(first[i].thresholds == second[i].thresholds);
  }
}

}  // namespace
}  // namespace csf::dsl
