// Rebound shots and shot traces (see geometry_rebound.hpp). Worked in the wall's frame: `along`
// from wall.a towards wall.b, `height` away from the wall's line on the side of the shot.
#include "csf/fields/geometry_rebound.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "csf/error.hpp"
#include "csf/fields/geometry_checks.hpp"

namespace csf::fields {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2;

struct WallFrame {
  Eigen::Vector2d origin, along, normal;  // normal points to the side of the shot

  double u(const Eigen::Vector2d& p) const { return (p - origin).dot(along); }
  double h(const Eigen::Vector2d& p) const { return (p - origin).dot(normal); }
};

void require_wall(const Segment& wall, std::string_view what) {
  checks::finite(wall, what);
  if (wall.a == wall.b) {
    throw Error(ErrorCode::parameter_range,
                std::string(what) + " has zero length, so there is no wall line to rebound from");
  }
}

// The bounce position along the wall (0 to len) for k != 1: the root of
//   f(x) = angle_out(x) − k · angle_in(x),
// which grows monotonically as x moves from below the start to below the target. The bracket is
// cut to the wall first, so that a wall whose bounce point would lie beyond its ends costs two
// evaluations. nullopt if the root is not on the wall between the two (also: k too small for a
// steep target, too large for a steep start, or start and target on one normal).
std::optional<double> calibrated_bounce(double us, double hs, double ut, double ht, double k,
                                        double len) {
  if (std::max(us, ut) < 0.0 || std::min(us, ut) > len) return std::nullopt;
  auto f = [&](double x) {
    return std::atan2(ht, std::abs(ut - x)) - k * std::atan2(hs, std::abs(x - us));
  };
  double lo = std::clamp(us, 0.0, len), hi = std::clamp(ut, 0.0, len);  // f(lo) <= 0 <= f(hi)
  if (f(lo) > 0.0 || f(hi) < 0.0) return std::nullopt;
  while (std::abs(hi - lo) > 1e-12) {  // bisection; f is continuous as both heights are > 0
    const double mid = lo + (hi - lo) / 2;
    if (mid == lo || mid == hi) break;
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return lo + (hi - lo) / 2;
}

}  // namespace

std::optional<Rebound> rebound(const Eigen::Vector2d& start, const Eigen::Vector2d& target,
                               const Segment& wall, double k) {
  checks::finite(start, "rebound: start");
  checks::finite(target, "rebound: target");
  require_wall(wall, "rebound: wall");
  checks::positive(k, "rebound: k");
  const Side side = side_of_line(wall.a, wall.b, start);
  if (side == Side::on || side_of_line(wall.a, wall.b, target) != side) return std::nullopt;

  const double len = wall.length();
  WallFrame w{wall.a, (wall.b - wall.a) / len, {}};
  w.normal = Eigen::Vector2d(-w.along.y(), w.along.x()) * (side == Side::left ? 1.0 : -1.0);
  Eigen::Vector2d bounce;
  if (k == 1.0) {
    // Billiard: the bounce is where the line to the target's mirror image crosses the wall.
    const Eigen::Vector2d image = mirror(target, wall.a, wall.b);
    const std::optional<double> at = first_contact(Segment{start, image}, wall);
    if (!at) return std::nullopt;
    bounce = start + *at * (image - start).normalized();
  } else {
    const std::optional<double> x =
        calibrated_bounce(w.u(start), w.h(start), w.u(target), w.h(target), k, len);
    if (!x) return std::nullopt;
    bounce = wall.a + *x * w.along;
  }

  Rebound out;
  out.bounce = bounce;
  out.incoming = {start, bounce};
  out.outgoing = {bounce, target};
  out.angle_in = std::atan2(w.h(start), std::abs(w.u(bounce) - w.u(start)));
  out.angle_out = std::atan2(w.h(target), std::abs(w.u(target) - w.u(bounce)));
  out.length = out.incoming.length() + out.outgoing.length();
  return out;
}

std::vector<Rebound> rebounds(const Eigen::Vector2d& start, const Eigen::Vector2d& target,
                              std::span<const Segment> walls, double k) {
  std::vector<Rebound> out;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    if (std::optional<Rebound> r = rebound(start, target, walls[i], k)) {
      r->wall = i;
      out.push_back(*r);
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Rebound& x, const Rebound& y) { return x.length < y.length; });
  return out;
}

ShotTrace trace_shot(const Eigen::Vector2d& start, const Eigen::Vector2d& direction,
                     std::span<const Segment> walls, double max_length, int max_bounces, double k) {
  checks::finite(start, "trace_shot: start");
  checks::finite(direction, "trace_shot: direction");
  checks::finite(walls, "trace_shot: walls");
  checks::positive(max_length, "trace_shot: max_length");
  checks::non_negative(max_bounces, "trace_shot: max_bounces");
  checks::positive(k, "trace_shot: k");
  if (direction.norm() == 0.0) {
    throw Error(ErrorCode::parameter_range, "trace_shot: direction is the zero vector");
  }

  ShotTrace out;
  Eigen::Vector2d p = start, d = direction.normalized();
  std::optional<std::size_t> last;  // the wall just left: a ray cannot meet a straight wall twice
  while (true) {
    const double remaining = max_length - out.length;
    std::optional<std::size_t> hit;
    double at = remaining;
    for (std::size_t i = 0; i < walls.size(); ++i) {
      if (i == last || walls[i].a == walls[i].b) continue;
      const std::optional<double> s = ray_hit(p, d, walls[i]);
      // s > 0: a wall through the point just bounced at (a corner) is not hit again at once.
      if (s && *s > 1e-12 && *s < at) {
        at = *s;
        hit = i;
      }
    }
    const Eigen::Vector2d end = p + at * d;
    out.legs.push_back({p, end});
    out.length += at;
    if (!hit || static_cast<int>(out.walls.size()) == max_bounces) break;
    out.walls.push_back(*hit);

    const Segment& wall = walls[*hit];
    const Eigen::Vector2d t = (wall.b - wall.a).normalized();
    const Eigen::Vector2d n(-t.y(), t.x());
    const double dt = d.dot(t), dn = d.dot(n);
    if (dt == 0.0) {
      d = -d;  // head-on: straight back
    } else {
      const double out_angle = std::min(kHalfPi, k * std::atan2(std::abs(dn), std::abs(dt)));
      d = std::cos(out_angle) * std::copysign(1.0, dt) * t -
          std::sin(out_angle) * std::copysign(1.0, dn) * n;
    }
    p = end;
    last = hit;
  }
  return out;
}

}  // namespace csf::fields
