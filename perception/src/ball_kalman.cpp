// Eqs. (5)–(6), (9)–(11): the ball track's Kalman filter.
#include "csf/perception/ball_kalman.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "csf/model/geometry.hpp"

namespace csf::perception {
namespace {

// t' of eq. 10 for a speed v ≥ 0.
double rolling_time(double v, double t, double a) {
  return std::clamp(v / a, 0.0, t);
}

}  // namespace

void normalise_speed(TrackState& x, TrackCovariance* covariance) {
  if (x(3) < 0.0) {
    x(3) = -x(3);
    x(2) += std::numbers::pi;
    if (covariance != nullptr) {
      // J = diag(1, 1, 1, −1, 1): Σ ← J Σ J flips v's cross terms, keeps its variance.
      covariance->row(3) *= -1.0;
      covariance->col(3) *= -1.0;
    }
  }
  x(2) = csf::model::normalize_angle(x(2));
}

TrackState ball_motion(const TrackState& in, double t, double a) {
  TrackState x = in;
  normalise_speed(x, nullptr);
  const double v = x(3);
  const double tp = rolling_time(v, t, a);
  const double d = (v - 0.5 * a * tp) * tp;  // kinematic distance, see the header
  x(0) += std::cos(x(2)) * d;
  x(1) += std::sin(x(2)) * d;
  x(3) = tp < t ? 0.0 : v - a * tp;  // exactly 0 once stopped, no rounding residue
  return x;
}

TrackCovariance ball_motion_jacobian(const TrackState& in, double t, double a) {
  TrackState x = in;
  normalise_speed(x, nullptr);
  const double v = x(3), c = std::cos(x(2)), s = std::sin(x(2));
  const double tp = rolling_time(v, t, a);
  const double d = (v - 0.5 * a * tp) * tp;
  const bool rolling = v > a * t;
  TrackCovariance j = TrackCovariance::Identity();
  // Rolling: d = v t − ½ a t², ∂d/∂v = t = t'. Stopped: d = v²/(2a), ∂d/∂v = v/a = t'.
  j(0, 2) = -s * d;
  j(0, 3) = c * tp;
  j(1, 2) = c * d;
  j(1, 3) = s * tp;
  j(3, 3) = rolling ? 1.0 : 0.0;
  // The Jacobian is with respect to the normalised state; for an input with v < 0 the chain
  // rule through (v, θ) → (−v, θ + π) flips the v column.
  if (in(3) < 0.0) j.col(3) *= -1.0;
  return j;
}

TrackCovariance ball_prediction_jacobian(const TrackState& in, double t,
                                         const BallKalmanConfig& config) {
  TrackCovariance j = ball_motion_jacobian(in, t, config.deceleration);
  if (config.linearise_stop_as_rolling && std::abs(in(3)) <= config.deceleration * t) {
    const double theta = in(3) < 0.0 ? in(2) + std::numbers::pi : in(2);
    const double sign = in(3) < 0.0 ? -1.0 : 1.0;
    j(0, 3) = sign * std::cos(theta) * t;
    j(1, 3) = sign * std::sin(theta) * t;
    j(3, 3) = 1.0;
  }
  return j;
}

BallKalman::BallKalman(const BallKalmanConfig& config) : config_(config) {
  config_.validate();
}

void BallKalman::initiate(const TrackState& mean, const TrackCovariance& covariance) {
  x_ = mean;
  p_ = covariance;
  normalise_speed(x_, &p_);
}

void BallKalman::predict(double t) {
  if (!(t > 0.0)) return;
  const double a = config_.deceleration;
  const TrackCovariance j = ball_prediction_jacobian(x_, t, config_);
  x_ = ball_motion(x_, t, a);
  TrackState q;
  q << config_.sigma_x * config_.sigma_x, config_.sigma_y * config_.sigma_y,
      config_.sigma_theta * config_.sigma_theta, config_.sigma_speed * config_.sigma_speed,
      config_.sigma_turn_rate * config_.sigma_turn_rate;
  p_ = j * p_ * j.transpose();
  p_.diagonal() += q * t;  // Σ'_a(t)
  p_ = (0.5 * (p_ + p_.transpose())).eval();
}

void BallKalman::fuse(const TrackState& mean, const TrackCovariance& covariance) {
  const TrackCovariance identity = TrackCovariance::Identity();
  const TrackCovariance info_r = p_.ldlt().solve(identity);          // Σ_r⁻¹
  const TrackCovariance info_b = covariance.ldlt().solve(identity);  // Σ_b⁻¹
  TrackCovariance info = info_r + info_b;
  info = (0.5 * (info + info.transpose())).eval();
  TrackCovariance fused = info.ldlt().solve(identity);  // eq. 6
  fused = (0.5 * (fused + fused.transpose())).eval();
  // Eq. 5 rearranged: Σ(Σ_r⁻¹ x_r + Σ_b⁻¹ x_b) = x_r + Σ Σ_b⁻¹ (x_b − x_r), with the angle
  // difference wrapped: θ_b and θ_r are points on a circle, and a plain weighted mean of 3.1 and
  // −3.1 would land near 0, on the wrong side.
  TrackState innovation = mean - x_;
  innovation(2) = csf::model::normalize_angle(innovation(2));
  x_ += fused * (info_b * innovation);
  p_ = fused;
  normalise_speed(x_, &p_);
}

}  // namespace csf::perception
