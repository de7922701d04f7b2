#pragma once
// Scenes: a game situation as a TOML file (format: docs/fields.md; shipped: fields/scenes/) —
// the ball, the robots of both teams with their poses, who holds which role, and optionally
// which player's field to draw. `csf field render` and the tests read them.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "csf/config.hpp"
#include "csf/fields/situation.hpp"
#include "csf/model/role.hpp"

namespace csf::fields {

struct SceneRobot {
  std::string name;
  bool own = true;  // team "own" (defends −x) or "opponent"
  bool goalkeeper = false;
  model::Pose2D pose;  // theta in radians (degrees in the file)
};

struct Scene {
  std::string source;
  std::string description;
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();
  std::vector<SceneRobot> robots;
  std::map<model::Role, std::size_t> roles;  // role → index into robots (own field players)
  std::optional<std::size_t> render;         // the player whose field is drawn, for every role

  /// The player whose `role` field is drawn: `render` if set, else the holder of the role.
  std::optional<std::size_t> player_for(model::Role role) const;
  /// The situation as robot `player` sees it; the active teammate is the holder of the active
  /// role unless that is `player` itself.
  Situation situation_of(std::size_t player) const;
};

struct ParsedScene {
  std::optional<Scene> scene;  // set only when there are no problems
  std::vector<ConfigProblem> problems;
  bool ok() const { return problems.empty(); }
};

ParsedScene parse_scene_string(std::string_view text, const std::string& source_name);
/// Reads a file; throws csf::Error(io) "<file>: cannot read: <reason>" if it cannot be read.
ParsedScene parse_scene_file(const std::filesystem::path& file);

}  // namespace csf::fields
