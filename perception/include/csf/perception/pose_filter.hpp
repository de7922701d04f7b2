#pragma once
// The Kalman filter of self-localization (paper III-A: "The scan-matched position is fused in a
// Kalman filter with the estimate from odometry"), on the state (x, y, θ), global frame.
//
// Prediction from odometry: the displacement d = (dx, dy, dθ) between two consecutive odometry
// poses, expressed in the frame of the earlier one (so odometry's own drifting frame cancels), is
// composed onto the estimate:
//   x' = x + cos θ·dx − sin θ·dy,  y' = y + sin θ·dx + cos θ·dy,  θ' = θ + dθ
// with Jacobians F = ∂x'/∂x = [[1, 0, −sin θ·dx − cos θ·dy], [0, 1, cos θ·dx − sin θ·dy],
// [0, 0, 1]] and G = ∂x'/∂d = [[R(θ), 0], [0, 1]], and P' = F P Fᵀ + G Q Gᵀ. The odometry noise Q
// (robot frame) grows with the travelled distance s = |(dx, dy)| and the turned angle |dθ|:
//   translation: translation_sigma²·(dx, dy)(dx, dy)ᵀ + lateral_sigma²·s²·I
//     (a scale error along the motion — the simulator's wheel slip — plus sideways slip),
//   rotation:    rotation_sigma²·dθ² + rotation_per_metre²·s² + heading_drift²·Δt
//     (a scale error of the turn, unequal wheel slip when driving, and a heading random walk).
//
// Update with a scan-matched pose z and covariance R: innovation ν = z − x with the angle wrapped
// to (−π, π], S = P + R, Mahalanobis distance d² = νᵀS⁻¹ν. If d² > gate the match is implausible
// and rejected (the state stays); else K = P S⁻¹, x += Kν (θ wrapped), and P = (I − K) P (I − K)ᵀ
// + K R Kᵀ (Joseph form: stays symmetric positive definite even with the huge variance a
// degenerate match reports along its unobservable direction).
#include <Eigen/Core>

#include "csf/model/geometry.hpp"
#include "csf/model/sensors.hpp"

namespace csf::perception {

struct PoseFilterConfig {
  // Odometry noise. The first, third and fifth are the simulator's odometry figures
  // (sim/sensors.hpp: 2% of the distance, 5% of the turn, 0.001 rad/s drift, themselves assumed);
  // the other two are assumed.
  double translation_sigma = 0.02;   // share of the distance, 1σ
  double lateral_sigma = 0.01;       // m sideways per m travelled, 1σ
  double rotation_sigma = 0.05;      // share of the turned angle, 1σ
  double rotation_per_metre = 0.01;  // rad per m travelled, 1σ
  double heading_drift = 0.001;      // rad/√s: 1 mrad after 1 s, random walk
  // Mahalanobis gate on d² (3 degrees of freedom): 16.27 is the χ² 99.9% quantile, so a
  // consistent match is rejected once in a thousand.
  double gate = 16.27;

  /// Keys are "pose_filter.<key>".
  void validate() const;
};

struct PoseUpdate {
  bool accepted = false;
  double mahalanobis2 = 0.0;                             // d² of the innovation
  Eigen::Vector3d innovation = Eigen::Vector3d::Zero();  // z − x, θ wrapped
};

class PoseFilter {
 public:
  /// Throws csf::Error(config_invalid) for a bad config or a covariance that is not symmetric
  /// positive definite.
  PoseFilter(const model::Pose2D& pose, const Eigen::Matrix3d& covariance,
             const PoseFilterConfig& config = {});

  /// The displacement from odometry pose `from` to `to`, in the frame of `from` (θ wrapped).
  static model::Pose2D displacement(const model::Pose2D& from, const model::Pose2D& to);

  /// Applies a displacement d (robot frame) that took dt seconds (dt ≥ 0).
  void predict(const model::Pose2D& d, double dt);
  /// Fuses a measured pose; rejected (state unchanged) beyond the gate.
  PoseUpdate update(const model::Pose2D& measured, const Eigen::Matrix3d& covariance);
  /// Replaces the state.
  void reset(const model::Pose2D& pose, const Eigen::Matrix3d& covariance);

  const model::Pose2D& pose() const { return pose_; }
  const Eigen::Matrix3d& covariance() const { return covariance_; }
  const PoseFilterConfig& config() const { return config_; }

  /// F and G of the prediction at `pose` for displacement d, and Q (robot frame).
  static Eigen::Matrix3d state_jacobian(const model::Pose2D& pose, const model::Pose2D& d);
  static Eigen::Matrix3d input_jacobian(const model::Pose2D& pose);
  Eigen::Matrix3d odometry_noise(const model::Pose2D& d, double dt) const;

 private:
  model::Pose2D pose_;
  Eigen::Matrix3d covariance_;
  PoseFilterConfig config_;
};

}  // namespace csf::perception
