// The nearest obstacle (nearest_obstacle.hpp).
#include "nearest_obstacle.hpp"

#include <algorithm>

namespace csf::skills::free_from_stall {

namespace {

// Keeps the nearer of `best` and an obstacle surface point at `surface` seen from `position`,
// whose outward direction is `outward` when the centre is on or inside it.
void consider(std::optional<NearestObstacle>& best, const Eigen::Vector2d& position,
              const Eigen::Vector2d& surface, double distance, const Eigen::Vector2d& outward) {
  if (best && best->distance <= distance) return;
  const Eigen::Vector2d d = position - surface;
  best = NearestObstacle{distance, d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : outward};
}

void consider_disc(std::optional<NearestObstacle>& best, const Eigen::Vector2d& position,
                   const Eigen::Vector2d& centre, double radius) {
  const Eigen::Vector2d d = position - centre;
  const double norm = d.norm();
  const Eigen::Vector2d outward = norm > 1e-9 ? Eigen::Vector2d(d / norm) : Eigen::Vector2d{-1, 0};
  consider(best, position, centre + radius * outward, std::max(0.0, norm - radius), outward);
}

void consider_block(std::optional<NearestObstacle>& best, const Eigen::Vector2d& position,
                    const sim::Rect& r) {
  const Eigen::Vector2d nearest{std::clamp(position.x(), r.x_min, r.x_max),
                                std::clamp(position.y(), r.y_min, r.y_max)};
  // A centre inside a block (a bad estimate): out through the block's nearest face.
  const Eigen::Vector2d outward = (position - r.centre()).normalized();
  consider(best, position, nearest, (position - nearest).norm(), outward);
}

}  // namespace

std::optional<NearestObstacle> nearest_obstacle(const sim::Field& field,
                                                const model::WorldModel& world, double horizon,
                                                double robot_radius) {
  const Eigen::Vector2d position = world.self.position();
  std::optional<NearestObstacle> best;
  for (const auto& o : world.opponents) {
    consider_disc(best, position, o.track.position(), robot_radius);
  }
  for (const auto& t : world.teammates) {
    consider_disc(best, position, t.track.position(), robot_radius);
  }
  for (const sim::Pole& p : field.poles()) consider_disc(best, position, p.centre, p.radius);
  for (const sim::Rect& w : field.wall_blocks()) consider_block(best, position, w);
  if (best && best->distance > horizon) return std::nullopt;
  return best;
}

}  // namespace csf::skills::free_from_stall
