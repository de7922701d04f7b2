// csf field render --scene SCENE.toml --role ROLE -o FILE.png: the role's field as a heat map
// (light: desirable, dark: not), the scene's robots and ball, and the preferred pose in red.
#include "field_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "csf/error.hpp"
#include "csf/fields/preferred_pose.hpp"
#include "csf/fields/scene.hpp"
#include "csf/shipped_data.hpp"
#include "csf/sim/render.hpp"

namespace csf::app {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

std::optional<model::Role> role_named(const std::string& name) {
  for (const auto role : {model::Role::active, model::Role::strategic, model::Role::support}) {
    if (model::to_string(role) == name) return role;
  }
  return std::nullopt;
}

// Dark everywhere first, then the field's values in white over it: the paper's grey scale,
// shifted so that the worst cell is black and the best white.
std::vector<sim::Layer> field_layers(const fields::FieldGrid& grid) {
  sim::Heatmap map{.x_min = grid.x_min,
                   .y_min = grid.y_min,
                   .cell = grid.cell,
                   .columns = grid.columns,
                   .rows = grid.rows,
                   .values = grid.values,
                   .gamma = 1.0};
  const auto [lo, hi] = std::minmax_element(map.values.begin(), map.values.end());
  const double low = *lo, span = *hi - *lo;
  for (auto& v : map.values) v = span > 0.0 ? (v - low) / span : 1.0;
  sim::Layer dark;
  dark.name = "field background";
  dark.colour = {0.0, 0.0, 0.0, 0.88};
  dark.heatmap = map;
  std::fill(dark.heatmap->values.begin(), dark.heatmap->values.end(), 1.0);
  sim::Layer light;
  light.name = "field";
  light.colour = {1.0, 1.0, 1.0, 1.0};
  light.heatmap = std::move(map);
  return {std::move(dark), std::move(light)};
}

// The preferred pose: a red dot with a heading line, and a yellow ring round the player whose
// field it is.
std::vector<sim::Layer> pose_layers(const model::Pose2D& pose, const model::Pose2D& player) {
  sim::Layer marker;
  marker.name = "preferred pose";
  marker.colour = {1.0, 0.1, 0.1, 1.0};
  marker.line_width_m = 0.04;
  marker.point_radius_m = 0.09;
  marker.points.push_back(pose.position());
  marker.segments.push_back(
      {pose.position(),
       pose.position() + 0.35 * Eigen::Vector2d(std::cos(pose.theta), std::sin(pose.theta))});
  sim::Layer ring;
  ring.name = "player";
  ring.colour = {1.0, 0.9, 0.1, 1.0};
  ring.line_width_m = 0.025;
  constexpr int kSides = 36;
  for (int i = 0; i < kSides; ++i) {
    const auto at = [&](int k) {
      const double a = 2 * std::numbers::pi * k / kSides;
      return Eigen::Vector2d(player.position() + 0.38 * Eigen::Vector2d(std::cos(a), std::sin(a)));
    };
    ring.segments.push_back({at(i), at(i + 1)});
  }
  return {std::move(ring), std::move(marker)};
}

void draw(const fields::Scene& scene, const fields::FieldDefinition& definition,
          const fields::FieldEvaluator& field, std::size_t player,
          const fields::PreferredPose& best, const FieldRenderOptions& options) {
  sim::Scene picture;
  picture.field = sim::Field::rules_2001();
  picture.field.length = definition.area.length;
  picture.field.width = definition.area.width;
  sim::Snapshot state;
  for (const auto& robot : scene.robots) {
    sim::RobotLook look;
    look.name = robot.name;
    look.team = robot.own ? sim::Team::own : sim::Team::opponent;
    picture.robots.push_back(look);
    state.robots.push_back(robot.pose);
  }
  state.ball.x = scene.ball.x();
  state.ball.y = scene.ball.y();
  std::vector<sim::Layer> layers = field_layers(fields::sample_field(field, 0.05));
  for (auto& l : pose_layers(best.pose, scene.robots[player].pose)) layers.push_back(std::move(l));
  sim::RenderOptions render;
  render.pixels_per_metre = options.pixels_per_metre;
  render.title = fmt::format("{} field of {} ({})", model::to_string(definition.role),
                             scene.robots[player].name, scene.source);
  sim::render_state_png(picture, state, layers, options.output, render);
}

}  // namespace

int field_render_command(const FieldRenderOptions& options) {
  const auto role = role_named(options.role);
  if (!role) {
    fmt::print(stderr, "error: unknown role '{}'; one of active, strategic, support\n",
               options.role);
    return 2;
  }
  const std::filesystem::path dir = options.definitions.empty()
                                        ? shipped_data_dir(ShippedData::role_fields)
                                        : options.definitions;
  fields::ParsedScene scene;
  fields::ParsedDefinition definition;
  try {
    scene = fields::parse_scene_file(options.scene);
    definition = fields::parse_definition_file(dir / fmt::format("{}.toml", options.role));
  } catch (const Error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  }
  for (const auto& p : scene.problems) fmt::print(stderr, "{}\n", format_problem(p));
  for (const auto& p : definition.problems) fmt::print(stderr, "{}\n", format_problem(p));
  if (!scene.ok() || !definition.ok()) return 1;
  if (definition.definition->role != *role) {
    fmt::print(stderr, "{}:1:1: error: 'role' = \"{}\", but the file is read as the {} field\n",
               definition.definition->source, model::to_string(definition.definition->role),
               options.role);
    return 1;
  }
  const auto player = scene.scene->player_for(*role);
  if (!player) {
    fmt::print(stderr,
               "{}: error: nobody to draw the {} field for: the scene has neither "
               "'roles.{}' nor 'render.player'\n",
               scene.scene->source, options.role, options.role);
    return 1;
  }
  const fields::Situation situation = scene.scene->situation_of(*player);
  const fields::FieldEvaluator field(*definition.definition, situation);
  const fields::PreferredPose best = fields::preferred_pose(field);
  try {
    draw(*scene.scene, *definition.definition, field, *player, best, options);
  } catch (const Error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  }
  if (!options.quiet) {
    fmt::print(
        "{} pose of {}: x = {:.2f} m, y = {:.2f} m, theta = {:.1f} deg, field value "
        "{:.3f}{}\n",
        options.role, scene.scene->robots[*player].name, best.pose.x, best.pose.y,
        best.pose.theta / kDegree, best.value, best.kept_current ? " (current pose kept)" : "");
  }
  return 0;
}

}  // namespace csf::app
