// Planning scenes of the skills (csf/skills/field_scene.hpp).
#include "csf/skills/field_scene.hpp"

namespace csf::skills {

planning::Scene field_scene(const sim::Field& field) {
  planning::Scene scene;
  scene.bounds = block_of(field.outer_bounds());
  for (const sim::Rect& w : field.wall_blocks()) scene.walls.push_back(block_of(w));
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

planning::Block block_of(const sim::Rect& r) {
  return {{r.x_min, r.y_min}, {r.x_max, r.y_max}};
}

sim::Rect penalty_area_keep_out(const sim::Field& field, sim::End end, double front_margin) {
  sim::Rect a = field.penalty_area(end);
  if (a.centre().x() < 0.0) {
    a.x_max += front_margin;
  } else {
    a.x_min -= front_margin;
  }
  return a;
}

sim::Rect own_keep_out_area(const sim::Field& field) {
  return penalty_area_keep_out(field, sim::End::own, kOwnPenaltyAreaGap);
}

}  // namespace csf::skills
