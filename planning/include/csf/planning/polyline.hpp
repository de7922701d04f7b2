#pragma once
// Measures along a path given as a polyline of waypoints; shared by the follower, the
// replanning policy and the coordination's timing.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace csf::planning {

using Polyline = std::vector<Eigen::Vector2d>;

/// Sum of the segment lengths; 0 for fewer than two points.
double length(const Polyline& path);

/// The point `s` metres along the path from its first point, clamped to [0, length]. An empty
/// path has no points: the result is the origin.
Eigen::Vector2d point_at(const Polyline& path, double s);

/// Arc length (from the first point) of the path point closest to `p`.
double closest_arc_length(const Polyline& path, const Eigen::Vector2d& p);

/// Distance from `p` to the path (to its only point for a one-point path).
double distance_to(const Polyline& path, const Eigen::Vector2d& p);

/// The rest of the path seen from `p`: `p` itself, then every waypoint beyond the closest point.
Polyline remaining(const Polyline& path, const Eigen::Vector2d& p);

/// At most `most` of the waypoints (most ≥ 2), evenly spread by index, the first and the last
/// kept: a densified path made short enough to send (csf::model::kMaxPathWaypoints).
Polyline thinned(const Polyline& path, std::size_t most);

}  // namespace csf::planning
