#pragma once
// Input checks shared by the geometry queries: each throws csf::Error(parameter_range) with a
// sentence naming the query's argument and its value, so bad input never turns into NaN.
#include <Eigen/Core>
#include <span>
#include <string_view>

#include "csf/fields/geometry.hpp"

namespace csf::fields::checks {

void finite(const Eigen::Vector2d& p, std::string_view what);
void finite(const Segment& s, std::string_view what);
void finite(std::span<const Segment> segments, std::string_view what);
void finite(std::span<const Eigen::Vector2d> points, std::string_view what);
/// A finite centre, a finite radius >= 0.
void disc(const Disc& d, std::string_view what);
void discs(std::span<const Disc> discs, std::string_view what);
/// A finite number >= 0 (a margin, a radius).
void non_negative(double value, std::string_view what);
/// A finite number > 0 (a coefficient, a length).
void positive(double value, std::string_view what);

}  // namespace csf::fields::checks
