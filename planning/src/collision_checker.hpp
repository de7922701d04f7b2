#pragma once
// Validity of robot positions and straight motions against a scene, with FCL. Internal to
// csf_planning: the FCL types stay in collision_checker.cpp.
#include <Eigen/Core>
#include <memory>

#include "csf/planning/scene.hpp"

namespace csf::planning::detail {

class CollisionChecker {
 public:
  /// `radius`: the robot's radius with the safety margin already added.
  CollisionChecker(const Scene& scene, double radius);
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  /// The robot's disc at `p` is inside the bounds and touches nothing. Thread-safe.
  bool point_free(const Eigen::Vector2d& p) const;
  /// The disc swept from `a` to `b` (a capsule) touches nothing and both ends are inside the
  /// bounds: exact, no sampling resolution. Thread-safe.
  bool segment_free(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  double radius() const { return radius_; }

 private:
  bool in_bounds(const Eigen::Vector2d& p) const;

  struct Fcl;
  std::unique_ptr<Fcl> fcl_;
  Block bounds_;
  double radius_;
};

}  // namespace csf::planning::detail
