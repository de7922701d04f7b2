#pragma once
// Role utilities (paper IV-B, eq. 16): how good a preferred pose is for this player, from the
// distance to it (u_d), the turning needed to face it (u_tr), the clearance of the way there
// (u_o) and the turning needed at it into the pose's orientation (u_tp). Each term goes through
// a fuzzy function into [0, 1] (1 = best for the player), the weighted sum (weights sum to 1) is
// U(p), and U(p) is scaled by the role's importance (active > strategic > support). Plain math,
// no kernel: the RoleUtilities component feeds it the world model and the preferred poses.
#include <Eigen/Core>
#include <numbers>
#include <span>

#include <csf/model/geometry.hpp>
#include <csf/model/role.hpp>

namespace csf::strategy {

/// A fuzzy membership: 1 at and beyond `full`, 0 at and beyond `zero`, linear in between. `full`
/// below `zero` rates small arguments good (distances, angles), above rates large ones good
/// (clearance). full == zero is a step: 1 up to that value, 0 beyond.
struct Ramp {
  double full = 0.0;
  double zero = 1.0;
  double operator()(double x) const;
};

struct UtilityConfig {
  Ramp distance{0.0, 6.0};                     // u_d in m: 6 m is about the longest useful run
  Ramp turn_to_target{0.0, std::numbers::pi};  // u_tr in rad
  Ramp clearance{1.2, 0.4};  // u_o in m: under ~a robot diameter the way is blocked
  Ramp turn_at_target{0.0, std::numbers::pi};             // u_tp in rad
  double w_d = 0.5, w_tr = 0.15, w_o = 0.15, w_tp = 0.2;  // sum to 1 (validate())
  // Role importance: utilities are scaled by these; strictly decreasing, in (0, 1].
  double importance_active = 1.0, importance_strategic = 0.9, importance_support = 0.8;
  // Closer to the target than this (m), the direction to it is meaningless (it turns wildly
  // as the robot settles); u_tr is then 0 and u_tp uses the robot's heading instead.
  double at_target = 0.3;
  /// Throws csf::Error(parameter_range) naming the member ("w_d ...", "importance_active ...").
  void validate() const;
  double importance(model::Role role) const;  // 0 for none and goalkeeper
};

/// The four constituents of eq. 16 for one preferred pose.
struct UtilityTerms {
  double u_d = 0.0;   // |v_p − v_r|
  double u_tr = 0.0;  // |φ(v_p − v_r) − θ_r|, wrapped to [0, π]
  double u_o = 0.0;   // min over the objects between of |lateral|; +∞ when none is between
  double u_tp = 0.0;  // |φ(v_p − v_r) − θ_p|, wrapped to [0, π]
};

/// The terms for a robot at `robot` and the preferred pose `target`, with `objects` the
/// positions of the other players (u_o: those whose projection lies between robot and target).
UtilityTerms utility_terms(const model::Pose2D& robot, const model::Pose2D& target,
                           std::span<const Eigen::Vector2d> objects, double at_target);

/// U(p) of eq. 16, in [0, 1].
double pose_utility(const UtilityTerms& terms, const UtilityConfig& config);

/// The utility the player announces for `role`: importance(role) · U(p).
double role_utility(model::Role role, const UtilityTerms& terms, const UtilityConfig& config);

}  // namespace csf::strategy
