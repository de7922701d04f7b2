// Field geometry derived from the few figures in Field. Nothing here knows Box2D: the world,
// the sensor models and the pictures all read the same rectangles and poles.
#include "csf/sim/field.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include <csf/error.hpp>

namespace csf::sim {
namespace {

void require(bool ok, std::string_view what, double value, std::string_view rule) {
  if (!ok) {
    throw Error(ErrorCode::config_invalid, fmt::format("field.{} = {} {}", what, value, rule));
  }
}

void require_positive(std::string_view what, double value) {
  require(std::isfinite(value) && value > 0.0, what, value, "must be a positive number of metres");
}

// Positions from `from` towards `to`, spaced exactly `spacing`, none beyond `to`. Each position
// is computed from its index, not by accumulation, so rounding does not drift along a row.
std::vector<double> row_from(double from, double to, double spacing) {
  std::vector<double> out;
  const double dir = to >= from ? 1.0 : -1.0;
  for (int i = 0;; ++i) {
    const double p = from + dir * spacing * i;
    if ((to - p) * dir < -1e-12) break;
    out.push_back(p);
  }
  return out;
}

// A symmetric row on [-half, half]: exact spacing from both ends, meeting in the middle. The
// middle gap is the only one that may differ from the spacing (between s/2 and 5s/4).
std::vector<double> row_symmetric(double half, double spacing) {
  std::vector<double> positive = row_from(half, 0.0, spacing);
  std::vector<double> out;
  const double innermost = positive.back();
  const bool merge_middle = 2.0 * innermost < spacing / 2.0;
  if (merge_middle) positive.pop_back();
  for (double p : positive) out.push_back(p);
  if (merge_middle) out.push_back(0.0);
  for (auto it = positive.rbegin(); it != positive.rend(); ++it) out.push_back(-*it);
  return out;
}

}  // namespace

void Field::validate() const {
  require_positive("length", length);
  require_positive("width", width);
  require_positive("wall_height", wall_height);
  require_positive("wall_thickness", wall_thickness);
  require_positive("goal_width", goal_width);
  require_positive("goal_depth", goal_depth);
  require_positive("penalty_area_depth", penalty_area_depth);
  require_positive("penalty_area_width", penalty_area_width);
  require_positive("centre_circle_radius", centre_circle_radius);
  require(goal_width < width, "goal_width", goal_width,
          fmt::format("must be less than field.width = {}", width));
  require(penalty_area_width >= goal_width && penalty_area_width < width, "penalty_area_width",
          penalty_area_width,
          fmt::format("must lie in [field.goal_width = {}, field.width = {})", goal_width, width));
  require(penalty_area_depth < half_length(), "penalty_area_depth", penalty_area_depth,
          fmt::format("must be less than half the field.length = {}", length));
  require(centre_circle_radius < std::min(half_width(), half_length() - penalty_area_depth),
          "centre_circle_radius", centre_circle_radius,
          "must fit between the side lines and the penalty areas");
  if (boundary == Boundary::poles) {
    require_positive("pole_radius", pole_radius);
    require(std::isfinite(pole_spacing) && pole_spacing > 2.0 * pole_radius, "pole_spacing",
            pole_spacing, fmt::format("must exceed the pole diameter {}", 2.0 * pole_radius));
    require(std::isfinite(pole_offset) && pole_offset >= 0.0, "pole_offset", pole_offset,
            "must be a non-negative number of metres");
    const double needed = std::max(goal_depth + wall_thickness, pole_offset + pole_radius);
    require(std::isfinite(runoff) && runoff > needed, "runoff", runoff,
            fmt::format("must exceed {} so that goals and poles lie inside the hall", needed));
  }
  // Removed poles: valid, distinct indices into all_poles() (none on the walled field).
  const std::size_t pole_count = all_poles().size();
  std::vector<bool> seen(pole_count, false);
  for (std::size_t k = 0; k < removed_poles.size(); ++k) {
    const int i = removed_poles[k];
    const std::string key = fmt::format("removed_poles[{}]", k);
    require(i >= 0 && static_cast<std::size_t>(i) < pole_count, key, i,
            pole_count == 0 ? std::string("names a pole, but this field has none")
                            : fmt::format("must be an index below the {} poles", pole_count));
    require(!seen[static_cast<std::size_t>(i)], key, i, "removes a pole already removed");
    seen[static_cast<std::size_t>(i)] = true;
  }
}

Field Field::of_rules(std::string_view year) {
  if (year == "2001") return rules_2001();
  if (year == "2002") return rules_2002();
  throw Error(ErrorCode::parameter_range,
              fmt::format("field = '{}' must be 2001 (walls) or 2002 (poles)", year));
}

Rect Field::playing_area() const {
  return {-half_length(), -half_width(), half_length(), half_width()};
}

Eigen::Vector2d nearest_exit(const Field& field, const Rect& area, double margin, double inset,
                             const Eigen::Vector2d& p) {
  if (!area.contains(p, margin)) return p;
  const std::array<Eigen::Vector2d, 4> exits{
      Eigen::Vector2d(area.x_max + margin, p.y()), Eigen::Vector2d(area.x_min - margin, p.y()),
      Eigen::Vector2d(p.x(), area.y_max + margin), Eigen::Vector2d(p.x(), area.y_min - margin)};
  const Rect reachable = field.playing_area();
  Eigen::Vector2d best = p;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& e : exits) {
    if (!reachable.contains(e, -inset)) continue;
    if ((e - p).norm() < best_distance) best_distance = (e - p).norm(), best = e;
  }
  return best;
}

