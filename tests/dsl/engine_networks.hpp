#pragma once
// Behavior networks built by hand for the engine tests, without the compiler: a small builder
// that resolves names, and EBN.md's worked example.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "csf/dsl/network.hpp"

namespace csf::dsl::testing {

struct EffectSpec {
  std::string literal;  // "p" or "not p"
  double expectation = 0.0;
};

struct UseSpec {
  std::string resource;
  std::int64_t units = 1;
};

class NetworkBuilder {
 public:
  NetworkBuilder() { network_.resources.push_back({"body", 1}); }

  EngineParameters& parameters() { return network_.parameters; }

  NetworkBuilder& proposition(std::string name) {
    network_.propositions.push_back({std::move(name), true, {}});
    return *this;
  }

  NetworkBuilder& resource(const std::string& name, std::int64_t units) {
    if (name == "body") {
      network_.resources[0].units = units;
    } else {
      network_.resources.push_back({name, units});
    }
    return *this;
  }

  NetworkBuilder& goal(std::string name, const std::string& condition, double importance = 1.0,
                       const std::vector<std::string>& relevance = {}) {
    network_.goals.push_back(
        {std::move(name), literal(condition), importance, literals(relevance)});
    return *this;
  }

  /// A module without `uses` uses body 1, as the compiler would make it.
  NetworkBuilder& module(std::string name, const std::vector<std::string>& pre,
                         const std::vector<EffectSpec>& effects,
                         const std::vector<UseSpec>& uses = {{"body", 1}}) {
    Module m;
    m.skill = name;
    m.name = std::move(name);
    m.preconditions = literals(pre);
    for (const EffectSpec& e : effects) m.effects.push_back({literal(e.literal), e.expectation});
    for (const UseSpec& u : uses) m.uses.push_back({resource_index(u.resource), u.units});
    network_.modules.push_back(std::move(m));
    return *this;
  }

  /// The network with its links built.
  std::shared_ptr<Network> build() const {
    auto network = std::make_shared<Network>(network_);
    build_links(*network);
    return network;
  }

  Literal literal(const std::string& text) const {
    const bool negated = text.rfind("not ", 0) == 0;
    const std::string name = negated ? text.substr(4) : text;
    const Index p = network_.find_proposition(name);
    if (p == kNotFound) throw std::invalid_argument("unknown proposition " + name);
    return {p, negated};
  }

 private:
  std::vector<Literal> literals(const std::vector<std::string>& texts) const {
    std::vector<Literal> out;
    for (const std::string& t : texts) out.push_back(literal(t));
    return out;
  }

  Index resource_index(const std::string& name) const {
    for (std::size_t r = 0; r < network_.resources.size(); ++r) {
      if (network_.resources[r].name == name) return static_cast<Index>(r);
    }
    throw std::invalid_argument("unknown resource " + name);
  }

  Network network_;
};

/// EBN.md's worked example. Propositions in order ballClose, haveBall, ballInOppGoal,
/// inShootRange; modules GoToBall, GetBall, Dribble, Shoot; goals score, keepBall.
inline NetworkBuilder worked_example_builder(Transfer transfer = Transfer::identity) {
  NetworkBuilder b;
  b.parameters().transfer = transfer;
  b.proposition("ballClose").proposition("haveBall").proposition("ballInOppGoal");
  b.proposition("inShootRange");
  b.goal("score", "ballInOppGoal", 1.0);
  b.goal("keepBall", "haveBall", 0.5, {"not inShootRange"});
  b.module("GoToBall", {"not haveBall"}, {{"ballClose", 0.9}});
  b.module("GetBall", {"ballClose", "not haveBall"}, {{"haveBall", 0.8}});
  b.module("Dribble", {"haveBall"}, {{"inShootRange", 0.7}});
  b.module("Shoot", {"haveBall", "inShootRange"}, {{"ballInOppGoal", 0.6}, {"not haveBall", 1.0}});
  return b;
}

inline std::shared_ptr<Network> worked_example(Transfer transfer = Transfer::identity) {
  return worked_example_builder(transfer).build();
}

inline std::vector<double> worked_example_truth() {
  return {0.6, 0.2, 0.0, 0.5};
}

}  // namespace csf::dsl::testing
