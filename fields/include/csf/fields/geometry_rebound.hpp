#pragma once
// Lines reflected at walls: rebound shots on the walled 2001 field (paper IV-D, "the lines are
// reflected at the walls ... Taking into account that the ball doesn't rebound at the field
// borders in a perfect billiard-like manner the correlation between the angles of reflection is
// calibrated manually").
//
// The calibration: angles are grazing angles between the ball's path and the wall (0 along the
// wall, π/2 head-on), and the ball leaves at
//   angle_out = k · angle_in,
// keeping its direction along the wall. k = 1 is the billiard reflection; k < 1 leaves flatter,
// as a wall that absorbs part of the normal speed makes it (with restitution e and the speed
// along the wall kept, tan out = e · tan in, so k ≈ e for flat shots); k > 1 leaves steeper.
// k is a measured figure of the real field, not derived.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "csf/fields/geometry.hpp"

namespace csf::fields {

/// A shot from start to target off one wall.
struct Rebound {
  std::size_t wall = 0;  // index into the walls given
  Eigen::Vector2d bounce = Eigen::Vector2d::Zero();
  Segment incoming;        // start → bounce
  Segment outgoing;        // bounce → target
  double angle_in = 0.0;   // rad, grazing angle of the incoming leg
  double angle_out = 0.0;  // rad, = k · angle_in
  double length = 0.0;     // m, both legs
};

/// The rebound from start off the wall segment to target with coefficient k (> 0), if there is
/// one: start and target strictly on the same side of the wall's line and the bounce point on the
/// segment (its ends included). For k = 1 the target is mirrored at the wall line and the bounce
/// point is where the line start → mirror image crosses the wall; otherwise it is found by
/// bisection (the difference angle_out − k · angle_in grows monotonically along the wall).
std::optional<Rebound> rebound(const Eigen::Vector2d& start, const Eigen::Vector2d& target,
                               const Segment& wall, double k = 1.0);

/// rebound() off each wall that has one, shortest first. It does not check whether other walls
/// or robots are in the way: check both legs with line_of_sight().
std::vector<Rebound> rebounds(const Eigen::Vector2d& start, const Eigen::Vector2d& target,
                              std::span<const Segment> walls, double k = 1.0);

/// A straight shot traced through its rebounds.
struct ShotTrace {
  std::vector<Segment> legs;       // consecutive, from start; their lengths add up to the length
  std::vector<std::size_t> walls;  // the wall hit at the end of each leg but the last
  double length = 0.0;             // m travelled
};

/// Follows a ball kicked from start in direction (non-zero) for max_length metres, reflecting it
/// at the first wall it meets with coefficient k, at most max_bounces times (the last leg ends at
/// the wall then). A head-on hit comes straight back; k · angle_in beyond π/2 is clamped to π/2.
/// The lines of the paper's shooting skill (Fig. 14b) are such traces for a fan of directions.
ShotTrace trace_shot(const Eigen::Vector2d& start, const Eigen::Vector2d& direction,
                     std::span<const Segment> walls, double max_length, int max_bounces = 1,
                     double k = 1.0);

}  // namespace csf::fields
