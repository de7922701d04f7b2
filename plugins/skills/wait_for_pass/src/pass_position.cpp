// The waiting spot of WaitForPass (pass_position.hpp).
#include "pass_position.hpp"

#include <cmath>

#include <csf/fields/geometry_goal.hpp>
#include <csf/fields/geometry_sight.hpp>

namespace csf::skills::wait_for_pass {

std::optional<PassPosition> evaluate_pass_position(const sim::Field& field,
                                                   const Eigen::Vector2d& p,
                                                   const Eigen::Vector2d& self,
                                                   const Eigen::Vector2d& ball,
                                                   const std::vector<fields::Disc>& robots,
                                                   const PassPositionConfig& config) {
  for (const auto& r : robots) {
    if ((r.centre - p).norm() < 2 * r.radius) return std::nullopt;  // another robot stands there
  }
  const double goal_x = field.half_length();
  const fields::GoalMouth mouth{{goal_x, -field.goal_width / 2}, {goal_x, field.goal_width / 2}};
  const fields::GoalView view = fields::free_goal_intervals(p, mouth, robots, config.ball_radius);
  if (!view.widest) return std::nullopt;
  // The ball owner's disc contains the start of the pass line: it does not block its own pass.
  std::vector<fields::Disc> blockers;
  for (const auto& r : robots) {
    if ((r.centre - ball).norm() > r.radius + config.ball_radius) blockers.push_back(r);
  }
  if (!fields::line_of_sight(ball, p, blockers, {}, config.ball_radius).free) return std::nullopt;
  return PassPosition{p, view.widest->width,
                      view.widest->width - config.travel_weight * (p - self).norm()};
}

std::optional<PassPosition> best_pass_position(const sim::Field& field, const Eigen::Vector2d& self,
                                               const Eigen::Vector2d& ball,
                                               const std::vector<fields::Disc>& robots,
                                               const PassPositionConfig& config) {
  std::optional<PassPosition> best;
  for (double d = config.min_goal_distance; d <= config.max_goal_distance + 1e-9;
       d += config.grid) {
    for (double y = -config.max_lateral; y <= config.max_lateral + 1e-9; y += config.grid) {
      const Eigen::Vector2d p(field.half_length() - d, y);
      const auto candidate = evaluate_pass_position(field, p, self, ball, robots, config);
      if (candidate && (!best || candidate->score > best->score)) best = candidate;
    }
  }
  return best;
}

}  // namespace csf::skills::wait_for_pass
