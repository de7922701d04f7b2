#pragma once
// Plane geometry of the field for potential fields and skills (paper IV-A, IV-D): distances to
// segments, the side of a line a point lies on, first contacts of a path with walls and discs,
// mirror images. A plain interface: Eigen vectors and small structs in, numbers out. CGAL does
// the work behind it (fields/src/geometry.cpp, the one CGAL translation unit) and never shows up
// in a header, so users do not pay CGAL's compile time.
//
// Field coordinates as csf::model::Pose2D: origin at the centre spot, x towards the opponent
// goal, y to the left, metres, radians. Every query checks its input: a non-finite coordinate, a
// negative radius and the like are csf::Error(ErrorCode::parameter_range) naming the argument.
// Degenerate but meaningful input (a zero-length segment is a point) is answered, not refused.
// The richer queries are in geometry_sight.hpp, geometry_goal.hpp and geometry_rebound.hpp.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>

namespace csf::fields {

/// A straight segment from a to b: a wall face, a goal mouth, a leg of a shot.
struct Segment {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();

  double length() const { return (b - a).norm(); }
};

/// A round obstacle: a robot (the paper's players are treated as discs), a pole.
struct Disc {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;  // m, >= 0
};

/// Where a point lies relative to the directed line through a towards b. Decided with exact
/// predicates: "on" means exactly collinear, not "within a tolerance".
enum class Side { left, right, on };

/// Side of p relative to the line a→b; a == b (no line) is csf::Error.
Side side_of_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p);

/// The point of the segment nearest to p (a zero-length segment: its one point).
Eigen::Vector2d closest_point(const Eigen::Vector2d& p, const Segment& s);

/// Euclidean distance from p to the segment.
double distance_to_segment(const Eigen::Vector2d& p, const Segment& s);

/// The nearest of several segments: which one, how far, and the nearest point on it.
struct NearestSegment {
  std::size_t index = 0;  // into the segments given; for a polyline, segment i runs from vertex i
  double distance = 0.0;  // m
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
};

/// The segment nearest to p; ties go to the lowest index. No segments is csf::Error.
NearestSegment nearest_segment(const Eigen::Vector2d& p, std::span<const Segment> segments);

/// The nearest point of the polyline through the vertices (one vertex: that point). No vertex is
/// csf::Error.
NearestSegment nearest_on_polyline(const Eigen::Vector2d& p,
                                   std::span<const Eigen::Vector2d> vertices);

/// Distance along path (from path.a) to its first point in common with the wall segment, touching
/// included; nullopt if they do not meet. A path along the wall meets it where the overlap begins.
std::optional<double> first_contact(const Segment& path, const Segment& wall);

/// Distance along path (from path.a) to its first point in the closed disc, touching included
/// (0 if path.a is inside); nullopt if the path misses it.
std::optional<double> first_contact(const Segment& path, const Disc& disc);

/// Distance along the ray from origin in direction (any non-zero length) to the first point of
/// the wall segment, touching included; nullopt if the ray misses it.
std::optional<double> ray_hit(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                              const Segment& wall);

/// p mirrored at the line through a and b (a != b).
Eigen::Vector2d mirror(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b);

}  // namespace csf::fields
