// The three role fields from one directory, and a field's value in a situation.
#include "csf/fields/role_fields.hpp"

#include <fmt/format.h>

#include "csf/error.hpp"

namespace csf::fields {

const FieldDefinition* RoleFields::of(model::Role role) const {
  switch (role) {
    case model::Role::active:
      return &active;
    case model::Role::strategic:
      return &strategic;
    case model::Role::support:
      return &support;
    default:
      return nullptr;
  }
}

namespace {

constexpr model::Role kFieldRoles[] = {model::Role::active, model::Role::strategic,
                                       model::Role::support};

std::filesystem::path role_field_file(const std::filesystem::path& dir, model::Role role) {
  return dir / fmt::format("{}.toml", model::to_string(role));
}

}  // namespace

std::vector<std::filesystem::path> role_field_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto role : kFieldRoles) files.push_back(role_field_file(dir, role));
  return files;
}

LoadedRoleFields load_role_fields(const std::filesystem::path& dir) {
  LoadedRoleFields result;
  RoleFields fields;
  for (const auto role : kFieldRoles) {
    const auto file = role_field_file(dir, role);
    ParsedDefinition parsed;
    try {
      parsed = parse_definition_file(file);
    } catch (const Error& e) {
      result.problems.push_back({{}, e.what()});  // the message names the file
      continue;
    }
    result.problems.insert(result.problems.end(), parsed.problems.begin(), parsed.problems.end());
    if (!parsed.ok()) continue;
    if (parsed.definition->role != role) {
      result.problems.push_back(
          {{file.string(), 1, 1},
           fmt::format("'role' = \"{}\", but the file is read as the {} field",
                       model::to_string(parsed.definition->role), model::to_string(role))});
      continue;
    }
    FieldDefinition& slot = role == model::Role::active      ? fields.active
                            : role == model::Role::strategic ? fields.strategic
                                                             : fields.support;
    slot = std::move(*parsed.definition);
  }
  if (result.ok()) result.fields = std::move(fields);
  return result;
}

FieldEvaluator::FieldEvaluator(const FieldDefinition& definition, const Situation& situation)
    : definition_(&definition) {
  context_.situation = &situation;
  context_.area = definition.area;
  context_.offence = definition.phase.at(situation.ball.x());
  double total = 0.0;
  for (const auto& term : definition.terms) {
    const double gate = term.gate == Gate::always    ? 1.0
                        : term.gate == Gate::offence ? context_.offence
                                                     : 1.0 - context_.offence;
    scale_.push_back(term.weight * gate);
    total += scale_.back();
  }
  for (auto& s : scale_) s = total > 0.0 ? s / total : 0.0;
  terms_.reserve(definition.terms.size());
  for (const auto& term : definition.terms) terms_.emplace_back(term.shape, context_);
}

double FieldEvaluator::operator()(const Eigen::Vector2d& p) const {
  double v = 0.0;
  for (std::size_t i = 0; i < scale_.size(); ++i) {
    if (scale_[i] > 0.0) v += scale_[i] * terms_[i](p);
  }
  return v;
}

std::vector<double> FieldEvaluator::grid(const std::vector<double>& xs,
                                         const std::vector<double>& ys) const {
  std::vector<double> values(xs.size() * ys.size(), 0.0);
  // Term by term, in the order operator() sums them: every point gets the same sum.
  for (std::size_t i = 0; i < scale_.size(); ++i) {
    if (scale_[i] > 0.0) terms_[i].accumulate(xs, ys, scale_[i], values);
  }
  return values;
}

double FieldEvaluator::contribution(std::size_t term, const Eigen::Vector2d& p) const {
  if (term >= scale_.size() || scale_[term] == 0.0) return 0.0;
  return scale_[term] * terms_[term](p);
}

}  // namespace csf::fields
