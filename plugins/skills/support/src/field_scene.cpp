// Planning scenes of the skills (csf/skills/field_scene.hpp).
#include "csf/skills/field_scene.hpp"

namespace csf::skills {

planning::Scene field_scene(const sim::Field& field) {
  planning::Scene scene;
  const sim::Rect r = field.outer_bounds();
  scene.bounds = {{r.x_min, r.y_min}, {r.x_max, r.y_max}};
  for (const sim::Rect& w : field.wall_blocks()) {
    scene.walls.push_back({{w.x_min, w.y_min}, {w.x_max, w.y_max}});
  }
  for (const sim::Pole& p : field.poles()) scene.obstacles.push_back({p.centre, p.radius});
  return scene;
}

planning::Scene world_scene(const sim::Field& field, const model::WorldModel& world,
                            const SceneOptions& options) {
  planning::Scene scene = field_scene(field);
  for (const auto& o : world.opponents) {
    scene.obstacles.push_back({o.track.position(), options.robot_radius});
  }
  for (const auto& t : world.teammates) {
    if (options.skip_teammates.contains(t.track.player)) continue;
    scene.obstacles.push_back({t.track.position(), options.robot_radius});
  }
  return scene;
}

planning::Block penalty_area_block(const sim::Field& field, sim::End end, double front_margin) {
  const sim::Rect a = field.penalty_area(end);
  planning::Block b{{a.x_min, a.y_min}, {a.x_max, a.y_max}};
  if (a.centre().x() < 0.0) {
    b.max.x() += front_margin;
  } else {
    b.min.x() -= front_margin;
  }
  return b;
}

}  // namespace csf::skills
