#pragma once
// Tells "enclosed" from "not found in time" after a sampling planner failed: a flood fill over
// a grid of robot positions, from the start and the goal at once. A sampling planner can never
// prove that no path exists; the grid can, up to its resolution (a passage narrower than a cell
// may be missed, which only turns `timeout` into `unreachable`).
#include <Eigen/Core>

#include "collision_checker.hpp"

namespace csf::planning::detail {

enum class Reachability {
  connected,  // the two fills met: a path exists, the planner ran out of time
  separated,  // one fill ran out of cells before meeting the other: the goal (or start) is enclosed
  undecided,  // the cell limit was reached first, or an end has no free cell next to it
};

Reachability reachability(const CollisionChecker& checker, const Block& bounds,
                          const Eigen::Vector2d& start, const Eigen::Vector2d& goal, double cell,
                          int max_cells);

}  // namespace csf::planning::detail
