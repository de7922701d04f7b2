// The field terms' formulas (documented term by term in docs/fields.md). Each is in [0, 1].
#include "csf/fields/terms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace csf::fields {
namespace {

using Eigen::Vector2d;

double gaussian(double d, double width) {
  return width > 0.0 ? std::exp(-d * d / (2.0 * width * width)) : (d == 0.0 ? 1.0 : 0.0);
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

struct Evaluate {
  const TermContext& c;
  const Vector2d& p;
  const Situation& s = *c.situation;

  double operator()(const BallDistance& t) const {
    return gaussian((p - s.ball).norm() - t.distance, t.width);
  }

  double operator()(const BallPoint& t) const {
    // Defensive: between the ball and the own goal. Offensive: the ball between the player and
    // the opponent goal, i.e. on the line from that goal through the ball, beyond the ball.
    const Vector2d defensive = c.area.own_goal() - s.ball;
    const Vector2d offensive = s.ball - c.area.opponent_goal();
    const double a_def = std::atan2(defensive.y(), defensive.x());
    const double a_off = std::atan2(offensive.y(), offensive.x());
    const double optimum = a_def + c.offence * model::normalize_angle(a_off - a_def);
    const Vector2d d = p - s.ball;
    const double r = d.norm();
    const double angle = r > 1e-9 ? std::atan2(d.y(), d.x()) : optimum;
    return gaussian(r - t.distance, t.width) *
           gaussian(model::normalize_angle(angle - optimum), t.angle_width);
  }

  double operator()(const RepelPlayers& t) const {
    double v = 1.0;
    for_players(s, t.of, false, [&](const Vector2d& q) {
      v = std::min(v, t.distance > 0.0 ? smoothstep((p - q).norm() / t.distance) : 1.0);
    });
    if (t.of.ball)
      v = std::min(v, t.distance > 0.0 ? smoothstep((p - s.ball).norm() / t.distance) : 1.0);
    return v;
  }

  double operator()(const Behind& t) const {
    double rearmost = std::numeric_limits<double>::infinity();
    for_players(s, t.of, true, [&](const Vector2d& q) { rearmost = std::min(rearmost, q.x()); });
    if (t.of.ball) rearmost = std::min(rearmost, s.ball.x());
    if (!std::isfinite(rearmost)) return 1.0;
    const double target = rearmost - t.margin;
    const double dx = p.x() - target;
    return gaussian(dx, dx > 0.0 ? t.ahead_width : t.behind_width);
  }

  double operator()(const OwnHalf& t) const {
    if (t.softness <= 0.0) return p.x() < 0.0 ? 1.0 : (p.x() == 0.0 ? 0.5 : 0.0);
    return 1.0 / (1.0 + std::exp(p.x() / t.softness));
  }

  double operator()(const Central& t) const {
    return gaussian(p.y() - t.follow_ball * s.ball.y(), t.width);
  }

  double operator()(const ActivePath& t) const {
    const Player* active = s.active_player();
    if (active == nullptr || t.width <= 0.0) return 1.0;
    const Vector2d a = active->pose.position();
    Vector2d on = c.area.opponent_goal() - s.ball;
    const double n = on.norm();
    on = n > 1e-9 ? Vector2d(on / n) : Vector2d(1.0, 0.0);
    const double d = std::min(segment_distance(p, a, s.ball),
                              segment_distance(p, s.ball, s.ball + t.beyond_ball * on));
    return smoothstep(d / t.width);
  }

  double operator()(const BehindAsideActive& t) const {
    const Player* active = s.active_player();
    if (active == nullptr) return 0.0;
    const Vector2d a = active->pose.position();
    const Vector2d left = a + Vector2d(-t.back, t.aside), right = a + Vector2d(-t.back, -t.aside);
    return std::max(gaussian((p - left).norm(), t.width), gaussian((p - right).norm(), t.width));
  }

  double operator()(const PassOffer& t) const {
    const double side = s.ball.y() > 0.0 ? -1.0 : 1.0;  // the far side from the ball
    const Vector2d point(c.area.length / 2 - t.from_goal, side * t.aside);
    return gaussian((p - point).norm(), t.width);
  }

  double operator()(const OwnPenaltyArea& t) const {
    const double x_max = -c.area.length / 2 + c.area.penalty_area_depth;
    const double y_max = c.area.penalty_area_width / 2;
    const double dx = p.x() - x_max, dy = std::abs(p.y()) - y_max;
    if (dx <= 0.0 && dy <= 0.0) return 0.0;  // inside
    const double outside = std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
    return t.margin > 0.0 ? smoothstep(outside / t.margin) : 1.0;
  }
};

}  // namespace

const std::vector<std::string>& term_kinds() {
  static const std::vector<std::string> kinds{
      "ball_distance", "ball_point",  "repel_players",       "behind",     "own_half",
      "central",       "active_path", "behind_aside_active", "pass_offer", "own_penalty_area"};
  return kinds;
}

double Phase::at(double ball_x) const {
  if (offensive_x <= defensive_x) return ball_x >= offensive_x ? 1.0 : 0.0;
  return std::clamp((ball_x - defensive_x) / (offensive_x - defensive_x), 0.0, 1.0);
}

double smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

double term_value(const TermShape& shape, const TermContext& context, const Eigen::Vector2d& p) {
  return std::visit(Evaluate{context, p}, shape);
}

}  // namespace csf::fields
