#include "csf/planning/replanner.hpp"

namespace csf::planning {

Replanner::Replanner(PlannerConfig planner, ReplanConfig config)
    : planner_(planner), config_(config) {}

ReplanOutcome Replanner::plan(const Scene& scene, const Eigen::Vector2d& position,
                              const Eigen::Vector2d& target) {
  const PlanResult result = planner_.plan(scene, position, target);
  target_ = target;
  if (!result) {
    path_.clear();
    return {Update::failed, result.error()};
  }
  path_ = result->waypoints;
  return {result->kind == PathKind::straight ? Update::straight : Update::planned, std::nullopt};
}

ReplanOutcome Replanner::update(const Scene& scene, const Eigen::Vector2d& position,
                                const Eigen::Vector2d& target) {
  if (path_.empty() || (target - target_).norm() > config_.target_tolerance ||
      distance_to(path_, position) > config_.deviation_tolerance)
    return plan(scene, position, target);

  Polyline rest = remaining(path_, position);
  const bool already_straight = rest.size() == 2;
  if (!already_straight && planner_.path_free(scene, {position, target_})) {
    path_ = {position, target_};
    return {Update::straight, std::nullopt};
  }
  if (planner_.path_free(scene, rest)) {
    path_ = std::move(rest);
    return {Update::kept, std::nullopt};
  }
  return plan(scene, position, target);
}

}  // namespace csf::planning
