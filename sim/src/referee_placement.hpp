#pragma once
// Where the referee puts robots and ball, and the body geometry its rules share (internal to
// csf_sim; the rules themselves are in referee.cpp, documented in csf/sim/referee.hpp). Every
// placement goes through the World's own checks.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "csf/model/geometry.hpp"
#include "csf/sim/field.hpp"
#include "csf/sim/referee.hpp"
#include "csf/sim/world.hpp"

namespace csf::sim::referee_detail {

inline const char* team_name(Team team) {
  return team == Team::own ? "own" : "opponent";
}

using Corners = std::array<Eigen::Vector2d, 4>;

/// The body rectangle (flippers not counted) of a robot at `pose`.
Corners body_corners(const csf::model::Pose2D& pose, double length, double width);
/// Whether a convex quadrilateral and an axis-aligned rectangle share any point.
bool overlaps(const Corners& q, const Rect& r);
/// Distance from a point to a robot's body rectangle (0 inside).
double distance_to_body(const csf::model::Pose2D& pose, double length, double width,
                        const Eigen::Vector2d& p);

/// Puts the ball still on the first of `spots` clear of robots, else on the first where it fits.
/// Returns the spot, or nothing if it fits nowhere (the ball then stays where it is).
std::optional<Eigen::Vector2d> place_ball_on_first_free(World& world,
                                                        const std::vector<Eigen::Vector2d>& spots,
                                                        double clearance);
/// Neutral spots for a dropped ball, nearest to `from` first (ties: the listed order).
std::vector<Eigen::Vector2d> neutral_spots(const Field& field, const Eigen::Vector2d& from);
/// Where a ball that left the field (2002) is put back: its position clamped into the field
/// shrunk by `inset`, then along the line it crossed in 0.25 m steps, alternating sides.
std::vector<Eigen::Vector2d> put_back_spots(const Field& field, const Eigen::Vector2d& ball,
                                            double ball_radius, double inset);

/// Moves every robot to its kick-off pose and the ball to the centre spot.
void place_kick_off(World& world, Team kicking, const std::vector<int>& goalkeepers);
/// Places the robot just outside the penalty area at `end`, towards the field, keeping its
/// heading; tries further spots if that one is taken. Returns the pose, or nothing.
std::optional<csf::model::Pose2D> place_outside_area(World& world, int robot, End end);

}  // namespace csf::sim::referee_detail
