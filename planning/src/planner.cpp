#include "csf/planning/planner.hpp"

#include <optional>
#include <stdexcept>
#include <string>

#include "collision_checker.hpp"
#include "ompl_planner.hpp"
#include "reachability.hpp"

namespace csf::planning {

std::string_view to_string(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::rrt_connect:
      return "rrt_connect";
    case PlannerKind::prm:
      return "prm";
    case PlannerKind::rrt_star:
      return "rrt_star";
  }
  return "?";
}

std::string_view to_string(PlanError error) {
  switch (error) {
    case PlanError::start_invalid:
      return "start_invalid";
    case PlanError::goal_invalid:
      return "goal_invalid";
    case PlanError::unreachable:
      return "unreachable";
    case PlanError::timeout:
      return "timeout";
  }
  return "?";
}

PathPlanner::PathPlanner(PlannerConfig config) : config_(config) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("csf::planning::PlannerConfig: ") + what);
  };
  require(config_.robot_radius > 0.0, "robot_radius must be positive");
  require(config_.safety_margin >= 0.0, "safety_margin must not be negative");
  require(config_.time_budget_s > 0.0, "time_budget_s must be positive");
  require(config_.max_iterations >= 0, "max_iterations must not be negative");
  require(config_.reachability_cell > 0.0, "reachability_cell must be positive");
  require(config_.reachability_max_cells > 0, "reachability_max_cells must be positive");
}

PlanResult PathPlanner::plan(const Scene& scene, const Eigen::Vector2d& start,
                             const Eigen::Vector2d& goal) {
  ++stats_.queries;
  const detail::CollisionChecker checker(scene, config_.robot_radius + config_.safety_margin);
  const auto fail = [this](PlanError e) {
    ++stats_.failures;
    return PlanResult(e);
  };
  if (!checker.point_free(start)) return fail(PlanError::start_invalid);
  if (!checker.point_free(goal)) return fail(PlanError::goal_invalid);
  if (checker.segment_free(start, goal)) {
    ++stats_.straight;
    return Path{{start, goal}, PathKind::straight};
  }

  ++stats_.sampling_runs;
  // The flood fill runs once: early, when the search's first phase found nothing (an enclosed
  // end then stops the search instead of spending the budget), or after the whole search.
  std::optional<detail::Reachability> reach;
  const auto fill = [&] {
    reach = detail::reachability(checker, scene.bounds, start, goal, config_.reachability_cell,
                                 config_.reachability_max_cells);
    return *reach == detail::Reachability::separated;
  };
  const auto enclosed = [&] {
    const bool separated = fill();
    ++(separated ? stats_.enclosed : stats_.continued);
    return separated;
  };
  if (auto path = detail::sample_path(checker, scene.bounds, start, goal, config_.planner,
                                      config_.time_budget_s, config_.max_iterations, enclosed))
    return Path{std::move(*path), PathKind::sampled};

  if (!reach) fill();
  return fail(*reach == detail::Reachability::separated ? PlanError::unreachable
                                                        : PlanError::timeout);
}

bool PathPlanner::path_free(const Scene& scene, const Polyline& path) const {
  if (path.empty()) return false;
  const detail::CollisionChecker checker(scene, config_.robot_radius + config_.safety_margin);
  if (path.size() == 1) return checker.point_free(path[0]);
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    if (!checker.segment_free(path[i], path[i + 1])) return false;
  return true;
}

bool PathPlanner::point_free(const Scene& scene, const Eigen::Vector2d& p) const {
  return detail::CollisionChecker(scene, config_.robot_radius + config_.safety_margin)
      .point_free(p);
}

bool seed_sampling(std::uint32_t seed) {
  return detail::seed_ompl(seed);
}

}  // namespace csf::planning
