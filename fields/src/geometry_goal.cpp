// Free angular intervals of a goal mouth (see geometry_goal.hpp).
//
// Angles are handled relative to the bearing of the mouth's midpoint from the viewer, so that a
// goal seen across the ±π cut (the own goal at −x) needs no special case: from in front the mouth
// spans less than π around 0. Each disc shadows one interval of those angles (the directions in
// which the segment viewer → goal line meets the disc form a convex set, its tangent cone cut by
// the line); the free intervals are the mouth minus the union of the shadows.
#include "csf/fields/geometry_goal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "csf/error.hpp"
#include "csf/fields/geometry_checks.hpp"
#include "csf/model/geometry.hpp"

namespace csf::fields {
namespace {

using csf::model::normalize_angle;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Free intervals narrower than this are rounding residue of touching shadows, not gaps.
constexpr double kMinWidth = 1e-12;

struct Interval {
  double lo, hi;  // relative angles, lo <= hi
};

// The viewer's frame of the mouth: reference bearing, the goal line, and how deep points lie.
struct MouthFrame {
  Eigen::Vector2d viewer, right, left;
  double reference = 0.0;     // bearing of the mouth's midpoint
  Eigen::Vector2d along;      // unit, right post → left post
  Eigen::Vector2d inward;     // unit normal of the goal line, pointing into the goal
  double lo = 0.0, hi = 0.0;  // relative angles of the right and the left post

  double relative(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - viewer;
    return normalize_angle(std::atan2(d.y(), d.x()) - reference);
  }
  // > 0 on the field side of the goal line, < 0 behind it.
  double depth(const Eigen::Vector2d& p) const { return (right - p).dot(inward); }
  // Where the direction at relative angle a (within the mouth) meets the goal line, clamped to
  // the mouth against rounding next to the posts.
  Eigen::Vector2d goal_point(double a) const {
    if (a <= lo) return right;
    if (a >= hi) return left;
    const Eigen::Vector2d u(std::cos(reference + a), std::sin(reference + a));
    const double towards = u.dot(inward);
    if (towards <= 0.0) return a - lo < hi - a ? right : left;
    const Eigen::Vector2d hit = viewer + depth(viewer) / towards * u;
    const double t = std::clamp((hit - right).dot(along), 0.0, (left - right).norm());
    return right + t * along;
  }
};

// The shadow of a disc that does not contain the viewer, in relative angles; nullopt if it casts
// none on the goal line.
std::optional<Interval> shadow(const MouthFrame& f, const Eigen::Vector2d& c, double r) {
  const double dc = f.depth(c);
  if (dc <= -r) return std::nullopt;  // wholly behind the goal line (or touching it from behind)
  const double d = (c - f.viewer).norm();
  const double beta = f.relative(c);
  const double alpha = std::asin(std::min(1.0, r / d));
  if (dc >= r) return Interval{beta - alpha, beta + alpha};  // wholly in front: the tangent cone
  // Straddling the goal line: the shadow reaches from the tangent directions whose tangent point
  // is in front of the line and the directions of the disc's chord on the line, whichever lie
  // outermost (offsets from beta, all within ±alpha).
  double lo = alpha, hi = -alpha;
  auto take = [&](double offset) {
    lo = std::min(lo, offset);
    hi = std::max(hi, offset);
  };
  const double tangent_length = std::sqrt(std::max(0.0, d * d - r * r));
  for (double side : {-1.0, 1.0}) {
    const double a = f.reference + beta + side * alpha;
    const Eigen::Vector2d t = f.viewer + tangent_length * Eigen::Vector2d(std::cos(a), std::sin(a));
    if (f.depth(t) >= 0.0) take(side * alpha);
  }
  const Eigen::Vector2d foot = c + dc * f.inward;
  const double half_chord = std::sqrt(std::max(0.0, r * r - dc * dc));
  for (double side : {-1.0, 1.0}) {
    take(std::clamp(normalize_angle(f.relative(foot + side * half_chord * f.along) - beta), -alpha,
                    alpha));
  }
  return Interval{beta + lo, beta + hi};
}

FreeInterval make_interval(const MouthFrame& f, double lo, double hi) {
  FreeInterval out;
  out.start_bearing = normalize_angle(f.reference + lo);
  out.end_bearing = normalize_angle(f.reference + hi);
  out.width = hi - lo;
  out.start_point = f.goal_point(lo);
  out.end_point = f.goal_point(hi);
  out.centre_bearing = normalize_angle(f.reference + (lo + hi) / 2);
  out.centre_point = f.goal_point((lo + hi) / 2);
  return out;
}

}  // namespace

GoalView free_goal_intervals(const Eigen::Vector2d& viewer, const GoalMouth& goal,
                             std::span<const Disc> discs, double inflate) {
  checks::finite(viewer, "free_goal_intervals: viewer");
  checks::finite(goal.right_post, "free_goal_intervals: goal.right_post");
  checks::finite(goal.left_post, "free_goal_intervals: goal.left_post");
  checks::discs(discs, "free_goal_intervals: discs");
  checks::non_negative(inflate, "free_goal_intervals: inflate");
  if ((goal.left_post - goal.right_post).norm() < 1e-9) {
    throw Error(ErrorCode::parameter_range,
                "free_goal_intervals: the goal posts coincide, so there is no goal mouth");
  }

  GoalView view;
  switch (side_of_line(goal.right_post, goal.left_post, viewer)) {
    case Side::right:
      view.viewer = GoalView::Viewer::behind_goal_line;
      return view;
    case Side::on:
      view.viewer = GoalView::Viewer::on_goal_line;
      return view;
    case Side::left:
      break;
  }

  MouthFrame f;
  f.viewer = viewer;
  f.right = goal.right_post;
  f.left = goal.left_post;
  const Eigen::Vector2d mid = (goal.right_post + goal.left_post) / 2 - viewer;
  f.reference = std::atan2(mid.y(), mid.x());
  f.along = (goal.left_post - goal.right_post).normalized();
  f.inward = Eigen::Vector2d(f.along.y(), -f.along.x());
  f.lo = f.relative(goal.right_post);
  f.hi = f.relative(goal.left_post);
  view.mouth_width = std::max(0.0, f.hi - f.lo);

  std::vector<Interval> blocked;
  for (const Disc& disc : discs) {
    const double r = disc.radius + inflate;
    if ((disc.centre - viewer).squaredNorm() <= r * r) {
      view.viewer = GoalView::Viewer::inside_obstacle;
      return view;
    }
    const std::optional<Interval> s = shadow(f, disc.centre, r);
    if (!s) continue;
    // A shadow is less than π wide but may cross ±π of the relative angles; its copies a turn
    // away catch that part.
    for (double shift : {-kTwoPi, 0.0, kTwoPi}) {
      const double lo = std::max(s->lo + shift, f.lo), hi = std::min(s->hi + shift, f.hi);
      if (lo < hi) blocked.push_back({lo, hi});
    }
  }
  std::sort(blocked.begin(), blocked.end(),
            [](const Interval& x, const Interval& y) { return x.lo < y.lo; });

  double cursor = f.lo;
  auto emit = [&](double until) {
    if (until - cursor > kMinWidth) view.free.push_back(make_interval(f, cursor, until));
  };
  for (const Interval& b : blocked) {
    if (b.lo > cursor) emit(b.lo);
    cursor = std::max(cursor, b.hi);
  }
  emit(f.hi);

  for (const FreeInterval& i : view.free) {
    view.free_width += i.width;
    if (!view.widest || i.width > view.widest->width) view.widest = i;
  }
  return view;
}

}  // namespace csf::fields
