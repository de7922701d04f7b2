#pragma once
// Scenes and checks shared by the planning tests. The field comes from csf::sim (tests only:
// the library takes walls as plain blocks).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <csf/model/geometry.hpp>
#include <csf/model/motion.hpp>
#include <csf/planning/planner.hpp>
#include <csf/planning/scene.hpp>
#include <csf/sim/field.hpp>
#include <limits>
#include <numbers>

namespace csf::planning::test {

/// The field as a scene: the bounds the robot centre can reach, walls and goal walls, poles.
inline Scene field_scene(const csf::sim::Field& field = csf::sim::Field::rules_2001()) {
  Scene scene;
  const csf::sim::Rect r = field.outer_bounds();
  scene.bounds = {{r.x_min, r.y_min}, {r.x_max, r.y_max}};
  for (const csf::sim::Rect& w : field.wall_blocks())
    scene.walls.push_back({{w.x_min, w.y_min}, {w.x_max, w.y_max}});
  for (const csf::sim::Pole& p : field.poles()) scene.obstacles.push_back({p.centre, p.radius});
  return scene;
}

/// Six robots across the field at x = 0 from the −y wall up to y ≈ 1.1, a seventh elsewhere:
/// the only way from left to right is the 1.4 m gap under the +y wall.
inline Scene wall_of_robots_scene() {
  Scene scene = field_scene();
  for (double y = -2.2; y < 1.0; y += 0.6) scene.obstacles.push_back({{0.0, y}, 0.31});
  scene.obstacles.push_back({{-3.0, -1.5}, 0.31});
  return scene;
}

/// Seven robots in a ring of radius 0.8 around `centre`: nothing gets in or out.
inline Scene ring_scene(const Eigen::Vector2d& centre) {
  Scene scene = field_scene();
  for (int k = 0; k < 7; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 7.0;
    scene.obstacles.push_back({centre + 0.8 * Eigen::Vector2d(std::cos(a), std::sin(a)), 0.31});
  }
  return scene;
}

inline double segment_point_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                     const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

inline double point_block_distance(const Eigen::Vector2d& p, const Block& b) {
  const double dx = std::max({b.min.x() - p.x(), 0.0, p.x() - b.max.x()});
  const double dy = std::max({b.min.y() - p.y(), 0.0, p.y() - b.max.y()});
  return std::hypot(dx, dy);
}

/// The smallest distance from the polyline to any obstacle's edge, computed without FCL: exact
/// for discs, sampled every millimetre for blocks.
inline double clearance(const Scene& scene, const Polyline& path) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    for (const Disc& d : scene.obstacles)
      best = std::min(best, segment_point_distance(path[i], path[i + 1], d.centre) - d.radius);
    const double len = (path[i + 1] - path[i]).norm();
    const int n = std::max(1, static_cast<int>(len / 0.001));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = path[i] + (path[i + 1] - path[i]) * (static_cast<double>(k) / n);
      for (const Block& b : scene.walls) best = std::min(best, point_block_distance(p, b));
    }
  }
  return best;
}

/// A differential drive executing `cmd` for `dt` (exact arc integration, in small steps).
inline csf::model::Pose2D drive(csf::model::Pose2D pose, const csf::model::MotionCommand& cmd,
                                double dt) {
  constexpr int kSub = 10;
  const double h = dt / kSub;
  for (int i = 0; i < kSub; ++i) {
    const double mid = pose.theta + cmd.omega * h / 2.0;
    pose.x += cmd.v * h * std::cos(mid);
    pose.y += cmd.v * h * std::sin(mid);
    pose.theta = csf::model::normalize_angle(pose.theta + cmd.omega * h);
  }
  return pose;
}

/// OMPL's seed is process-wide and only counts before the first sampling run; ctest runs each
/// test in its own process, so seeding at the start of every test makes each one repeatable.
inline void seed() {
  seed_sampling(20020101);
}

}  // namespace csf::planning::test
