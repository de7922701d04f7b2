#pragma once
// A compiled behavior network: immutable, names resolved to indices, links precomputed in flat
// arrays (CSR by target module), ready for csf::dsl::Engine. Produced by csf::dsl::compile()
// from a checked source file; built by hand in engine tests.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "csf/parameters.hpp"

namespace csf::dsl {

using Index = std::uint32_t;

struct Literal {
  Index proposition = 0;
  bool negated = false;
  friend bool operator==(const Literal&, const Literal&) = default;
};

/// Derived propositions are small stack programs over features and other propositions.
enum class OpCode : std::uint8_t {
  constant,     // push value
  feature,      // push features[operand]
  proposition,  // push truth[operand]
  negate,       // x -> 1 - x            ('not')
  product,      // a b -> a * b          ('and')
  sum,          // a b -> a + b - a b    ('or')
  less, less_equal, greater, greater_equal,  // a b -> 1 or 0
  ramp_up,      // x lo hi -> clamp((x - lo) / (hi - lo), 0, 1)
  ramp_down,    // x lo hi -> 1 - ramp_up
  triangle,     // x a b c
  trapezoid,    // x a b c d
  minimum, maximum,  // a b
  absolute,     // x
  clamp,        // x lo hi
};

struct Instruction {
  OpCode op = OpCode::constant;
  Index operand = 0;
  double value = 0.0;
};

struct Proposition {
  std::string name;
  bool input = true;                 // false: derived, evaluated from `program`
  std::vector<Instruction> program;  // empty for inputs
};

struct Goal {
  std::string name;
  Literal condition;
  double importance = 1.0;
  std::vector<Literal> relevance;  // conjunction; empty = always relevant
};

struct Effect {
  Literal literal;
  double expectation = 0.0;  // ex_l in [0, 1]
};

struct ResourceUse {
  Index resource = 0;
  std::int64_t units = 1;
};

struct Module {
  std::string name;
  std::string skill;
  std::vector<Literal> preconditions;
  std::vector<Effect> effects;
  std::vector<ResourceUse> uses;       // never empty: at least body 1
  std::vector<RawParameter> parameters;  // the skill's parameters from the `params` block, SI
};

struct Resource {
  std::string name;
  std::int64_t units = 1;
};

enum class Transfer : std::uint8_t { identity, sigmoid };

struct EngineParameters {
  double gamma = 0.8;
  double delta = 0.7;
  double beta = 0.5;
  double theta = 0.8;
  double theta_decay = 0.1;
  int max_iterations = 10;
  Transfer transfer = Transfer::identity;
  double sigmoid_gain = 5.0;
  double sigmoid_offset = 0.55;
};

/// A link into a module from a goal: (G) effect l of the module equals c_g, or (PG) equals
/// not c_g. Candidate value: ±factor · m_g · ex_l (factor γ or δ).
struct GoalLink {
  Index goal = 0;
  double expectation = 0.0;
  bool protected_goal = false;  // true: (PG), contributes −δ·m_g·ex
};

/// A link into a module k from another module j: (S) effect l of k equals precondition q of j,
/// or (C) effect l of k equals not q. `precondition` is q (as written in j).
struct ModuleLink {
  Index source = 0;  // j
  Literal precondition;
  double expectation = 0.0;  // ex_l of k's effect
  bool conflictor = false;
};

struct Network {
  std::string name;
  std::string file;  // the source it was compiled from
  EngineParameters parameters;
  std::vector<Proposition> propositions;  // inputs and derived
  std::vector<Index> evaluation_order;    // derived propositions, dependencies first
  std::vector<std::string> features;      // feature names used, indexed by OpCode::feature
  std::vector<Goal> goals;
  std::vector<Module> modules;
  std::vector<Resource> resources;        // resources[0] is always "body"

  // Links into module k: goal_links[goal_link_begin[k] .. goal_link_begin[k + 1]), same for
  // module links.
  std::vector<GoalLink> goal_links;
  std::vector<Index> goal_link_begin;  // size modules + 1
  std::vector<ModuleLink> module_links;
  std::vector<Index> module_link_begin;  // size modules + 1

  /// Index of a proposition/goal/module/resource by name, or -1 cast to Index.
  Index find_proposition(const std::string& name) const;
  Index find_module(const std::string& name) const;
  Index find_goal(const std::string& name) const;
};

inline constexpr Index kNotFound = static_cast<Index>(-1);

/// Builds goal_links/module_links from goals and modules per EBN.md's link table (no
/// self-links). The compiler calls it; tests that build networks by hand call it too.
void build_links(Network& network);

}  // namespace csf::dsl
