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

std::array<Eigen::Vector2d, 4> body_corners(const model::Pose2D& pose, const Body& body) {
  std::array<Eigen::Vector2d, 4> out;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const std::array<std::pair<double, double>, 4> local{{{body.length / 2, body.width / 2},
                                                        {-body.length / 2, body.width / 2},
                                                        {-body.length / 2, -body.width / 2},
                                                        {body.length / 2, -body.width / 2}}};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto [x, y] = local[i];
    out[i] = {pose.x + c * x - s * y, pose.y + s * x + c * y};
  }
  return out;
}

// A body smaller than the area in both directions cannot cross it without a corner of one
// inside the other.
bool body_overlaps(const model::Pose2D& pose, const Body& body, const sim::Rect& area) {
  for (const auto& c : body_corners(pose, body)) {
    if (area.contains(c)) return true;
  }
  for (const Eigen::Vector2d& c :
       {Eigen::Vector2d(area.x_min, area.y_min), Eigen::Vector2d(area.x_min, area.y_max),
        Eigen::Vector2d(area.x_max, area.y_min), Eigen::Vector2d(area.x_max, area.y_max)}) {
    const Eigen::Vector2d l = pose.to_local(c);
    if (std::abs(l.x()) <= body.length / 2 && std::abs(l.y()) <= body.width / 2) return true;
  }
  return false;
}

}  // namespace csf::skills
