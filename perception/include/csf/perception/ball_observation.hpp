#pragma once
// A ball observation in the global frame with its uncertainty, eqs. (7)–(8) of the paper
// (III-D). The vision sensor measures the heading to the ball well and its range badly, and the
// range error grows with the range, so the covariance of a sighting is built in polar
// coordinates around the observer and carried into the global frame through the Jacobian of
//   P(r, φ, θ, v, ω) = (x_rob + r cos(θ_rob + φ), y_rob + r sin(θ_rob + φ), θ, v, ω).
//
// Our percepts carry no heading or velocity of the ball (the paper's robots differentiated a
// few sightings on board; ours report one position). θ, v and ω therefore get the default values
// 0, 0, 0 and standard deviations large enough to be nearly uninformative, but finite so that
// Σ_b stays invertible for the information-form fusion of eqs. (5)–(6).
#include <Eigen/Core>

#include "csf/model/geometry.hpp"
#include "csf/model/tracked_object.hpp"

namespace csf::perception {

using csf::model::TrackCovariance;
using csf::model::TrackState;

/// The σ's of eqs. (7)–(8). The paper determined them "empirically" and prints no numbers.
struct BallObservationConfig {
  // σ_rb: the range variance is r·σ_rb² (eq. 7). 0.1 m/√m gives 0.01 m² per metre of range, the
  // simulator's BallSensorConfig::range_variance_per_m, so the filter matches the sensor model.
  double sigma_range = 0.1;  // m/√m
  // σ_φb: 1°, the simulator's BallSensorConfig::heading_sigma (a few pixels of blob centroid).
  double sigma_bearing = 0.0175;  // rad
  // σ_θb: assumed π/√3 ≈ 1.81 rad, the standard deviation of a heading uniform on (−π, π]: the
  // percept says nothing about the ball's direction of motion. Larger values only make the
  // linearised θ update of a track jump further.
  double sigma_theta = 1.8137993642342178;  // rad
  // σ_vb: assumed 10 m/s, far above any ball speed in play, so the default v = 0 of every
  // percept pulls a track's speed towards 0 by a negligible amount (information 0.01 s²/m² per
  // observation against the track's own).
  double sigma_speed = 10.0;  // m/s
  // σ_ωb: assumed 10 rad/s, uninformative for the same reason; the ball model has ω constant.
  double sigma_turn_rate = 10.0;  // rad/s
  // Ranges below this are taken as this in eq. 7: a ball touching the camera would otherwise
  // get a zero range variance and a singular Σ_b. Assumed 5 cm (about half the ball radius).
  double min_range = 0.05;  // m

  /// Throws csf::Error(config_invalid) naming "ball_filter.observation.<key>", value and rule.
  void validate() const;
};

/// x_b = (x, y, θ, v, ω) with Σ_b, plus what it was computed from.
struct BallObservation {
  TrackState mean = TrackState::Zero();
  TrackCovariance covariance = TrackCovariance::Identity();
  csf::model::Pose2D observer;  // (x_rob, y_rob, θ_rob)
  double range = 0.0;           // r_b, m
  double bearing = 0.0;         // φ_b, rad, relative to the observer's heading

  /// From a percept: range r_b and bearing φ_b relative to the robot at `observer`.
  static BallObservation from_percept(const csf::model::Pose2D& observer, double range,
                                      double bearing, const BallObservationConfig& config = {});
  /// From a global ball position (what `csf fuse` input carries): r_b and φ_b are recomputed
  /// from the observer's pose so that the covariance still follows eq. 7.
  static BallObservation from_global(const csf::model::Pose2D& observer,
                                     const Eigen::Vector2d& ball,
                                     const BallObservationConfig& config = {});

  Eigen::Vector2d position() const { return mean.head<2>(); }
  /// Σ'_b of eq. 15: the upper-left 2×2 block of Σ_b.
  Eigen::Matrix2d position_covariance() const { return covariance.topLeftCorner<2, 2>(); }
};

/// P of eq. 8 at p = (r, φ, θ, v, ω).
TrackState percept_to_global(const csf::model::Pose2D& observer, const TrackState& p);
/// ∇P of eq. 8: ∂P/∂(r, φ, θ, v, ω).
TrackCovariance percept_jacobian(const csf::model::Pose2D& observer, double range, double bearing);
/// Σ_p of eq. 8 (its first two entries are Σ_rφ of eq. 7), with r clamped to min_range.
TrackCovariance percept_covariance(double range, const BallObservationConfig& config);

}  // namespace csf::perception
