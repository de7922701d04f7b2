#pragma once
// Shared helpers of the perception tests: deterministic Gaussian noise and eq.-7 sightings.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "csf/model/geometry.hpp"
#include "csf/perception/ball_observation.hpp"
#include "csf/time.hpp"

namespace csf::perception::testing {

/// std::mt19937_64 with our own Box–Muller, so the numbers are the same with every standard
/// library (std::normal_distribution is implementation-defined).
class Noise {
 public:
  explicit Noise(std::uint64_t seed) : engine_(seed) {}
  double uniform() {  // (0, 1]
    return (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;
  }
  double gaussian() {
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

/// A sighting of `ball` by a robot at `observer` with eq.-7 noise: range error N(0, r σ_rb²),
/// bearing error N(0, σ_φb²); the observation is then built from the noisy percept.
inline BallObservation sight(const csf::model::Pose2D& observer, const Eigen::Vector2d& ball,
                             Noise& noise, const BallObservationConfig& config = {}) {
  const Eigen::Vector2d d = ball - observer.position();
  const double r = d.norm();
  const double phi = std::atan2(d.y(), d.x()) - observer.theta;
  const double r_noisy = std::max(0.0, r + std::sqrt(r) * config.sigma_range * noise.gaussian());
  const double phi_noisy = phi + config.sigma_bearing * noise.gaussian();
  return BallObservation::from_percept(observer, r_noisy, phi_noisy, config);
}

inline TrackState state(double x, double y, double theta, double v, double omega) {
  TrackState s;
  s << x, y, theta, v, omega;
  return s;
}

/// ∂motion/∂x by central differences, h = 1e-6: truncation error h²/6·|F'''| ≈ 1e-12·(v t³
/// ω-terms ≤ 10) and rounding ≈ 1e-16·|F|/h ≈ 1e-9 for |F| ≤ 10, so 1e-7 separates a right
/// Jacobian from a wrong one. The heading difference is wrapped.
template <class Motion>
TrackCovariance numeric_jacobian(Motion motion, const TrackState& x) {
  TrackCovariance j;
  const double h = 1e-6;
  for (int k = 0; k < 5; ++k) {
    TrackState lo = x, hi = x;
    lo(k) -= h;
    hi(k) += h;
    TrackState d = motion(hi) - motion(lo);
    d(2) = csf::model::normalize_angle(d(2));
    j.col(k) = d / (2 * h);
  }
  return j;
}

inline TimePoint at_seconds(double s) {
  return TimePoint(std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s)));
}

}  // namespace csf::perception::testing
