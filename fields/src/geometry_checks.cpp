// Input checks of the geometry queries (see geometry_checks.hpp). The queries run thousands of
// times per cycle, so a check costs a comparison; the message is only formatted on failure.
#include "csf/fields/geometry_checks.hpp"

#include <fmt/format.h>

#include <cmath>

#include "csf/error.hpp"

namespace csf::fields::checks {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& value, std::string_view rule) {
  throw Error(ErrorCode::parameter_range, fmt::format("{} = {} {}", what, value, rule));
}

bool ok(const Eigen::Vector2d& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}
bool ok(const Segment& s) {
  return ok(s.a) && ok(s.b);
}
bool ok(const Disc& d) {
  return ok(d.centre) && std::isfinite(d.radius) && d.radius >= 0.0;
}

std::string indexed(std::string_view what, std::size_t i) {
  return fmt::format("{}[{}]", what, i);
}

}  // namespace

void finite(const Eigen::Vector2d& p, std::string_view what) {
  if (!ok(p))
    fail(std::string(what), fmt::format("({}, {})", p.x(), p.y()), "must be a finite point");
}

void finite(const Segment& s, std::string_view what) {
  if (!ok(s)) {
    fail(std::string(what), fmt::format("({}, {})–({}, {})", s.a.x(), s.a.y(), s.b.x(), s.b.y()),
         "must have finite end points");
  }
}

void finite(std::span<const Segment> segments, std::string_view what) {
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (!ok(segments[i])) finite(segments[i], indexed(what, i));
  }
}

void finite(std::span<const Eigen::Vector2d> points, std::string_view what) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!ok(points[i])) finite(points[i], indexed(what, i));
  }
}

void disc(const Disc& d, std::string_view what) {
  if (ok(d)) return;
  finite(d.centre, fmt::format("{}.centre", what));
  non_negative(d.radius, fmt::format("{}.radius", what));
}

void discs(std::span<const Disc> discs, std::string_view what) {
  for (std::size_t i = 0; i < discs.size(); ++i) {
    if (!ok(discs[i])) disc(discs[i], indexed(what, i));
  }
}

void non_negative(double value, std::string_view what) {
  if (!std::isfinite(value) || value < 0.0) {
    fail(std::string(what), fmt::format("{}", value), "must be a finite number >= 0");
  }
}

void positive(double value, std::string_view what) {
  if (!std::isfinite(value) || value <= 0.0) {
    fail(std::string(what), fmt::format("{}", value), "must be a finite number > 0");
  }
}

}  // namespace csf::fields::checks
