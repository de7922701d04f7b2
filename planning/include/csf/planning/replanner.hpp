#pragma once
// The replanning policy of one robot: it keeps the current path from cycle to cycle and plans
// again only when it must (docs/planning.md, "Replanning"):
//  - the target moved more than target_tolerance, or there is no path → plan;
//  - the robot left its path by more than deviation_tolerance (pushed, slipped) → plan;
//  - the straight segment to the target is free → take it (one check, no sampling);
//  - the rest of the current path is still free → keep it;
//  - otherwise (an obstacle moved onto it) → plan.
// "Plan" asks the PathPlanner, which itself answers a free straight segment without sampling.
#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "csf/planning/planner.hpp"

namespace csf::planning {

struct ReplanConfig {
  double target_tolerance = 0.2;     // m, a target that moved less keeps the path
  double deviation_tolerance = 0.3;  // m, a robot this close to its path keeps it
};

enum class Update : std::uint8_t {
  kept,      // the current path is still free and leads to the (unmoved) target
  straight,  // the straight segment to the target, no sampling
  planned,   // the sampling planner found a new path
  failed,    // no path: see ReplanOutcome::error; path() is empty
};

struct ReplanOutcome {
  Update update = Update::failed;
  std::optional<PlanError> error;  // set when update == failed
};

class Replanner {
 public:
  explicit Replanner(PlannerConfig planner = {}, ReplanConfig config = {});

  /// One cycle: the scene as perceived now, where the robot is and where it wants to go.
  ReplanOutcome update(const Scene& scene, const Eigen::Vector2d& position,
                       const Eigen::Vector2d& target);

  /// The path to follow from the position of the last update to the target; empty after a
  /// failure or before the first update.
  const Polyline& path() const { return path_; }
  /// Forget the path: the next update plans.
  void reset() { path_.clear(); }

  const PathPlanner& planner() const { return planner_; }
  const ReplanConfig& config() const { return config_; }

 private:
  ReplanOutcome plan(const Scene& scene, const Eigen::Vector2d& position,
                     const Eigen::Vector2d& target);

  PathPlanner planner_;
  ReplanConfig config_;
  Polyline path_;
  Eigen::Vector2d target_ = Eigen::Vector2d::Zero();  // the target path_ was planned to
};

}  // namespace csf::planning
