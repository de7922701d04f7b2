// The field terms' formulas (documented term by term in terms.hpp and docs/fields.md), split
// into what a situation fixes (the constructor) and what a candidate position adds (the call).
// Each value is in [0, 1].
#include "csf/fields/bound_term.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace csf::fields {
namespace {

using Eigen::Vector2d;

// exp(−d² / (2 width²)) from d², without a square root; a zero width is a spike at 0.
double gaussian_squared(double d2, double width) {
  return width > 0.0 ? std::exp(-d2 / (2.0 * width * width)) : (d2 == 0.0 ? 1.0 : 0.0);
}

double gaussian(double d, double width) {
  return gaussian_squared(d * d, width);
}

double segment_distance(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

// Calls f(position) for every player of the set, goalkeepers included unless skip_keepers.
template <class F>
void for_players(const Situation& s, const PlayerSet& set, bool skip_keepers, F&& f) {
  const auto visit = [&](const std::vector<Player>& players) {
    for (const auto& pl : players) {
      if (!(skip_keepers && pl.goalkeeper)) f(pl.pose.position());
    }
  };
  if (set.teammates) visit(s.teammates);
  if (set.opponents) visit(s.opponents);
}

struct Bind {
  const TermContext& c;
  const Situation& s = *c.situation;

  bound::Term operator()(const BallDistance& t) const {
    return bound::Ring{s.ball, t.distance, t.width};
  }

  bound::Term operator()(const BallPoint& t) const {
    // Defensive: between the ball and the own goal. Offensive: the ball between the player and
    // the opponent goal, i.e. on the line from that goal through the ball, beyond the ball.
    const Vector2d defensive = c.area.own_goal() - s.ball;
    const Vector2d offensive = s.ball - c.area.opponent_goal();
    const double a_def = std::atan2(defensive.y(), defensive.x());
    const double a_off = std::atan2(offensive.y(), offensive.x());
    const double optimum = a_def + c.offence * model::normalize_angle(a_off - a_def);
    return bound::BallPoint{s.ball, Vector2d(std::cos(optimum), std::sin(optimum)), t.distance,
                            t.width, t.angle_width};
  }

  bound::Term operator()(const RepelPlayers& t) const {
    bound::Repel r{{}, t.distance};
    for_players(s, t.of, false, [&](const Vector2d& q) { r.references.push_back(q); });
    if (t.of.ball) r.references.push_back(s.ball);
    return r;
  }

  bound::Term operator()(const Behind& t) const {
    double rearmost = std::numeric_limits<double>::infinity();
    for_players(s, t.of, true, [&](const Vector2d& q) { rearmost = std::min(rearmost, q.x()); });
    if (t.of.ball) rearmost = std::min(rearmost, s.ball.x());
    bound::Behind b{std::nullopt, t.ahead_width, t.behind_width};
    if (std::isfinite(rearmost)) b.target_x = rearmost - t.margin;
    return b;
  }

  bound::Term operator()(const OwnHalf& t) const { return bound::OwnHalf{t.softness}; }

  bound::Term operator()(const Central& t) const {
    return bound::Central{t.follow_ball * s.ball.y(), t.width};
  }

  bound::Term operator()(const ActivePath& t) const {
    bound::ActivePath b{std::nullopt, t.width};
    const Player* active = s.active_player();
    if (active == nullptr || t.width <= 0.0) return b;
    Vector2d on = c.area.opponent_goal() - s.ball;
    const double n = on.norm();
    on = n > 1e-9 ? Vector2d(on / n) : Vector2d(1.0, 0.0);
    bound::ActivePath::Path& path = b.path.emplace();
    path.active = active->pose.position();
    path.ball = s.ball;
    path.beyond = s.ball + t.beyond_ball * on;
    const Vector2d grown = Vector2d::Constant(t.width);
    path.low = path.active.cwiseMin(path.ball).cwiseMin(path.beyond) - grown;
    path.high = path.active.cwiseMax(path.ball).cwiseMax(path.beyond) + grown;
    return b;
  }

  bound::Term operator()(const BehindAsideActive& t) const {
    bound::BehindAside b{std::nullopt, t.width};
    const Player* active = s.active_player();
    if (active == nullptr) return b;
    const Vector2d a = active->pose.position();
    b.points = {a + Vector2d(-t.back, t.aside), a + Vector2d(-t.back, -t.aside)};
    return b;
  }

  bound::Term operator()(const PassOffer& t) const {
    const double side = s.ball.y() > 0.0 ? -1.0 : 1.0;  // the far side from the ball
    return bound::Point{Vector2d(c.area.length / 2 - t.from_goal, side * t.aside), t.width};
  }

  bound::Term operator()(const OwnPenaltyArea& t) const {
    return bound::OutOfArea{-c.area.length / 2 + c.area.penalty_area_depth,
                            c.area.penalty_area_width / 2, t.margin};
  }
};

struct Evaluate {
  const Vector2d& p;

  double operator()(const bound::Ring& t) const {
    return gaussian((p - t.ball).norm() - t.distance, t.width);
  }

  double operator()(const bound::BallPoint& t) const {
    // The angle between p − ball and the optimal direction, in (−π, π]; 0 on the ball itself.
    const Vector2d d = p - t.ball;
    const double r = d.norm();
    const double off =
        r > 1e-9 ? std::atan2(t.optimum.x() * d.y() - t.optimum.y() * d.x(), t.optimum.dot(d))
                 : 0.0;
    if (!(t.width > 0.0 && t.angle_width > 0.0)) {
      return gaussian(r - t.distance, t.width) * gaussian(off, t.angle_width);
    }
    // The product of the two Gaussians as one exponential.
    const double dr = r - t.distance;
    return std::exp(-dr * dr / (2.0 * t.width * t.width) -
                    off * off / (2.0 * t.angle_width * t.angle_width));
  }

  double operator()(const bound::Repel& t) const {
    if (t.distance <= 0.0) return 1.0;
    // Only references nearer than `distance` lower the value: the others' smoothstep is 1.
    const double reach2 = t.distance * t.distance;
    double v = 1.0;
    for (const Vector2d& q : t.references) {
      const double d2 = (p - q).squaredNorm();
      if (d2 < reach2) v = std::min(v, smoothstep(std::sqrt(d2) / t.distance));
    }
    return v;
  }

  double operator()(const bound::Behind& t) const {
    if (!t.target_x) return 1.0;
    const double dx = p.x() - *t.target_x;
    return gaussian(dx, dx > 0.0 ? t.ahead_width : t.behind_width);
  }

  double operator()(const bound::OwnHalf& t) const {
    if (t.softness <= 0.0) return p.x() < 0.0 ? 1.0 : (p.x() == 0.0 ? 0.5 : 0.0);
    return 1.0 / (1.0 + std::exp(p.x() / t.softness));
  }

  double operator()(const bound::Central& t) const { return gaussian(p.y() - t.centre_y, t.width); }

  double operator()(const bound::ActivePath& t) const {
    if (!t.path) return 1.0;
    // Farther than `width` from the paths' bounding box is farther from the paths: smoothstep 1.
    if (p.x() < t.path->low.x() || p.y() < t.path->low.y() || p.x() > t.path->high.x() ||
        p.y() > t.path->high.y()) {
      return 1.0;
    }
    const double d = std::min(segment_distance(p, t.path->active, t.path->ball),
                              segment_distance(p, t.path->ball, t.path->beyond));
    return smoothstep(d / t.width);
  }

  double operator()(const bound::BehindAside& t) const {
    if (!t.points) return 0.0;
    // The better of the two points is the nearer one.
    return gaussian_squared(
        std::min((p - t.points->first).squaredNorm(), (p - t.points->second).squaredNorm()),
        t.width);
  }

  double operator()(const bound::Point& t) const {
    return gaussian_squared((p - t.point).squaredNorm(), t.width);
  }

  double operator()(const bound::OutOfArea& t) const {
    const double dx = p.x() - t.x_max, dy = std::abs(p.y()) - t.y_max;
    if (dx <= 0.0 && dy <= 0.0) return 0.0;  // inside
    const double outside = std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
    return t.margin > 0.0 ? smoothstep(outside / t.margin) : 1.0;
  }
};

}  // namespace

BoundTerm::BoundTerm(const TermShape& shape, const TermContext& context)
    : term_(std::visit(Bind{context}, shape)) {}

double BoundTerm::operator()(const Eigen::Vector2d& p) const {
  return std::visit(Evaluate{p}, term_);
}

void BoundTerm::accumulate(const std::vector<double>& xs, const std::vector<double>& ys,
                           double weight, std::vector<double>& values) const {
  const std::size_t nx = xs.size(), ny = ys.size();
  if (nx == 0 || ny == 0) return;
  const Dependence depends = dependence();
  std::visit(
      [&](const auto& term) {
        const auto at = [&](double x, double y) {
          const Vector2d p(x, y);
          return Evaluate{p}(term);
        };
        switch (depends) {
          case Dependence::x: {
            std::vector<double> column(nx);
            for (std::size_t ix = 0; ix < nx; ++ix) column[ix] = weight * at(xs[ix], ys[0]);
            for (std::size_t iy = 0; iy < ny; ++iy) {
              for (std::size_t ix = 0; ix < nx; ++ix) values[iy * nx + ix] += column[ix];
            }
            break;
          }
          case Dependence::y:
            for (std::size_t iy = 0; iy < ny; ++iy) {
              const double v = weight * at(xs[0], ys[iy]);
              for (std::size_t ix = 0; ix < nx; ++ix) values[iy * nx + ix] += v;
            }
            break;
          case Dependence::xy:
            for (std::size_t iy = 0; iy < ny; ++iy) {
              for (std::size_t ix = 0; ix < nx; ++ix) {
                values[iy * nx + ix] += weight * at(xs[ix], ys[iy]);
              }
            }
            break;
        }
      },
      term_);
}

Dependence BoundTerm::dependence() const {
  if (std::holds_alternative<bound::Behind>(term_) || std::holds_alternative<bound::OwnHalf>(term_))
    return Dependence::x;
  if (std::holds_alternative<bound::Central>(term_)) return Dependence::y;
  return Dependence::xy;
}

}  // namespace csf::fields