Rect Field::outer_bounds() const {
  if (boundary == Boundary::poles) {
    return {-half_length() - runoff, -half_width() - runoff, half_length() + runoff,
            half_width() + runoff};
  }
  return {-half_length() - goal_depth, -half_width(), half_length() + goal_depth, half_width()};
}

bool Field::inside_bounds(const Eigen::Vector2d& p) const {
  if (boundary == Boundary::poles) return outer_bounds().contains(p);
  return playing_area().contains(p) || goal(End::own).inside.contains(p) ||
         goal(End::opponent).inside.contains(p);
}

GoalColour Field::goal_colour(End end) const {
  const GoalColour other =
      opponent_goal_colour == GoalColour::blue ? GoalColour::yellow : GoalColour::blue;
  return end == End::opponent ? opponent_goal_colour : other;
}

Goal Field::goal(End end) const {
  const double s = end == End::opponent ? 1.0 : -1.0;  // which end, as a sign of x
  const double g = goal_width / 2;
  Goal out;
  out.colour = goal_colour(end);
  out.end = end;
  out.centre = {s * half_length(), 0.0};
  // Looking into the goal at +x, left is +y; at −x, left is −y.
  out.left_post = {s * half_length(), s * g};
  out.right_post = {s * half_length(), -s * g};
  const double x0 = s * half_length(), x1 = s * (half_length() + goal_depth);
  out.inside = {std::min(x0, x1), -g, std::max(x0, x1), g};
  return out;
}

Rect Field::penalty_area(End end) const {
  const double s = end == End::opponent ? 1.0 : -1.0;
  const double x0 = s * half_length(), x1 = s * (half_length() - penalty_area_depth);
  return {std::min(x0, x1), -penalty_area_width / 2, std::max(x0, x1), penalty_area_width / 2};
}

Rect Field::half(End end) const {
  return end == End::opponent ? Rect{0.0, -half_width(), half_length(), half_width()}
                              : Rect{-half_length(), -half_width(), 0.0, half_width()};
}

