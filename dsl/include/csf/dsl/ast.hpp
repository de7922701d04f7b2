#pragma once
// The syntax tree of one `.ebn` file, exactly as written (names unresolved, numbers with their
// units). Every node keeps its source range; comments are kept beside the tree for `csf fmt`.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "csf/dsl/source.hpp"

namespace csf::dsl::ast {

struct Name {
  std::string text;  // may be dotted in expressions: ball.distance
  SourceRange range;
};

enum class Dimension : std::uint8_t { none, length, angle, time, speed, angular_speed };
const char* to_string(Dimension d);

struct Number {
  double value = 0.0;  // in SI (m, rad, s); deg converted to rad
  std::string text;    // the digits as written, without unit
  std::string unit;    // as written; empty if none
  Dimension dimension = Dimension::none;
  bool integer = false;  // written without '.' or exponent
  SourceRange range;
};

struct Literal {
  bool negated = false;
  Name name;
  SourceRange range;
};

/// A value in a params block: number, string, true/false, or identifier (enumerations).
struct Value {
  enum class Kind : std::uint8_t { number, string, boolean, identifier } kind = Kind::number;
  Number number;
  std::string text;  // string contents (unescaped) or identifier
  bool boolean = false;
  SourceRange range;
};

struct Assignment {
  Name name;
  Value value;
  SourceRange range;
};

struct ParamsBlock {
  std::vector<Assignment> assignments;
  SourceRange range;
};

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct Expr {
  enum class Kind : std::uint8_t { number, name, call, negate, conjunction, disjunction, compare } kind;
  Number number;             // number
  Name name;                 // name; call: the function
  std::string op;            // compare: "<", "<=", ">", ">="
  std::vector<ExprPtr> args;  // call arguments; operands
  SourceRange range;
};

struct Proposition {
  Name name;
  ExprPtr definition;  // null for an input
  SourceRange range;
};

struct Resource {
  Name name;
  std::int64_t units = 1;
  SourceRange units_range;
  SourceRange range;
};

struct Goal {
  Name name;
  std::optional<Literal> condition;
  bool has_relevance = false;
  std::vector<Literal> relevance;
  std::optional<Number> importance;
  std::vector<SourceRange> field_ranges;  // every field, in order (duplicates are reported)
  std::vector<std::string> field_names;
  SourceRange range;
};

struct Effect {
  Literal literal;
  Number expectation;
  SourceRange range;
};

struct Use {
  Name resource;
  std::int64_t units = 1;
  SourceRange units_range;
};

struct Module {
  Name name;
  std::optional<Name> skill;
  bool has_pre = false;
  std::vector<Literal> pre;
  std::vector<Effect> effects;
  bool has_uses = false;
  std::vector<Use> uses;
  std::optional<ParamsBlock> params;
  std::vector<SourceRange> field_ranges;
  std::vector<std::string> field_names;  // "skill", "pre", "effect", "uses", "params" in order
  SourceRange range;
};

using Member = std::variant<ParamsBlock, Resource, Proposition, Goal, Module>;

struct Network {
  Name name;
  std::vector<Member> members;
  SourceRange range;
};

struct Import {
  std::string path;  // as written
  SourceRange range;
};

using Item = std::variant<Import, Proposition, Resource, Network>;

struct Comment {
  std::string text;  // including '#' or '//'
  SourceRange range;
};

struct File {
  SourceFilePtr source;
  std::vector<Item> items;
  std::vector<Comment> comments;
  bool complete = true;  // false when a syntax error was recovered from
};

}  // namespace csf::dsl::ast
