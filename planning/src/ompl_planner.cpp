#include "ompl_planner.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace csf::planning::detail {
namespace {

// Share of the budget the search may use; simplification gets the rest. RRT* uses all of its
// share (it keeps improving), so without a reserve its path would never be shortened.
constexpr double kSearchShare = 0.8;
// Share of the search (its time, or its iterations) before `hopeless` is asked. In matches the
// median successful search took 0.21 ms of the 4 ms share, and 28 of 29 searches that found
// nothing had an enclosed end, which a flood fill proves in 35–155 µs.
constexpr double kFirstPhaseShare = 0.2;
// Step of the one check that must sample (where along a blocked motion it stops): OMPL's
// lastValid variant, used by some planners. Plain motion checks are exact (a capsule).
constexpr double kLastValidStep = 0.02;  // m

std::atomic<bool> g_sampling_started{false};

Eigen::Vector2d vec(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}

class CapsuleMotionValidator : public ob::MotionValidator {
 public:
  CapsuleMotionValidator(ob::SpaceInformation* si, const CollisionChecker& checker)
      : ob::MotionValidator(si), checker_(checker) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = checker_.segment_free(vec(s1), vec(s2));
    (ok ? valid_ : invalid_)++;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    const Eigen::Vector2d a = vec(s1), b = vec(s2);
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kLastValidStep)));
    int k = 1;
    while (k <= steps && checker_.point_free(a + (b - a) * (static_cast<double>(k) / steps))) ++k;
    last_valid.second = static_cast<double>(k - 1) / steps;
    if (last_valid.first != nullptr)
      si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
    return false;
  }

 private:
  const CollisionChecker& checker_;
};

ob::PlannerPtr make_planner(PlannerKind kind, const ob::SpaceInformationPtr& si) {
  switch (kind) {
    case PlannerKind::prm:
      return std::make_shared<og::PRM>(si);
    case PlannerKind::rrt_star:
      return std::make_shared<og::RRTstar>(si);
    case PlannerKind::rrt_connect:
      break;
  }
  return std::make_shared<og::RRTConnect>(si);
}

void quiet_ompl() {
  // OMPL logs every query at INFO to stderr; at 10 Hz per robot that is noise. Process-wide.
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); });
}

}  // namespace

bool seed_ompl(std::uint32_t seed) {
  quiet_ompl();
  if (g_sampling_started.load()) return false;
  ompl::RNG::setSeed(seed == 0 ? 1 : seed);  // OMPL rejects 0
  return true;
}

std::optional<Polyline> sample_path(const CollisionChecker& checker, const Block& bounds,
                                    const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                    PlannerKind kind, double budget_s, int max_iterations,
                                    const std::function<bool()>& hopeless) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(budget_s));
  quiet_ompl();
  g_sampling_started.store(true);

  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds b(2);
  b.setLow(0, bounds.min.x());
  b.setHigh(0, bounds.max.x());
  b.setLow(1, bounds.min.y());
  b.setHigh(1, bounds.max.y());
  space->setBounds(b);

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [&checker](const ob::State* s) { return checker.point_free(vec(s)); });
  si->setMotionValidator(std::make_shared<CapsuleMotionValidator>(si.get(), checker));
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> from(space), to(space);
  from[0] = start.x();
  from[1] = start.y();
  to[0] = goal.x();
  to[1] = goal.y();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(from, to);

  ob::PlannerPtr planner = make_planner(kind, si);
  planner->setProblemDefinition(pdef);
  planner->setup();

  // RRT-Connect, RRT* and the simplifier ask the condition once per iteration or step (PRM also
  // from its roadmap thread: atomic, but then the count is not repeatable).
  const auto counted = [](int limit) {
    return ob::PlannerTerminationCondition(
        [calls = std::make_shared<std::atomic<int>>(0), limit] { return ++*calls > limit; });
  };
  // The search's end: a point in time, or a number of iterations split between the phases.
  const double left_s = std::chrono::duration<double>(deadline - Clock::now()).count();
  const auto search_end =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(std::max(0.0, left_s * kSearchShare)));
  const int first_iterations =
      std::max(1, static_cast<int>(std::lround(max_iterations * kFirstPhaseShare)));
  const auto phase = [&](bool first) {
    if (max_iterations > 0) {
      return counted(first ? first_iterations : std::max(0, max_iterations - first_iterations));
    }
    const double until_end = std::chrono::duration<double>(search_end - Clock::now()).count();
    return ob::timedPlannerTerminationCondition(
        std::max(0.0, first ? left_s * kSearchShare * kFirstPhaseShare : until_end));
  };
  // OMPL's planners keep their trees (roadmap) between solve() calls: the second phase goes on
  // from where the first stopped. RRT* has it either way: it improves its path for as long as
  // it may.
  ob::PlannerStatus status = planner->solve(phase(true));
  const bool found = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (!found && hopeless && hopeless()) return std::nullopt;
  if (!found || kind == PlannerKind::rrt_star) status = planner->solve(phase(false));
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return std::nullopt;

  og::PathGeometric path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  const double rest_s = std::chrono::duration<double>(deadline - Clock::now()).count();
  og::PathSimplifier simplifier(si);
  if (max_iterations > 0) {
    simplifier.simplify(path, counted(max_iterations), false);
  } else if (rest_s > 0.0) {
    simplifier.simplify(path, ob::timedPlannerTerminationCondition(rest_s), false);
  }

  Polyline out;
  out.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) out.push_back(vec(path.getState(i)));
  // The planner's ends are the query's; pin them exactly (no rounding through the state space).
  out.front() = start;
  out.back() = goal;
  return out;
}

}  // namespace csf::planning::detail
