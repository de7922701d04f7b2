#pragma once
// Line of sight and the objects between a player and a target (paper IV-B, eq. 16; IV-D): can a
// pass or shot from `from` reach `to` past the robots (discs) and walls (segments), and which
// objects lie beside the line, for the utility term u_o.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "csf/fields/geometry.hpp"

namespace csf::fields {

/// What blocks a line of sight.
struct Blocker {
  enum class Kind { disc, wall };
  Kind kind = Kind::disc;
  std::size_t index = 0;  // into the discs or the walls given
  double distance = 0.0;  // m along the line from `from` to the first contact
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // the first contact
};

struct LineOfSight {
  bool free = true;               // no blocker at all
  std::vector<Blocker> blockers;  // every blocker, nearest to `from` first (ties: discs, index)
};

/// The straight line from `from` to `to` against the discs, each grown by `inflate` (e.g. the
/// ball's radius, so that a rolling ball's whole body passes), and the wall segments. Touching
/// counts as blocked: a shot that grazes a robot is not a free shot. Leave out the discs of the
/// player itself and of the target (a pass receiver): they contain the ends of the line. from ==
/// to is a point: blocked only by what contains or touches it.
LineOfSight line_of_sight(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                          std::span<const Disc> discs, std::span<const Segment> walls,
                          double inflate = 0.0);

/// An object beside the line from a player to a target.
struct ObjectBetween {
  std::size_t index = 0;  // into the objects given
  double along = 0.0;     // m from the player to the object's projection on the line
  double lateral = 0.0;   // m, signed perpendicular distance: > 0 left of player→target
};

/// The objects whose projection onto the line player→target lies between the two (inclusive),
/// nearest to the player first, with their signed perpendicular distance
///   lateral = |o − r| · sin(φ(o − r) − φ(p − r))
/// — the quantity eq. 16's u_o takes the minimum of (the paper's u_o = min over O; its magnitude
/// min |lateral| is the clearance of the line). player == target: there is no line, so nothing
/// lies between: empty.
std::vector<ObjectBetween> objects_between(const Eigen::Vector2d& player,
                                           const Eigen::Vector2d& target,
                                           std::span<const Eigen::Vector2d> objects);

}  // namespace csf::fields
