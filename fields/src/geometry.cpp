// The one CGAL translation unit of csf::fields: the primitives every geometry query is built on,
// with the Epick kernel (exact predicates, double constructions). Exact predicates matter at the
// edges the queries care about: whether a viewer is on the goal line, whether a path touches a
// wall. Nothing needs exact constructions, so the much slower Epeck kernel is not used.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <CGAL/squared_distance_2.h>

#include <algorithm>
#include <boost/variant/get.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "csf/error.hpp"
#include "csf/fields/geometry.hpp"
#include "csf/fields/geometry_checks.hpp"

namespace csf::fields {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using CgalSegment = Kernel::Segment_2;

Point to_cgal(const Eigen::Vector2d& p) {
  return {p.x(), p.y()};
}
Eigen::Vector2d to_eigen(const Point& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}
CgalSegment to_cgal(const Segment& s) {
  return {to_cgal(s.a), to_cgal(s.b)};
}

// CGAL's segment intersection assumes two proper segments; a point needs the point test.
bool on_segment(const Eigen::Vector2d& p, const Segment& s) {
  if (s.a == s.b) return p == s.a;
  return to_cgal(s).has_on(to_cgal(p));
}

// The point of an intersection result (a point, or a segment of overlap) nearest to `from`.
template <class Result>
std::optional<double> nearest_in(const Result& result, const Eigen::Vector2d& from) {
  if (!result) return std::nullopt;
  if (const Point* p = boost::get<Point>(&*result)) return (to_eigen(*p) - from).norm();
  if (const CgalSegment* s = boost::get<CgalSegment>(&*result)) {
    return std::min((to_eigen(s->source()) - from).norm(), (to_eigen(s->target()) - from).norm());
  }
  return std::nullopt;
}

void require_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, std::string_view what) {
  if (a == b) {
    throw Error(ErrorCode::parameter_range,
                std::string(what) + ": the two points are the same, so they define no line");
  }
}

}  // namespace

Side side_of_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  checks::finite(a, "side_of_line: a");
  checks::finite(b, "side_of_line: b");
  checks::finite(p, "side_of_line: p");
  require_line(a, b, "side_of_line");
  switch (CGAL::orientation(to_cgal(a), to_cgal(b), to_cgal(p))) {
    case CGAL::LEFT_TURN:
      return Side::left;
    case CGAL::RIGHT_TURN:
      return Side::right;
    default:
      return Side::on;
  }
}

Eigen::Vector2d closest_point(const Eigen::Vector2d& p, const Segment& s) {
  checks::finite(p, "closest_point: p");
  checks::finite(s, "closest_point: segment");
  const Eigen::Vector2d d = s.b - s.a;
  const double len2 = d.squaredNorm();
  if (len2 == 0.0) return s.a;
  return s.a + std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0) * d;
}

double distance_to_segment(const Eigen::Vector2d& p, const Segment& s) {
  checks::finite(p, "distance_to_segment: p");
  checks::finite(s, "distance_to_segment: segment");
  if (s.a == s.b) return (p - s.a).norm();
  return std::sqrt(CGAL::to_double(CGAL::squared_distance(to_cgal(p), to_cgal(s))));
}

NearestSegment nearest_segment(const Eigen::Vector2d& p, std::span<const Segment> segments) {
  checks::finite(p, "nearest_segment: p");
  checks::finite(segments, "nearest_segment: segments");
  if (segments.empty()) {
    throw Error(ErrorCode::parameter_range, "nearest_segment: no segments to measure to");
  }
  const Point q = to_cgal(p);
  NearestSegment best;
  double best2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    const double d2 = s.a == s.b ? (p - s.a).squaredNorm()
                                 : CGAL::to_double(CGAL::squared_distance(q, to_cgal(s)));
    if (d2 < best2) {
      best2 = d2;
      best.index = i;
    }
  }
  best.distance = std::sqrt(best2);
  best.point = closest_point(p, segments[best.index]);
  return best;
}

NearestSegment nearest_on_polyline(const Eigen::Vector2d& p,
                                   std::span<const Eigen::Vector2d> vertices) {
  checks::finite(vertices, "nearest_on_polyline: vertices");
  if (vertices.empty()) {
    throw Error(ErrorCode::parameter_range, "nearest_on_polyline: the polyline has no vertex");
  }
  if (vertices.size() == 1) {
    const Segment point{vertices[0], vertices[0]};
    return nearest_segment(p, std::span<const Segment>(&point, 1));
  }
  std::vector<Segment> segments;
  segments.reserve(vertices.size() - 1);
  for (std::size_t i = 0; i + 1 < vertices.size(); ++i) {
    segments.push_back({vertices[i], vertices[i + 1]});
  }
  return nearest_segment(p, segments);
}

std::optional<double> first_contact(const Segment& path, const Segment& wall) {
  checks::finite(path, "first_contact: path");
  checks::finite(wall, "first_contact: wall");
  if (path.a == path.b) {
    return on_segment(path.a, wall) ? std::optional<double>(0.0) : std::nullopt;
  }
  if (wall.a == wall.b) {
    return on_segment(wall.a, path) ? std::optional<double>((wall.a - path.a).norm())
                                    : std::nullopt;
  }
  return nearest_in(CGAL::intersection(to_cgal(path), to_cgal(wall)), path.a);
}

std::optional<double> first_contact(const Segment& path, const Disc& disc) {
  checks::finite(path, "first_contact: path");
  checks::disc(disc, "first_contact: disc");
  const double r2 = disc.radius * disc.radius;
  const Point c = to_cgal(disc.centre);
  const double d2 = path.a == path.b ? (disc.centre - path.a).squaredNorm()
                                     : CGAL::to_double(CGAL::squared_distance(c, to_cgal(path)));
  if (d2 > r2) return std::nullopt;
  const Eigen::Vector2d ac = disc.centre - path.a;
  if (ac.squaredNorm() <= r2) return 0.0;  // starts inside
  // The line enters the disc where it is the radius away from the centre: along − half chord.
  const double len = path.length();
  const Eigen::Vector2d u = (path.b - path.a) / len;
  const double along = ac.dot(u);
  const double across2 = ac.squaredNorm() - along * along;
  return std::clamp(along - std::sqrt(std::max(0.0, r2 - across2)), 0.0, len);
}

std::optional<double> ray_hit(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                              const Segment& wall) {
  checks::finite(origin, "ray_hit: origin");
  checks::finite(direction, "ray_hit: direction");
  checks::finite(wall, "ray_hit: wall");
  if (direction.x() == 0.0 && direction.y() == 0.0) {
    throw Error(ErrorCode::parameter_range, "ray_hit: direction is the zero vector");
  }
  const Kernel::Ray_2 ray(to_cgal(origin), Kernel::Vector_2(direction.x(), direction.y()));
  if (wall.a == wall.b) {
    return ray.has_on(to_cgal(wall.a)) ? std::optional<double>((wall.a - origin).norm())
                                       : std::nullopt;
  }
  return nearest_in(CGAL::intersection(ray, to_cgal(wall)), origin);
}

Eigen::Vector2d mirror(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  checks::finite(p, "mirror: p");
  checks::finite(a, "mirror: a");
  checks::finite(b, "mirror: b");
  require_line(a, b, "mirror");
  const Eigen::Vector2d foot =
      to_eigen(Kernel::Line_2(to_cgal(a), to_cgal(b)).projection(to_cgal(p)));
  return 2.0 * foot - p;
}

}  // namespace csf::fields
