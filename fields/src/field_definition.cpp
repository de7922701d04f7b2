// Parsing a field definition file (format: docs/fields.md).
#include "csf/fields/field_definition.hpp"

#include <fmt/format.h>

#include <numbers>

#include "csf/toml_reader.hpp"
#include "term_read.hpp"

namespace csf::fields {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

void read_area(TomlReader& r, const toml::table& t, Area& a) {
  const std::string w = "area.";
  r.allow(t, w, {"length", "width", "margin", "penalty_area_depth", "penalty_area_width"});
  if (auto v = r.number(t, "length", w, 1.0, 100.0)) a.length = *v;
  if (auto v = r.number(t, "width", w, 1.0, 100.0)) a.width = *v;
  if (auto v = r.number(t, "margin", w, 0.0, 10.0)) a.margin = *v;
  if (auto v = r.number(t, "penalty_area_depth", w, 0.0, 50.0)) a.penalty_area_depth = *v;
  if (auto v = r.number(t, "penalty_area_width", w, 0.0, 100.0)) a.penalty_area_width = *v;
  if (2 * a.margin >= std::min(a.length, a.width)) {
    r.problem(t, fmt::format("'area.margin' = {} leaves no room on a {} × {} m field", a.margin,
                             a.length, a.width));
  }
}

void read_search(TomlReader& r, const toml::table& t, Search& s) {
  r.allow(t, "search.", {"resolution", "refine_to"});
  if (auto v = r.number(t, "resolution", "search.", 0.01, 2.0)) s.resolution = *v;
  if (auto v = r.number(t, "refine_to", "search.", 0.001, 2.0)) s.refine_to = *v;
}

void read_phase(TomlReader& r, const toml::table& t, Phase& p) {
  r.allow(t, "phase.", {"defensive_x", "offensive_x"});
  if (auto v = r.number(t, "defensive_x", "phase.", -50.0, 50.0)) p.defensive_x = *v;
  if (auto v = r.number(t, "offensive_x", "phase.", -50.0, 50.0)) p.offensive_x = *v;
  if (p.offensive_x < p.defensive_x) {
    r.problem(t, fmt::format("'phase.offensive_x' = {} must not be less than 'phase.defensive_x' "
                             "= {}",
                             p.offensive_x, p.defensive_x));
  }
}

void read_persistence(TomlReader& r, const toml::table& t, Persistence& p) {
  r.allow(t, "persistence.", {"bonus"});
  if (auto v = r.number(t, "bonus", "persistence.", 0.0, 1.0)) p.bonus = *v;
}

void read_tolerance(TomlReader& r, const toml::table& t, Tolerance& tol) {
  const std::string w = "tolerance.";
  r.allow(t, w, {"position_min", "position_max", "angle_min_deg", "angle_max_deg", "exponent"});
  if (auto v = r.number(t, "position_min", w, 0.0, 10.0)) tol.position_min = *v;
  if (auto v = r.number(t, "position_max", w, 0.0, 10.0)) tol.position_max = *v;
  if (auto v = r.number(t, "angle_min_deg", w, 0.0, 180.0)) tol.angle_min = *v * kDegree;
  if (auto v = r.number(t, "angle_max_deg", w, 0.0, 180.0)) tol.angle_max = *v * kDegree;
  if (auto v = r.number(t, "exponent", w, 0.1, 10.0)) tol.exponent = *v;
  // Growing with the turning is the point of these tolerances (paper IV-A).
  if (tol.position_max < tol.position_min || tol.angle_max < tol.angle_min) {
    r.problem(t,
              "'tolerance': the maxima (position_max, angle_max_deg) must not be less than the "
              "minima");
  }
}

void read_terms(TomlReader& r, const toml::table& root, FieldDefinition& d) {
  const toml::table* terms = r.table(root, "term", "", true);
  if (terms == nullptr) return;
  if (terms->empty()) {
    r.problem(*terms, "'[term]' has no terms; a field needs at least one [term.NAME] table");
    return;
  }
  double weights = 0.0;
  for (const auto& [key, node] : *terms) {
    const std::string name(key.str());
    if (!node.is_table()) {
      r.problem(node, fmt::format("'term.{}' must be a table [term.{}]", name, name));
      continue;
    }
    if (auto term = detail::read_term(r, name, *node.as_table())) {
      weights += term->weight;
      d.terms.push_back(std::move(*term));
    }
  }
  if (!d.terms.empty() && d.terms.size() == terms->size() && weights <= 0.0)
    r.problem(*terms, "every term has weight 0; the field would be flat");
}

void read_root(TomlReader& r, const toml::table& root, FieldDefinition& d) {
  r.allow(root, "",
          {"role", "description", "facing", "area", "search", "phase", "persistence", "tolerance",
           "term"});
  if (auto role = r.choice(root, "role", "", {"active", "strategic", "support"})) {
    d.role = std::array{model::Role::active, model::Role::strategic, model::Role::support}[*role];
  } else if (root.get("role") == nullptr) {
    r.problem(SourceLocation{r.source(), 1, 1},
              "'role' is missing; one of {active, strategic, support}");
  }
  r.string(root, "description", "");
  if (auto f = r.choice(root, "facing", "", {"opponent_goal", "ball"}))
    d.facing = static_cast<Facing>(*f);
  else if (root.get("facing") == nullptr)
    d.facing = d.role == model::Role::active ? Facing::opponent_goal : Facing::ball;
  if (auto* t = r.table(root, "area", "")) read_area(r, *t, d.area);
  if (auto* t = r.table(root, "search", "")) read_search(r, *t, d.search);
  if (auto* t = r.table(root, "phase", "")) read_phase(r, *t, d.phase);
  if (auto* t = r.table(root, "persistence", "")) read_persistence(r, *t, d.persistence);
  if (auto* t = r.table(root, "tolerance", "")) read_tolerance(r, *t, d.tolerance);
  read_terms(r, root, d);
}

}  // namespace

ParsedDefinition parse_definition_string(std::string_view text, const std::string& source_name) {
  ParsedDefinition result;
  result.definition = read_toml_document<FieldDefinition>(
      text, source_name, result.problems,
      [&](TomlReader& reader, const toml::table& root, FieldDefinition& definition) {
        definition.source = source_name;
        read_root(reader, root, definition);
      });
  return result;
}

ParsedDefinition parse_definition_file(const std::filesystem::path& file) {
  return parse_definition_string(read_text_file(file), file.string());
}

}  // namespace csf::fields
