#pragma once
// The obstacle a stalled robot is most likely stuck at: the nearest of the other robots (discs),
// the walls and goal walls (blocks) and the poles, measured from the robot's centre to the
// obstacle's surface.
#include <Eigen/Core>
#include <optional>

#include <csf/model/world_model.hpp>
#include <csf/sim/field.hpp>

namespace csf::skills::free_from_stall {

struct NearestObstacle {
  double distance = 0.0;  // m, from the robot centre to the obstacle's surface
  Eigen::Vector2d away;   // unit, field frame: from the obstacle towards the robot
};

/// The nearest obstacle within `horizon` of the robot's centre, or none.
std::optional<NearestObstacle> nearest_obstacle(const sim::Field& field,
                                                const model::WorldModel& world, double horizon,
                                                double robot_radius = 0.31);

}  // namespace csf::skills::free_from_stall
