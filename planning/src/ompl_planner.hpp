#pragma once
// The sampling search: one OMPL query in R² with a hard time budget, its path shortened and
// smoothed by OMPL's simplifier. Internal to csf_planning: OMPL's types stay in ompl_planner.cpp.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>

#include "collision_checker.hpp"
#include "csf/planning/planner.hpp"

namespace csf::planning::detail {

/// A path from `start` to `goal` found within `budget_s`, or nothing. Every segment of the
/// result is free for `checker`. Search gets most of the budget, simplification the rest.
/// With `max_iterations` > 0 the clock plays no part: the search stops after that many planner
/// iterations and the simplifier after as many steps, so a seeded run repeats exactly.
///
/// The search runs in two phases. If the first (a fifth of the search's share: most paths are
/// found well within it) finds none, `hopeless` is asked once; true ends the query there (an end
/// proven enclosed, which would otherwise spend the whole budget), false lets the search go on
/// with what is left of the budget or the iterations.
std::optional<Polyline> sample_path(const CollisionChecker& checker, const Block& bounds,
                                    const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                    PlannerKind kind, double budget_s, int max_iterations,
                                    const std::function<bool()>& hopeless);

/// See csf::planning::seed_sampling.
bool seed_ompl(std::uint32_t seed);

}  // namespace csf::planning::detail
