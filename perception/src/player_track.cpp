// Eqs. (1)–(6): one player track's Kalman filter (paper III-C).
#include "csf/perception/player_track.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "csf/model/geometry.hpp"

namespace csf::perception {
namespace {

// a(φ) = sin φ/φ, b(φ) = (1 − cos φ)/φ and their derivatives; see player_track.hpp.
struct Arc {
  double a, b, da, db;
};

Arc arc(double phi) {
  if (std::abs(phi) < kSeriesTurn) {
    const double p2 = phi * phi;
    return {1.0 - p2 / 6.0 + p2 * p2 / 120.0, phi * (0.5 - p2 / 24.0 + p2 * p2 / 720.0),
            phi * (-1.0 / 3.0 + p2 / 30.0), 0.5 - p2 / 8.0 + p2 * p2 / 144.0};
  }
  const double s = std::sin(phi), c = std::cos(phi), h = std::sin(0.5 * phi);
  const double a = s / phi;
  const double b = 2.0 * h * h / phi;  // (1 − cos φ)/φ without the cancellation of 1 − cos φ
  return {a, b, (c - a) / phi, (s - b) / phi};
}

}  // namespace

PlayerObservation PlayerObservation::own_pose(const TrackState& state,
                                              const PlayerObservationConfig& c) {
  PlayerObservation o;
  o.mean = state;
  o.mean(2) = csf::model::normalize_angle(o.mean(2));
  TrackState sd;
  sd << c.own_sigma_xy, c.own_sigma_xy, c.own_sigma_theta, c.own_sigma_speed, c.own_sigma_turn_rate;
  o.covariance = sd.cwiseProduct(sd).asDiagonal();
  return o;
}

PlayerObservation PlayerObservation::seen(const TrackState& state,
                                          const PlayerObservationConfig& c) {
  PlayerObservation o;
  o.mean = state;
  o.mean(2) = csf::model::normalize_angle(o.mean(2));
  TrackState sd;
  sd << c.seen_sigma_xy, c.seen_sigma_xy, c.seen_sigma_theta, c.seen_sigma_speed,
      c.seen_sigma_turn_rate;
  o.covariance = sd.cwiseProduct(sd).asDiagonal();
  return o;
}

PlayerObservation PlayerObservation::seen_position(const Eigen::Vector2d& position,
                                                   const PlayerObservationConfig& c) {
  PlayerObservation o;
  o.mean = TrackState::Zero();
  o.mean.head<2>() = position;
  TrackState sd;
  sd << c.seen_sigma_xy, c.seen_sigma_xy, c.unknown_sigma_theta, c.unknown_sigma_speed,
      c.unknown_sigma_turn_rate;
  o.covariance = sd.cwiseProduct(sd).asDiagonal();
  return o;
}

TrackState player_motion(const TrackState& in, double t) {
  TrackState x = in;
  const double theta = in(2), v = in(3), omega = in(4);
  const Arc k = arc(omega * t);
  const double c = std::cos(theta), s = std::sin(theta);
  x(0) += v * t * (k.a * c - k.b * s);
  x(1) += v * t * (k.a * s + k.b * c);
  x(2) = csf::model::normalize_angle(theta + omega * t);
  return x;
}

TrackCovariance player_motion_jacobian(const TrackState& in, double t) {
  const double theta = in(2), v = in(3), omega = in(4);
  const Arc k = arc(omega * t);
  const double c = std::cos(theta), s = std::sin(theta);
  const double ux = t * (k.a * c - k.b * s), uy = t * (k.a * s + k.b * c);  // Δ/v
  TrackCovariance j = TrackCovariance::Identity();
  j(0, 2) = -v * uy;
  j(1, 2) = v * ux;
  j(0, 3) = ux;
  j(1, 3) = uy;
  j(0, 4) = v * t * t * (k.da * c - k.db * s);
  j(1, 4) = v * t * t * (k.da * s + k.db * c);
  j(2, 4) = t;
  return j;
}

PlayerTrack::PlayerTrack(const PlayerMotionConfig& config) : config_(config) {
  config_.validate();
}

void PlayerTrack::initiate(const TrackState& mean, const TrackCovariance& covariance) {
  x_ = mean;
  x_(2) = csf::model::normalize_angle(x_(2));
  p_ = 0.5 * (covariance + covariance.transpose());
}

void PlayerTrack::predict(double t) {
  if (!(t > 0.0)) return;
  const TrackCovariance j = player_motion_jacobian(x_, t);  // at the prior mean
  x_ = player_motion(x_, t);                                // eq. (2)
  TrackState q;
  q << config_.sigma_x * config_.sigma_x, config_.sigma_y * config_.sigma_y,
      config_.sigma_theta * config_.sigma_theta, config_.sigma_speed * config_.sigma_speed,
      config_.sigma_turn_rate * config_.sigma_turn_rate;
  p_ = j * p_ * j.transpose();  // eq. (3)
  p_.diagonal() += q * t;       // Σ_a(t), eq. (4)
  p_ = (0.5 * (p_ + p_.transpose())).eval();
}

void PlayerTrack::fuse(const TrackState& mean, const TrackCovariance& covariance) {
  const TrackCovariance identity = TrackCovariance::Identity();
  const TrackCovariance info_r = p_.ldlt().solve(identity);          // Σ_r⁻¹
  const TrackCovariance info_s = covariance.ldlt().solve(identity);  // Σ_s⁻¹
  TrackCovariance info = info_r + info_s;
  info = (0.5 * (info + info.transpose())).eval();
  TrackCovariance fused = info.ldlt().solve(identity);  // eq. (6)
  fused = (0.5 * (fused + fused.transpose())).eval();
  // Eq. (5) rearranged: Σ(Σ_r⁻¹ x_r + Σ_s⁻¹ x_s) = x_r + Σ Σ_s⁻¹ (x_s − x_r), θ difference wrapped.
  TrackState innovation = mean - x_;
  innovation(2) = csf::model::normalize_angle(innovation(2));
  x_ += fused * (info_s * innovation);
  x_(2) = csf::model::normalize_angle(x_(2));
  p_ = fused;
}

}  // namespace csf::perception
