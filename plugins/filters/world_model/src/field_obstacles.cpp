#include "field_obstacles.hpp"

namespace csf::world_model {

FieldObstacles field_obstacles(const sim::Field& field) {
  FieldObstacles out;
  for (const auto& r : field.wall_blocks()) {
    const Eigen::Vector2d a(r.x_min, r.y_min), b(r.x_max, r.y_min), c(r.x_max, r.y_max),
        d(r.x_min, r.y_max);
    out.segments.push_back({a, b});
    out.segments.push_back({b, c});
    out.segments.push_back({c, d});
    out.segments.push_back({d, a});
  }
  for (const auto& p : field.poles()) out.circles.push_back({p.centre, p.radius});
  return out;
}

}  // namespace csf::world_model
