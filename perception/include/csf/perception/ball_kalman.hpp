#pragma once
// The ball track of the global sensor integration: a Kalman filter on x_r = (x, y, θ, v, ω)
// (paper III-D). Initiation eq. (9), prediction eqs. (10)–(11) for a ball rolling on a straight
// line with constant deceleration a_b, fusion eqs. (5)–(6) in information form.
//
// Deviation from the printed eq. (10): the paper writes the displacement as (v − a_b t')·t'.
// Taken literally that is the distance of a ball that already has the *final* speed v − a_b t'
// for the whole interval; it peaks at t' = v/(2a_b) and returns to zero at t' = v/a_b, i.e. the
// predicted ball would roll back to where it started. We use the kinematics the simulator
// implements (sim/src/ball_handling.cpp), displacement (v − ½ a_b t')·t', which never moves
// backwards and stops at v²/(2a_b). For one 33 ms step the two differ by ½ a_b t'² ≈ 0.2 mm.
#include "csf/model/tracked_object.hpp"

namespace csf::perception {

using csf::model::TrackCovariance;
using csf::model::TrackState;

struct BallKalmanConfig {
  // a_b of eq. 10; 0.4 m/s² is the simulator's BallConfig::deceleration (sim/config.hpp).
  double deceleration = 0.4;  // m/s², > 0
  // Σ'_a(t) = diag(σ_xa² t, σ_ya² t, σ_θa² t, σ_va² t, σ_ωa² t) of eq. 11. The paper gives no
  // figures; all assumed, tuned on the tests in tests/perception/ball_fusion_test.cpp. The
  // position terms cover bumps and model error (≈ 5 cm after 1 s). σ_va = 0.3 (m/s)/√s: larger
  // values follow kicks sooner but let the speed of a ball at rest wander (1.5 doubled the error
  // on a static ball); a kick the track cannot follow is caught by the grid (re-initialisation).
  // σ_θa = 1 rad/√s lets the direction swing after a deflection.
  double sigma_x = 0.05;         // m/√s
  double sigma_y = 0.05;         // m/√s
  double sigma_theta = 1.0;      // rad/√s
  double sigma_speed = 0.3;      // (m/s)/√s
  double sigma_turn_rate = 0.1;  // (rad/s)/√s
  // How Σ_r is propagated once the mean has stopped (v̂ ≤ a_b t). The exact ∇F_b there has
  // ∂(x, y)/∂v = t' = v/a_b → 0 and ∂v'/∂v = 0: linearised at a ball at rest, position carries no
  // information about speed, so an extended Kalman filter whose mean is at rest could never
  // notice a kick again (v̂ = 0 would be absorbing; re-initialisation would be the only way
  // out). true (default): the stopped mean is linearised as if the ball were still rolling
  // (∂(x, y)/∂v = (cos θ, sin θ)·t, ∂v'/∂v = 1), i.e. for the part of the speed distribution that
  // is above a_b t. false: the exact Jacobian, for experiments.
  bool linearise_stop_as_rolling = true;

  /// Throws csf::Error(config_invalid) naming "ball_filter.kalman.<key>", value and rule.
  void validate() const;
};

/// F_b of eq. 10 (with the kinematic displacement, see above) for a time step t ≥ 0.
/// A negative speed is first normalised to (−v, θ + π).
TrackState ball_motion(const TrackState& x, double t, double deceleration);
/// ∇F_b = ∂F_b/∂x at x. With t' = min(t, v/a_b): ∂d/∂v = t' in both regimes (d the distance),
/// ∂v'/∂v = 1 while rolling (v > a_b t) and 0 once stopped (v' ≡ 0), ∂(x', y')/∂θ = (−sin θ,
/// cos θ)·d. At exactly v = a_b t the one-sided derivatives of v' differ; we take the stopped
/// side.
TrackCovariance ball_motion_jacobian(const TrackState& x, double t, double deceleration);
/// The Jacobian BallKalman::predict uses: ball_motion_jacobian, except that with
/// linearise_stop_as_rolling a stopped mean gets the rolling-side v column (see the config).
TrackCovariance ball_prediction_jacobian(const TrackState& x, double t,
                                         const BallKalmanConfig& config);

class BallKalman {
 public:
  explicit BallKalman(const BallKalmanConfig& config = {});

  /// Eq. 9: x_r = x_b, Σ_r = Σ_b.
  void initiate(const TrackState& mean, const TrackCovariance& covariance);
  /// Eqs. 10–11 over t seconds (t ≥ 0; t = 0 changes nothing).
  void predict(double t);
  /// Eqs. 5–6: x_r ← (Σ_r⁻¹ + Σ_b⁻¹)⁻¹(Σ_r⁻¹ x_r + Σ_b⁻¹ x_b), Σ_r ← (Σ_r⁻¹ + Σ_b⁻¹)⁻¹, written as
  /// x_r + Σ_r' Σ_b⁻¹ (x_b − x_r) so that the θ difference can be wrapped to (−π, π] first.
  /// Afterwards θ is wrapped and a negative v is turned into (−v, θ + π).
  void fuse(const TrackState& mean, const TrackCovariance& covariance);

  const TrackState& state() const { return x_; }
  const TrackCovariance& covariance() const { return p_; }
  const BallKalmanConfig& config() const { return config_; }

 private:
  BallKalmanConfig config_;
  TrackState x_ = TrackState::Zero();
  TrackCovariance p_ = TrackCovariance::Identity();
};

/// (−v, θ + π) for v < 0, and θ wrapped to (−π, π]; also flips the covariance signs of v's
/// row/column (θ + π has derivative 1, −v has −1).
void normalise_speed(TrackState& x, TrackCovariance* covariance);

}  // namespace csf::perception
