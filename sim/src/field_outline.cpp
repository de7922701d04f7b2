// The a-priori line model of the field: visible wall faces and the pole outline (see
// field_outline.hpp for the rules).
#include "csf/sim/field_outline.hpp"

#include <algorithm>
#include <cstddef>

namespace csf::sim {
namespace {

// How far in front of a face its free side is probed. Far below any figure of a field (mm), far
// above the rounding of the coordinates (1e-15 m).
constexpr double kProbe = 1e-6;

bool strictly_inside(const Rect& r, const Eigen::Vector2d& p) {
  return p.x() > r.x_min && p.x() < r.x_max && p.y() > r.y_min && p.y() < r.y_max;
}

// One face of a block: the axis it runs along (0: x, 1: y), its fixed coordinate on the other
// axis, its extent [lo, hi] and the outward normal's sign on the fixed axis.
struct Face {
  int along;
  double fixed, lo, hi, outward;

  Eigen::Vector2d point(double s) const {
    return along == 0 ? Eigen::Vector2d(s, fixed) : Eigen::Vector2d(fixed, s);
  }
  Eigen::Vector2d normal() const {
    return along == 0 ? Eigen::Vector2d(0.0, outward) : Eigen::Vector2d(outward, 0.0);
  }
  // a → b with the outward (free) side on the left: left of a direction d is (−d.y, d.x).
  Segment segment(double from, double to) const {
    const Eigen::Vector2d n = normal();
    const Eigen::Vector2d forward(n.y(), -n.x());  // turning it left gives n
    Eigen::Vector2d a = point(from), b = point(to);
    if ((b - a).dot(forward) < 0.0) std::swap(a, b);
    return {a, b};
  }
};

std::vector<Face> faces_of(const Rect& r) {
  return {{0, r.y_min, r.x_min, r.x_max, -1.0},
          {1, r.x_max, r.y_min, r.y_max, +1.0},
          {0, r.y_max, r.x_min, r.x_max, +1.0},
          {1, r.x_min, r.y_min, r.y_max, -1.0}};
}

// Every coordinate along the face's axis where visibility may change: the edges of all blocks
// and of the regions inside_bounds() is made of.
std::vector<double> breakpoints(const Face& f, const std::vector<Rect>& blocks,
                                const std::vector<Rect>& regions) {
  std::vector<double> cuts{f.lo, f.hi};
  auto add = [&](const Rect& r) {
    const double edges[2] = {f.along == 0 ? r.x_min : r.y_min, f.along == 0 ? r.x_max : r.y_max};
    for (double c : edges) {
      if (c > f.lo && c < f.hi) cuts.push_back(c);
    }
  };
  for (const Rect& r : blocks) add(r);
  for (const Rect& r : regions) add(r);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  return cuts;
}

// Joins segments that continue each other on the same line with the same orientation (pieces of
// one physical face owned by different blocks, e.g. the end wall beside a goal and the end of the
// goal side wall). Faces are axis-aligned, so "the same line" is exact up to rounding.
void join_continuations(std::vector<Segment>& segments) {
  auto same = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return (p - q).norm() < 1e-9;
  };
  for (bool joined = true; joined;) {
    joined = false;
    for (std::size_t i = 0; i < segments.size() && !joined; ++i) {
      for (std::size_t j = 0; j < segments.size() && !joined; ++j) {
        if (i == j || !same(segments[i].b, segments[j].a)) continue;
        const Eigen::Vector2d di = (segments[i].b - segments[i].a).normalized();
        const Eigen::Vector2d dj = (segments[j].b - segments[j].a).normalized();
        if (di.dot(dj) < 1.0 - 1e-12) continue;
        segments[i].b = segments[j].b;
        segments.erase(segments.begin() + static_cast<std::ptrdiff_t>(j));
        joined = true;
      }
    }
  }
}

}  // namespace

std::vector<Segment> visible_wall_faces(const Field& field) {
  const std::vector<Rect> blocks = field.wall_blocks();
  // The rectangles whose union inside_bounds() is; only their edges matter here.
  std::vector<Rect> regions{field.outer_bounds()};
  if (field.boundary == Boundary::walls) {
    regions = {field.playing_area(), field.goal(End::own).inside, field.goal(End::opponent).inside};
  }
  auto free_and_reachable = [&](const Eigen::Vector2d& p) {
    if (!field.inside_bounds(p)) return false;
    return std::none_of(blocks.begin(), blocks.end(),
                        [&](const Rect& r) { return strictly_inside(r, p); });
  };

  // Where blocks share a face (both ends of a goal side wall), the piece belongs to the first
  // block in the list whose inside lies just behind it, so it is reported once.
  auto owned_by = [&](std::size_t index, const Eigen::Vector2d& behind) {
    for (std::size_t k = 0; k < index; ++k) {
      if (strictly_inside(blocks[k], behind)) return false;
    }
    return true;
  };

  std::vector<Segment> out;
  for (std::size_t index = 0; index < blocks.size(); ++index) {
    for (const Face& f : faces_of(blocks[index])) {
      const std::vector<double> cuts = breakpoints(f, blocks, regions);
      // Join consecutive visible pieces into one segment.
      std::size_t start = 0;
      bool open = false;
      for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const Eigen::Vector2d mid = f.point((cuts[i] + cuts[i + 1]) / 2);
        const bool visible = free_and_reachable(mid + kProbe * f.normal()) &&
                             owned_by(index, mid - kProbe * f.normal());
        if (visible && !open) start = i;
        if (!visible && open) out.push_back(f.segment(cuts[start], cuts[i]));
        open = visible;
      }
      if (open) out.push_back(f.segment(cuts[start], cuts.back()));
    }
  }
  join_continuations(out);
  return out;
}

std::vector<Segment> pole_outline(const Field& field) {
  if (field.boundary != Boundary::poles) return {};
  const double x = field.half_length() + field.pole_offset;
  const double y = field.half_width() + field.pole_offset;
  return {{{x, y}, {-x, y}}, {{x, -y}, {x, y}}, {{-x, -y}, {x, -y}}, {{-x, y}, {-x, -y}}};
}

std::vector<Rect> reachable_regions(const Field& field) {
  if (field.boundary == Boundary::poles) return {field.outer_bounds()};
  return {field.playing_area(), field.goal(End::own).inside, field.goal(End::opponent).inside};
}

}  // namespace csf::sim
