#pragma once
// The three field-player role fields of the paper (Figs. 9–11), read from one directory holding
// active.toml, strategic.toml and support.toml, and the value of a field at a position.
#include <filesystem>
#include <optional>
#include <vector>

#include "csf/fields/bound_term.hpp"
#include "csf/fields/field_definition.hpp"

namespace csf::fields {

struct RoleFields {
  FieldDefinition active, strategic, support;
  /// The definition of `role`; null for the goalkeeper and none.
  const FieldDefinition* of(model::Role role) const;
};

struct LoadedRoleFields {
  std::optional<RoleFields> fields;  // set only when there are no problems
  std::vector<ConfigProblem> problems;
  bool ok() const { return problems.empty(); }
};

/// <dir>/active.toml, strategic.toml and support.toml: the files load_role_fields reads, in
/// that order (what a `watch` polls).
std::vector<std::filesystem::path> role_field_files(const std::filesystem::path& dir);

/// Reads <dir>/active.toml, strategic.toml and support.toml. A missing file is a problem (with
/// its path), as is a file whose `role` is not the one its name says. Never throws for bad
/// content.
LoadedRoleFields load_role_fields(const std::filesystem::path& dir);

/// A field evaluated in one situation: the normalised weighted sum of its terms,
/// Σ wᵢ·gᵢ·tᵢ(p) / Σ wᵢ·gᵢ ∈ [0, 1], gᵢ the phase gate of term i. Keeps references to both
/// arguments: they must outlive it. The terms are bound to the situation once (BoundTerm).
class FieldEvaluator {
 public:
  FieldEvaluator(const FieldDefinition& definition, const Situation& situation);
  double operator()(const Eigen::Vector2d& p) const;
  /// The field at every point (xs[i], ys[j]), row by row (index j·|xs| + i): exactly the values
  /// of operator(), with each x-only term computed once per column and each y-only term once
  /// per row.
  std::vector<double> grid(const std::vector<double>& xs, const std::vector<double>& ys) const;
  /// The term's contribution wᵢ·gᵢ·tᵢ(p) / Σ wⱼ·gⱼ, for explaining a value.
  double contribution(std::size_t term, const Eigen::Vector2d& p) const;
  const FieldDefinition& definition() const { return *definition_; }
  const TermContext& context() const { return context_; }

 private:
  const FieldDefinition* definition_;
  TermContext context_;
  std::vector<double> scale_;     // wᵢ·gᵢ / Σ wⱼ·gⱼ
  std::vector<BoundTerm> terms_;  // the definition's terms, bound to the situation
};

}  // namespace csf::fields
