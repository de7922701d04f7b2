#pragma once
// A role's potential field as data: the playing area, the search grid, the phase interpolation,
// the persistence bonus, the reaching tolerances, the target orientation, and the weighted terms.
// Read from TOML at start-up (format: docs/fields.md; shipped files: fields/definitions/), so
// that tuning needs no compiler. Every problem is reported with file:line:col and the key.
//
//   auto parsed = csf::fields::parse_definition_file("fields/definitions/active.toml");
//   if (!parsed.ok()) for (auto& p : parsed.problems) std::cerr << csf::format_problem(p) << "\n";
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "csf/config.hpp"
#include "csf/fields/terms.hpp"
#include "csf/model/role.hpp"

namespace csf::fields {

struct Search {
  double resolution = 0.1;  // m, grid cell size
  // Local refinement around the best cell: pattern search from half a cell down to this step.
  double refine_to = 0.01;  // m; ≥ resolution: no refinement
};

/// The current pose is kept when the best pose found is not better by more than `bonus` (in
/// field-value units, the field being in [0, 1]).
struct Persistence {
  double bonus = 0.03;
};

/// Tolerances for having reached a pose, growing with the turning needed to get there
/// (preferred_pose.hpp): turning 0 → the minimum, turning π → the maximum, in between
/// min + (max − min)·(turn / π)^exponent.
struct Tolerance {
  double position_min = 0.1, position_max = 0.5;  // m
  double angle_min = 0.087, angle_max = 0.524;    // rad (5° and 30°; degrees in the file)
  double exponent = 1.0;
};

/// The orientation of the preferred pose (the paper's θ_p): the bearing to the opponent goal
/// (active) or to the ball (strategic, support).
enum class Facing { opponent_goal, ball };

struct FieldDefinition {
  std::string source;  // the file, for messages
  model::Role role = model::Role::none;
  Area area;
  Search search;
  Phase phase;
  Persistence persistence;
  Tolerance tolerance;
  Facing facing = Facing::ball;
  std::vector<Term> terms;  // at least one
};

struct ParsedDefinition {
  std::optional<FieldDefinition> definition;  // set only when there are no problems
  std::vector<ConfigProblem> problems;
  bool ok() const { return problems.empty(); }
};

ParsedDefinition parse_definition_string(std::string_view text, const std::string& source_name);
/// Reads a file; throws csf::Error(io) "<file>: cannot read: <reason>" if it cannot be read.
ParsedDefinition parse_definition_file(const std::filesystem::path& file);

}  // namespace csf::fields
