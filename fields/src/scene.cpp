// Parsing a scene file (format: docs/fields.md) and the situation a robot of it sees.
#include "csf/fields/scene.hpp"

#include <fmt/format.h>

#include <array>
#include <numbers>

#include "csf/suggest.hpp"
#include "csf/toml_reader.hpp"

namespace csf::fields {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr std::array kRoles{model::Role::active, model::Role::strategic, model::Role::support};

// The index of the robot called `name`, with a problem at `node` if there is none.
std::optional<std::size_t> robot_named(TomlReader& r, const Scene& scene, const toml::node& node,
                                       const std::string& key, bool own_field_player) {
  const auto name = node.value_exact<std::string>();
  if (!name) {
    r.problem(node, fmt::format("'{}' must be a robot name (a string)", key));
    return std::nullopt;
  }
  std::vector<std::string> names;
  for (std::size_t i = 0; i < scene.robots.size(); ++i) {
    const SceneRobot& robot = scene.robots[i];
    if (robot.name == *name) {
      if (own_field_player && (!robot.own || robot.goalkeeper)) {
        r.problem(node,
                  fmt::format("'{}' = \"{}\" is not a field player of the own team", key, *name));
        return std::nullopt;
      }
      return i;
    }
    names.push_back(robot.name);
  }
  r.problem(node, fmt::format("'{}' = \"{}\": no robot of that name{}", key, *name,
                              did_you_mean(*name, names)));
  return std::nullopt;
}

void read_robot(TomlReader& r, const toml::table& t, std::size_t index, Scene& scene) {
  const std::string where = fmt::format("robot[{}].", index);
  r.allow(t, where, {"name", "team", "kind", "pose"});
  SceneRobot robot;
  robot.name = r.string(t, "name", where).value_or(fmt::format("robot {}", index));
  for (const auto& other : scene.robots) {
    if (other.name == robot.name && t.get("name") != nullptr)
      r.problem(*t.get("name"), fmt::format("'{}name' = \"{}\" is used twice", where, robot.name));
  }
  if (auto team = r.choice(t, "team", where, {"own", "opponent"})) robot.own = *team == 0;
  if (auto kind = r.choice(t, "kind", where, {"field", "goalkeeper"}))
    robot.goalkeeper = *kind == 1;
  if (auto pose = r.tuple(t, "pose", where, 3, "[x, y, theta_deg]")) {
    robot.pose = {(*pose)[0], (*pose)[1], model::normalize_angle((*pose)[2] * kDegree)};
  } else if (t.get("pose") == nullptr) {
    r.problem(t, fmt::format("'{}pose' is missing: [x, y, theta_deg]", where));
  }
  scene.robots.push_back(std::move(robot));
}

void read_scene(TomlReader& r, const toml::table& root, Scene& scene) {
  r.allow(root, "", {"description", "ball", "robot", "roles", "render"});
  scene.description = r.string(root, "description", "").value_or("");
  if (const toml::table* ball = r.table(root, "ball", "", true)) {
    r.allow(*ball, "ball.", {"position"});
    if (auto p = r.tuple(*ball, "position", "ball.", 2, "[x, y]"))
      scene.ball = {(*p)[0], (*p)[1]};
    else if (ball->get("position") == nullptr)
      r.problem(*ball, "'ball.position' is missing: [x, y]");
  }
  const toml::node* robots = root.get("robot");
  if (robots == nullptr || !robots->is_array_of_tables()) {
    r.problem(robots ? r.at(*robots) : SourceLocation{r.source(), 1, 1},
              "missing table '[[robot]]': a scene needs its robots as [[robot]] tables");
  } else {
    std::size_t i = 0;
    for (const auto& t : *robots->as_array()) read_robot(r, *t.as_table(), i++, scene);
  }
  if (const toml::table* roles = r.table(root, "roles", "")) {
    r.allow(*roles, "roles.", {"active", "strategic", "support"});
    for (const auto role : kRoles) {
      const std::string key(model::to_string(role));
      if (const toml::node* n = roles->get(key)) {
        if (auto i = robot_named(r, scene, *n, "roles." + key, true)) {
          for (const auto& [other, j] : scene.roles) {
            if (j == *i)
              r.problem(*n, fmt::format("'roles.{}': \"{}\" already holds the {} role", key,
                                        scene.robots[*i].name, model::to_string(other)));
          }
          scene.roles[role] = *i;
        }
      }
    }
  }
  if (const toml::table* render = r.table(root, "render", "")) {
    r.allow(*render, "render.", {"player"});
    if (const toml::node* n = render->get("player"))
      scene.render = robot_named(r, scene, *n, "render.player", true);
  }
}

}  // namespace

std::optional<std::size_t> Scene::player_for(model::Role role) const {
  if (render) return render;
  const auto it = roles.find(role);
  if (it == roles.end()) return std::nullopt;
  return it->second;
}

Situation Scene::situation_of(std::size_t player) const {
  Situation s;
  s.ball = ball;
  const auto active = roles.find(model::Role::active);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const SceneRobot& robot = robots[i];
    if (i == player) {
      s.self = robot.pose;
      continue;
    }
    auto& team = robot.own == robots[player].own ? s.teammates : s.opponents;
    if (active != roles.end() && active->second == i && robot.own == robots[player].own)
      s.active = s.teammates.size();
    team.push_back({robot.pose, robot.goalkeeper});
  }
  return s;
}

ParsedScene parse_scene_string(std::string_view text, const std::string& source_name) {
  ParsedScene result;
  result.scene =
      read_toml_document<Scene>(text, source_name, result.problems,
                                [&](TomlReader& reader, const toml::table& root, Scene& scene) {
                                  scene.source = source_name;
                                  read_scene(reader, root, scene);
                                });
  return result;
}

ParsedScene parse_scene_file(const std::filesystem::path& file) {
  return parse_scene_string(read_text_file(file), file.string());
}

}  // namespace csf::fields
