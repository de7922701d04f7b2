#pragma once
// Competence areas for the fall-back strategy (paper IV-B, after [16]): when communication is
// down, each player keeps to its own area of the field and plays its area's role there. The
// areas come from a data file (format: docs/strategy.md; shipped:
// plugins/strategy/data/competence_areas.toml): axis-aligned rectangles, one per player number,
// that must not overlap so that players who no longer see each other do not collide.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <csf/model/geometry.hpp>
#include <csf/model/role.hpp>
#include <csf/model/team_message.hpp>

namespace csf::strategy {

struct CompetenceArea {
  model::PlayerId player = 0;
  model::Role role = model::Role::none;  // the role the player plays in its area
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;  // m, global frame

  bool contains(const Eigen::Vector2d& p) const {
    return p.x() >= x_min && p.x() <= x_max && p.y() >= y_min && p.y() <= y_max;
  }
  /// The point of the area shrunk by `margin` (m) nearest to `p`; the centre line where the
  /// area is narrower than two margins.
  Eigen::Vector2d clamp(const Eigen::Vector2d& p, double margin) const;
  /// `pose` with its position clamped, its orientation kept.
  model::Pose2D clamp(const model::Pose2D& pose, double margin) const;
};

struct CompetenceAreas {
  std::string source;
  std::vector<CompetenceArea> areas;
  const CompetenceArea* of(model::PlayerId player) const;
};

/// Parses an areas file. Throws csf::Error(config_invalid or config_syntax) with
/// "file:line:col: message" for syntax errors, unknown roles, empty or inverted rectangles, a
/// player listed twice, and two areas that overlap (touching edges are fine).
CompetenceAreas parse_competence_areas(const std::string& text, const std::string& source);
CompetenceAreas load_competence_areas(const std::filesystem::path& file);

}  // namespace csf::strategy
