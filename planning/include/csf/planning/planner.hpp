#pragma once
// Collision-free paths for one robot's centre in the plane (docs/planning.md). A differential
// drive turns on the spot, so positions are planned (R²) and the heading is left to the
// follower. Validity: the robot is a disc of robot_radius + safety_margin checked with FCL
// against the scene; motions are checked exactly (the swept disc, a capsule). A free straight
// segment is returned without sampling; otherwise an OMPL planner runs within a hard time
// budget and its path is shortened by OMPL's simplifier in what is left of the budget.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string_view>
#include <variant>

#include "csf/planning/polyline.hpp"
#include "csf/planning/scene.hpp"

namespace csf::planning {

/// The sampling planners that can run. rrt_connect is the default: it met the budget best in
/// the measurements of docs/planning.md.
/// (LazyPRM was measured too and left out: OMPL 1.5.2 leaks states on every query, ompl#833.)
enum class PlannerKind : std::uint8_t { rrt_connect, prm, rrt_star };
std::string_view to_string(PlannerKind kind);

struct PlannerConfig {
  double robot_radius = 0.31;    // m, the planning robot's circumscribed circle
  double safety_margin = 0.05;   // m, added to robot_radius for every check
  double time_budget_s = 0.005;  // s, per query: sampling and simplification together
  // > 0: no clock at all: each query searches at most this many planner iterations and
  // simplifies in as many steps, so the same seed and scene give the same path on any machine
  // and load (the time budget then does not bound the query). 0: the time budget alone.
  int max_iterations = 0;
  PlannerKind planner = PlannerKind::rrt_connect;
  // Grid cell of the flood fill that tells `unreachable` from `timeout` when a search has not
  // found a path (early, see ompl_planner.hpp), and the most cells it may visit before it gives
  // up and says `timeout`.
  double reachability_cell = 0.05;     // m
  int reachability_max_cells = 10000;  // ≈ 25 m² at 5 cm, ≈ 2.5 ms here
};

enum class PlanError : std::uint8_t {
  start_invalid,  // the start collides (or is outside the bounds)
  goal_invalid,   // the goal collides (or is outside the bounds)
  unreachable,    // no search found a path and the flood fill proves the goal enclosed
  timeout,        // the budget ran out; a path may exist (try again next cycle)
};
std::string_view to_string(PlanError error);

enum class PathKind : std::uint8_t {
  straight,  // the straight segment was free: no sampling planner ran
  sampled,   // found by the sampling planner and simplified
};

struct Path {
  Polyline waypoints;  // from start to goal, at least two points
  PathKind kind = PathKind::straight;
};

/// A path or the reason there is none.
class PlanResult {
 public:
  PlanResult(Path path) : value_(std::move(path)) {}  // NOLINT(google-explicit-constructor)
  PlanResult(PlanError error) : value_(error) {}      // NOLINT(google-explicit-constructor)

  bool has_value() const { return std::holds_alternative<Path>(value_); }
  explicit operator bool() const { return has_value(); }
  /// Precondition: has_value().
  const Path& value() const { return std::get<Path>(value_); }
  const Path& operator*() const { return value(); }
  const Path* operator->() const { return &value(); }
  /// Precondition: !has_value().
  PlanError error() const { return std::get<PlanError>(value_); }

 private:
  std::variant<Path, PlanError> value_;
};

/// What a planner did so far (tests and diagnostics).
struct PlannerStats {
  std::uint64_t queries = 0;
  std::uint64_t straight = 0;       // answered with the free straight segment
  std::uint64_t sampling_runs = 0;  // the OMPL planner ran
  std::uint64_t enclosed = 0;       // searches stopped after their first phase: an end is enclosed
  std::uint64_t continued = 0;      // searches that went on after a first phase without a path
  std::uint64_t failures = 0;
};

class PathPlanner {
 public:
  /// Throws std::invalid_argument for a non-positive radius, budget or cell, or a negative
  /// margin.
  explicit PathPlanner(PlannerConfig config = {});

  PlanResult plan(const Scene& scene, const Eigen::Vector2d& start, const Eigen::Vector2d& goal);

  /// Whether every segment of `path` is clear of the scene (robot_radius + safety_margin).
  bool path_free(const Scene& scene, const Polyline& path) const;
  /// Whether the robot may stand at `p`.
  bool point_free(const Scene& scene, const Eigen::Vector2d& p) const;

  const PlannerConfig& config() const { return config_; }
  const PlannerStats& stats() const { return stats_; }

 private:
  PlannerConfig config_;
  PlannerStats stats_;
};

/// Seeds OMPL's random numbers so sampling is repeatable. OMPL's seed is process-wide and takes
/// effect only before its first random generator exists, i.e. before the first sampling run in
/// the process: call this first thing (tests do, in main or a fixture). Calls after the first
/// sampling run change nothing and return false. With a time budget the number of samples drawn
/// still depends on the machine's speed, so a seed makes a run repeatable only on the same
/// machine and load.
bool seed_sampling(std::uint32_t seed);

}  // namespace csf::planning
