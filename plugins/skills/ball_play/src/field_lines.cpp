// The goal mouths, the border and the rebound walls of a field
// (csf/skills/ball_play/field_lines.hpp).
#include "csf/skills/ball_play/field_lines.hpp"

namespace csf::skills::ball_play {

fields::GoalMouth goal_mouth(const sim::Field& field, sim::End end) {
  const sim::Goal goal = field.goal(end);
  return {goal.right_post, goal.left_post};
}

namespace {

// The end line beside the goal of one end (s = +1: the opponent end at +x), in two pieces.
void add_end_lines(std::vector<fields::Segment>& out, const sim::Field& f, double s) {
  const double x = s * f.half_length(), w = f.half_width(), g = f.goal_width / 2;
  out.push_back({{x, -w}, {x, -g}});
  out.push_back({{x, g}, {x, w}});
}

}  // namespace

std::vector<fields::Segment> border(const sim::Field& f) {
  const double l = f.half_length(), w = f.half_width(), g = f.goal_width / 2, d = f.goal_depth;
  std::vector<fields::Segment> out{{{-l, -w}, {l, -w}}, {{-l, w}, {l, w}}};
  for (double s : {1.0, -1.0}) {
    add_end_lines(out, f, s);
    const double x = s * l, back = s * (l + d);
    out.push_back({{x, -g}, {back, -g}});
    out.push_back({{back, -g}, {back, g}});
    out.push_back({{back, g}, {x, g}});
  }
  return out;
}

std::vector<fields::Segment> rebound_walls(const sim::Field& f) {
  if (f.boundary != sim::Boundary::walls) return {};
  const double l = f.half_length(), w = f.half_width();
  std::vector<fields::Segment> out{{{-l, -w}, {l, -w}}, {{-l, w}, {l, w}}};
  add_end_lines(out, f, 1.0);
  add_end_lines(out, f, -1.0);
  return out;
}

double border_distance(const sim::Field& field, const Eigen::Vector2d& p) {
  return (nearest_border_point(field, p) - p).norm();
}

Eigen::Vector2d nearest_border_point(const sim::Field& field, const Eigen::Vector2d& p) {
  const std::vector<fields::Segment> lines = border(field);
  return fields::nearest_segment(p, lines).point;
}

std::optional<Eigen::Vector2d> mouth_crossing(const fields::GoalMouth& goal,
                                              const Eigen::Vector2d& origin,
                                              const Eigen::Vector2d& direction) {
  const auto along = fields::ray_hit(origin, direction, {goal.right_post, goal.left_post});
  if (!along) return std::nullopt;
  return origin + *along * direction.normalized();
}

}  // namespace csf::skills::ball_play
