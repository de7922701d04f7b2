// The extended-behavior-network engine, exactly as shared/EBN.md defines it. decide() is on the
// control cycle's hot path: all working memory is sized in the constructor, and with tracing
// off the only allocations are the returned Decision's own vectors.
#include "csf/dsl/engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>

namespace csf::dsl {

namespace {

constexpr double kMinH = 0.01;          // EBN.md selection step 2
constexpr double kMinThreshold = 1e-5;  // EBN.md selection step 4

// EBN.md: a module that names no resources uses `body 1` (resources[0]). The compiler always
// fills `uses`; this keeps hand-built networks honest too.
constexpr ResourceUse kImplicitBody{0, 1};

std::span<const ResourceUse> uses_of(const Module& m) {
  if (m.uses.empty()) return {&kImplicitBody, 1};
  return m.uses;
}

double tau(std::span<const double> truth, Literal l) {
  const double t = truth[l.proposition];
  return l.negated ? 1.0 - t : t;
}

double conjunction(std::span<const double> truth, const std::vector<Literal>& literals) {
  double product = 1.0;
  for (const Literal& l : literals) product *= tau(truth, l);
  return product;
}

// Per-goal absmax: a candidate replaces the current value only if strictly larger in magnitude,
// so on equal magnitudes the earlier link (goal links, then module links, in build order) wins.
void absmax(double& current, double candidate) {
  if (std::abs(candidate) > std::abs(current)) current = candidate;
}

[[noreturn]] void invalid(const std::string& what) {
  throw std::invalid_argument("csf::dsl::Engine: " + what);
}

// Checked once, so that decide() can index without checks. The compiler's networks pass; this
// is for hand-built ones.
void validate(const Network& net) {
  const std::size_t modules = net.modules.size();
  const auto check = [&](bool ok, const std::string& what) {
    if (!ok) invalid("network '" + net.name + "': " + what);
  };
  check(net.goal_link_begin.size() == modules + 1 && net.module_link_begin.size() == modules + 1,
        "no links; call build_links() first");
  check(net.goal_link_begin.back() == net.goal_links.size() &&
            net.module_link_begin.back() == net.module_links.size() &&
            std::is_sorted(net.goal_link_begin.begin(), net.goal_link_begin.end()) &&
            std::is_sorted(net.module_link_begin.begin(), net.module_link_begin.end()),
        "link arrays do not match their begin indices");
  check(!net.resources.empty(), "no resource 'body'");
  const auto literal_ok = [&](const Literal& l) { return l.proposition < net.propositions.size(); };
  for (const Goal& g : net.goals) {
    check(
        literal_ok(g.condition) && std::all_of(g.relevance.begin(), g.relevance.end(), literal_ok),
        "goal '" + g.name + "' names a proposition index out of range");
  }
  for (const Module& m : net.modules) {
    check(std::all_of(m.preconditions.begin(), m.preconditions.end(), literal_ok),
          "module '" + m.name + "' names a proposition index out of range");
    for (const ResourceUse& use : uses_of(m)) {
      check(use.resource < net.resources.size(),
            "module '" + m.name + "' uses a resource index out of range");
    }
  }
  for (const GoalLink& link : net.goal_links) check(link.goal < net.goals.size(), "bad goal link");
  for (const ModuleLink& link : net.module_links) {
    check(link.source < modules && literal_ok(link.precondition), "bad module link");
  }
}

}  // namespace

Engine::Engine(std::shared_ptr<const Network> network) : network_(std::move(network)) {
  if (!network_) invalid("null network");
  const Network& net = *network_;
  validate(net);
  const std::size_t goals = net.goals.size();
  const std::size_t resources = net.resources.size();
  motivations_.assign(goals, 0.0);
  modules_.resize(net.modules.size());
  for (ModuleActivation& m : modules_) m.per_goal.assign(goals, 0.0);
  previous_per_goal_.assign(net.modules.size() * goals, 0.0);
  thresholds_.assign(resources, net.parameters.theta);
  scratch_.goal_base.assign(net.modules.size() * goals, 0.0);
  scratch_.link_weight.assign(net.module_links.size(), 0.0);
  scratch_.candidates.reserve(net.modules.size());
  scratch_.free_units.assign(resources, 0);
  scratch_.used.assign(resources, 0);
  scratch_.blocked.assign(resources, 0);
}

void Engine::reset() {
  for (ModuleActivation& m : modules_) {
    m.activation = 0.0;
    std::fill(m.per_goal.begin(), m.per_goal.end(), 0.0);
    m.executability = 0.0;
    m.h = 0.0;
  }
  std::fill(previous_per_goal_.begin(), previous_per_goal_.end(), 0.0);
  std::fill(thresholds_.begin(), thresholds_.end(), network_->parameters.theta);
}

Decision Engine::decide(std::span<const double> truth) {
  const Network& net = *network_;
  if (truth.size() < net.propositions.size()) {
    invalid("decide() needs one truth value per proposition of network '" + net.name + "'");
  }
  prepare(truth);
  Decision decision;
  decision.thresholds = thresholds_;  // what the caller sees if no pass runs at all
  for (int iteration = 1; iteration <= net.parameters.max_iterations; ++iteration) {
    iterate();
    std::vector<Index> executed = selection_pass(decision.thresholds);
    if (tracing_) {
      decision.trace.push_back({iteration, modules_, decision.thresholds, executed});
    }
    if (!executed.empty()) {
      decision.selected = std::move(executed);
      decision.iteration = iteration;
      break;
    }
  }
  return decision;
}

void Engine::prepare(std::span<const double> truth) {
  const Network& net = *network_;
  const EngineParameters& p = net.parameters;
  const std::size_t goals = net.goals.size();
  // τ is fixed for the whole decision, and with it motivations, executabilities, the goal-link
  // candidates and every factor of a module-link candidate except σ(a_jg^{t-1}).
  for (std::size_t g = 0; g < goals; ++g) {
    motivations_[g] = net.goals[g].importance * conjunction(truth, net.goals[g].relevance);
  }
  std::fill(scratch_.goal_base.begin(), scratch_.goal_base.end(), 0.0);
  for (std::size_t k = 0; k < net.modules.size(); ++k) {
    modules_[k].executability = conjunction(truth, net.modules[k].preconditions);
    for (Index i = net.goal_link_begin[k]; i < net.goal_link_begin[k + 1]; ++i) {
      const GoalLink& link = net.goal_links[i];
      const double factor = link.protected_goal ? -p.delta : p.gamma;
      absmax(scratch_.goal_base[k * goals + link.goal],
             factor * motivations_[link.goal] * link.expectation);
    }
  }
  for (std::size_t i = 0; i < net.module_links.size(); ++i) {
    const ModuleLink& link = net.module_links[i];
    const double q = tau(truth, link.precondition);
    // (S) spreads more the less q already holds; (C) the more q holds (k would undo it).
    scratch_.link_weight[i] =
        link.conflictor ? -p.delta * link.expectation * q : p.gamma * link.expectation * (1.0 - q);
  }
}

void Engine::iterate() {
  const Network& net = *network_;
  const EngineParameters& p = net.parameters;
  const std::size_t goals = net.goals.size();

  // previous_per_goal_ holds a^{t-1}; only σ(a^{t-1}) is read below, so transform it in place
  // (once per value instead of once per link).
  if (p.transfer == Transfer::sigmoid) {
    for (double& a : previous_per_goal_) {
      a = 1.0 / (1.0 + std::exp(p.sigmoid_gain * (p.sigmoid_offset - a)));
    }
  }
  const double* sigma = previous_per_goal_.data();
  const double* weight = scratch_.link_weight.data();

  // Goal by goal, so the running absmax stays in a register. Each absmax step depends on the
  // previous one, so the links into k are split into two contiguous halves run side by side
  // (about 20 % faster). That is exact, ties included: absmax over A then B in sequence gives
  // B's first largest candidate if it beats A's result, else A's result.
  const auto candidate = [&](Index i, std::size_t g) {
    return weight[i] * sigma[std::size_t{net.module_links[i].source} * goals + g];
  };
  for (std::size_t k = 0; k < net.modules.size(); ++k) {
    const Index begin = net.module_link_begin[k];
    const Index half = (net.module_link_begin[k + 1] - begin) / 2;
    const bool odd = (net.module_link_begin[k + 1] - begin) % 2 != 0;
    for (std::size_t g = 0; g < goals; ++g) {
      double first = scratch_.goal_base[k * goals + g];  // goal links come before module links
      double second = 0.0;
      for (Index i = 0; i < half; ++i) {
        absmax(first, candidate(begin + i, g));
        absmax(second, candidate(begin + half + i, g));
      }
      if (odd) absmax(second, candidate(begin + 2 * half, g));
      absmax(first, second);
      modules_[k].per_goal[g] = first;
    }
  }

  // Jacobi: only now, with every module done, does a^t replace a^{t-1}.
  for (std::size_t k = 0; k < net.modules.size(); ++k) {
    ModuleActivation& m = modules_[k];
    double sum = 0.0;
    for (double v : m.per_goal) sum += v;
    m.activation = p.beta * m.activation + sum;
    m.h = m.activation * m.executability;
    std::copy(m.per_goal.begin(), m.per_goal.end(), previous_per_goal_.begin() + k * goals);
  }
}

std::vector<Index> Engine::selection_pass(std::vector<double>& thresholds_used) {
  const Network& net = *network_;
  const EngineParameters& p = net.parameters;
  Scratch& s = scratch_;
  // Every check in a pass uses θ as it was when the pass began; resets and decays come after.
  std::copy(thresholds_.begin(), thresholds_.end(), thresholds_used.begin());
  for (std::size_t r = 0; r < net.resources.size(); ++r) s.free_units[r] = net.resources[r].units;
  std::fill(s.used.begin(), s.used.end(), 0);
  std::fill(s.blocked.begin(), s.blocked.end(), 0);

  // Thresholds do not depend on order, only units do: so mark every threshold block first and
  // sort just the modules that clear all their thresholds (usually none or one), instead of all.
  s.candidates.clear();
  for (std::size_t k = 0; k < net.modules.size(); ++k) {
    const double h = modules_[k].h;
    if (!(h >= kMinH)) continue;  // written so that a NaN h (from a NaN truth) is skipped too
    bool clears = true;
    for (const ResourceUse& use : uses_of(net.modules[k])) {
      if (h < thresholds_used[use.resource]) {
        s.blocked[use.resource] = 1;
        clears = false;
      }
    }
    if (clears) s.candidates.push_back(static_cast<Index>(k));
  }
  std::sort(s.candidates.begin(), s.candidates.end(), [&](Index a, Index b) {
    if (modules_[a].h != modules_[b].h) return modules_[a].h > modules_[b].h;
    return a < b;  // ties go to the module declared first
  });

  std::vector<Index> executed;
  for (Index k : s.candidates) {
    const auto uses = uses_of(net.modules[k]);
    const bool fits = std::all_of(uses.begin(), uses.end(), [&](const ResourceUse& use) {
      return use.units <= s.free_units[use.resource];
    });
    if (!fits) continue;
    for (const ResourceUse& use : uses) {
      s.free_units[use.resource] -= use.units;
      s.used[use.resource] = 1;
    }
    executed.push_back(k);
  }

  for (std::size_t r = 0; r < net.resources.size(); ++r) {
    if (s.used[r]) {
      thresholds_[r] = p.theta;
    } else if (s.blocked[r]) {
      thresholds_[r] = std::max(thresholds_[r] - p.theta_decay, kMinThreshold);
    }
  }
  return executed;
}

}  // namespace csf::dsl
