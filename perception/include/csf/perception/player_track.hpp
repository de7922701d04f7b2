#pragma once
// One player track of the global sensor integration (paper III-C): a Kalman filter on
// x_r = (x, y, θ, v, ω) — position, heading, translational and rotational speed. Initiation
// eq. (1), prediction eqs. (2)–(4), fusion eqs. (5)–(6) in information form.
//
// Deviation from the printed eq. (2): the paper writes x + cos(θ)·v·t, y + sin(θ)·v·t,
// θ + ω·t — the robot drives the whole interval along its *initial* heading while the heading
// turns. That is the first-order (Euler) form of "the object moves and rotates with constant
// speed"; we use its exact solution, the circle arc of radius v/ω:
//   x' = x + v·t·(a(φ) cos θ − b(φ) sin θ),  y' = y + v·t·(a(φ) sin θ + b(φ) cos θ),  φ = ω·t,
//   a(φ) = sin φ / φ,  b(φ) = (1 − cos φ) / φ,
// which is the same thing as x + v/ω (sin(θ + φ) − sin θ) etc. but written so that ω = 0 needs
// no division: for |φ| < kSeriesTurn a and b (and their derivatives for ∇F_s) are evaluated by
// their Taylor series, whose value at φ = 0 is the straight line a = 1, b = 0 of eq. (2). Both
// forms agree to O(v ω t²); for a robot at 1 m/s turning at 1 rad/s the printed form is 5 mm off
// after 0.1 s and 0.5 m after 1 s.
//
// v is signed (a robot reversing has v < 0 with θ its body heading); θ is wrapped to (−π, π].
#include <Eigen/Core>

#include "csf/model/tracked_object.hpp"

namespace csf::perception {

using csf::model::TrackCovariance;
using csf::model::TrackState;

/// |ω·t| below which a(φ), b(φ) and their derivatives use their Taylor series (truncation
/// error < 1e-18 there, while the closed forms lose ~1e-16/|φ| to cancellation).
inline constexpr double kSeriesTurn = 1e-3;  // rad

/// Σ_a(t) = diag(σ_xa² t, σ_ya² t, σ_θa² t, σ_va² t, σ_ωa² t) of eq. (4). The paper gives no
/// figures ("estimated through experiments"); all assumed, from the simulator's robot limits
/// (sim/config.hpp: 1 m/s, 1.5 m/s², 6 rad/s²) and tuned on tests/perception.
struct PlayerMotionConfig {
  double sigma_x = 0.05;         // m/√s: bumps and model error beyond the constant-turn arc
  double sigma_y = 0.05;         // m/√s
  double sigma_theta = 0.2;      // rad/√s
  double sigma_speed = 1.0;      // (m/s)/√s: ≈ max acceleration over one second
  double sigma_turn_rate = 2.0;  // (rad/s)/√s: a third of the max angular acceleration

  /// Throws csf::Error(config_invalid) naming "player_tracker.motion.<key>", value and rule.
  void validate() const;
};

/// Σ_s of player observations. The paper: "Σ_s is a constant diagonal matrix with the diagonals
/// manually determined through experiments"; the figures here are assumed. An own pose comes
/// from self-localization ("an error of about 2 cm and 1°", paper III) and odometry; a seen
/// player's heading and speeds come from differentiating the last few sightings (noisier); a
/// sighting without them gets uninformative σ's.
struct PlayerObservationConfig {
  double own_sigma_xy = 0.02;         // m (paper III: about 2 cm)
  double own_sigma_theta = 0.0175;    // rad (paper III: about 1°)
  double own_sigma_speed = 0.05;      // m/s, odometry
  double own_sigma_turn_rate = 0.1;   // rad/s, odometry
  double seen_sigma_xy = 0.1;         // m, laser sighting including the observer's pose error
  double seen_sigma_theta = 0.3;      // rad, from differentiation
  double seen_sigma_speed = 0.3;      // m/s, from differentiation
  double seen_sigma_turn_rate = 1.0;  // rad/s, from differentiation
  // No heading / velocity: σ_θ of a uniform heading (π/√3) and speeds far beyond the robots'.
  double unknown_sigma_theta = 1.8137993642342178;  // rad, π/√3
  double unknown_sigma_speed = 10.0;                // m/s
  double unknown_sigma_turn_rate = 10.0;            // rad/s

  /// Throws csf::Error(config_invalid) naming "player_tracker.observation.<key>".
  void validate() const;
};

/// x_s with mean and covariance Σ_s (paper III-C), in global coordinates.
struct PlayerObservation {
  TrackState mean = TrackState::Zero();
  TrackCovariance covariance = TrackCovariance::Identity();

  Eigen::Vector2d position() const { return mean.head<2>(); }

  /// A robot's own reported pose (x, y, θ) with speeds v, ω: the own_* σ's.
  static PlayerObservation own_pose(const TrackState& state, const PlayerObservationConfig& c);
  /// A seen player with heading and speeds: the seen_* σ's.
  static PlayerObservation seen(const TrackState& state, const PlayerObservationConfig& c);
  /// A seen player's position only: seen_sigma_xy, and the unknown_* σ's for θ, v, ω (the mean
  /// has θ = v = ω = 0).
  static PlayerObservation seen_position(const Eigen::Vector2d& position,
                                         const PlayerObservationConfig& c);
};

/// F_s of eq. (2) (the exact arc, see above) for a time step t ≥ 0; θ is wrapped.
TrackState player_motion(const TrackState& x, double t);
/// ∇F_s = ∂F_s/∂x at x: rows x', y' have ∂/∂θ = (−Δy, Δx), ∂/∂v = Δ/v (= t·(a cos θ − b sin θ),
/// t·(a sin θ + b cos θ)), ∂/∂ω = v t² (a' cos θ − b' sin θ, a' sin θ + b' cos θ); ∂θ'/∂ω = t.
TrackCovariance player_motion_jacobian(const TrackState& x, double t);

class PlayerTrack {
 public:
  explicit PlayerTrack(const PlayerMotionConfig& config = {});

  /// Eq. (1): x_r = x_s, Σ_r = Σ_s.
  void initiate(const TrackState& mean, const TrackCovariance& covariance);
  void initiate(const PlayerObservation& o) { initiate(o.mean, o.covariance); }
  /// Eqs. (2)–(4) over t seconds (t ≤ 0 changes nothing).
  void predict(double t);
  /// Eqs. (5)–(6), as x_r + Σ_r' Σ_s⁻¹ (x_s − x_r) with the θ difference wrapped to (−π, π]
  /// (a plain weighted mean of 3.1 and −3.1 rad would land near 0), Σ_r' = (Σ_r⁻¹ + Σ_s⁻¹)⁻¹.
  void fuse(const TrackState& mean, const TrackCovariance& covariance);
  void fuse(const PlayerObservation& o) { fuse(o.mean, o.covariance); }

  const TrackState& state() const { return x_; }
  const TrackCovariance& covariance() const { return p_; }
  Eigen::Vector2d position() const { return x_.head<2>(); }
  const PlayerMotionConfig& config() const { return config_; }

 private:
  PlayerMotionConfig config_;
  TrackState x_ = TrackState::Zero();
  TrackCovariance p_ = TrackCovariance::Identity();
};

}  // namespace csf::perception