std::vector<Rect> Field::wall_blocks() const {
  const double L = half_length(), W = half_width(), t = wall_thickness, g = goal_width / 2,
               d = goal_depth;
  std::vector<Rect> out;
  for (double s : {1.0, -1.0}) {  // +x end first, then −x: a fixed order for determinism
    auto mirrored = [s](Rect r) {
      if (s > 0) return r;
      return Rect{-r.x_max, r.y_min, -r.x_min, r.y_max};
    };
    // Goal side walls (from the goal line to behind the back wall) and the back wall.
    out.push_back(mirrored({L, g, L + d + t, g + t}));
    out.push_back(mirrored({L, -g - t, L + d + t, -g}));
    out.push_back(mirrored({L + d, -g - t, L + d + t, g + t}));
    if (boundary == Boundary::walls) {
      // End walls beside the goal, up to the outer corner of the side walls.
      out.push_back(mirrored({L, g, L + t, W + t}));
      out.push_back(mirrored({L, -W - t, L + t, -g}));
    }
  }
  if (boundary == Boundary::walls) {
    out.push_back({-L - t, W, L + t, W + t});
    out.push_back({-L - t, -W - t, L + t, -W});
  } else {
    const Rect h = outer_bounds();
    out.push_back({h.x_min - t, h.y_max, h.x_max + t, h.y_max + t});
    out.push_back({h.x_min - t, h.y_min - t, h.x_max + t, h.y_min});
    out.push_back({h.x_max, h.y_min, h.x_max + t, h.y_max});
    out.push_back({h.x_min - t, h.y_min, h.x_min, h.y_max});
  }
  return out;
}

std::vector<Pole> Field::poles() const {
  std::vector<Pole> all = all_poles();
  if (removed_poles.empty()) return all;
  std::vector<bool> removed(all.size(), false);
  for (int i : removed_poles) {
    if (i >= 0 && static_cast<std::size_t>(i) < all.size())
      removed[static_cast<std::size_t>(i)] = true;
  }
  std::vector<Pole> out;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (!removed[i]) out.push_back(all[i]);
  }
  return out;
}

void Field::remove_every_other_pole() {
  removed_poles.clear();
  const auto n = static_cast<int>(all_poles().size());
  for (int i = 1; i < n; i += 2) removed_poles.push_back(i);
}

std::vector<Pole> Field::all_poles() const {
  std::vector<Pole> out;
  if (boundary != Boundary::poles) return out;
  const double px = half_length() + pole_offset, py = half_width() + pole_offset;
  // Side lines, corner to corner.
  for (double sy : {1.0, -1.0}) {
    for (double x : row_symmetric(px, pole_spacing)) out.push_back({{x, sy * py}, pole_radius});
  }
  // End lines, from each corner towards the goal; the corner poles are already placed, and a
  // pole must clear the goal side wall.
  const double stop = goal_width / 2 + wall_thickness + pole_radius;
  for (double sx : {1.0, -1.0}) {
    for (double sy : {1.0, -1.0}) {
      const std::vector<double> ys = row_from(py, stop, pole_spacing);
      for (std::size_t i = 1; i < ys.size(); ++i) {
        out.push_back({{sx * px, sy * ys[i]}, pole_radius});
      }
    }
  }
  return out;
}

std::vector<Segment> Field::line_markings() const {
  const double L = half_length(), W = half_width();
  std::vector<Segment> out = {
      {{-L, -W}, {L, -W}}, {{L, -W}, {L, W}},     {{L, W}, {-L, W}},
      {{-L, W}, {-L, -W}}, {{0.0, -W}, {0.0, W}},
  };
  for (End end : {End::own, End::opponent}) {
    const Rect p = penalty_area(end);
    const double inner = end == End::opponent ? p.x_min : p.x_max;
    const double line = end == End::opponent ? p.x_max : p.x_min;
    out.push_back({{line, p.y_min}, {inner, p.y_min}});
    out.push_back({{inner, p.y_min}, {inner, p.y_max}});
    out.push_back({{inner, p.y_max}, {line, p.y_max}});
  }
  return out;
}

}  // namespace csf::sim
