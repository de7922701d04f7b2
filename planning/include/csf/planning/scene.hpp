#pragma once
// What a path must stay clear of, as plain data: round obstacles (robots, poles) and solid
// axis-aligned blocks (walls, goal walls), inside a rectangle the robot's centre may not leave.
// The caller fills it from its world model and field (e.g. csf::sim::Field::wall_blocks());
// planning does not know the field, so both rule variants (walls, poles) and test scenes work.
#include <Eigen/Core>
#include <vector>

namespace csf::planning {

/// A round obstacle: another robot (a cylinder seen from above) or a pole.
struct Disc {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.31;  // m; a 0.45 × 0.42 m robot's circumscribed circle
};

/// A solid axis-aligned rectangle [min.x, max.x] × [min.y, max.y].
struct Block {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
};

struct Scene {
  // The region the robot's centre is sampled in; outside it nothing is valid. Usually the field's
  // outer bounds (playing area and goals).
  Block bounds{{-4.5, -2.5}, {4.5, 2.5}};
  std::vector<Block> walls;
  std::vector<Disc> obstacles;
};

}  // namespace csf::planning
