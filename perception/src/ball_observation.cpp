// Eqs. (7)–(8): the global ball observation and its covariance Σ_b = ∇P Σ_p ∇P^T.
#include "csf/perception/ball_observation.hpp"

#include <algorithm>
#include <cmath>

namespace csf::perception {

TrackState percept_to_global(const csf::model::Pose2D& observer, const TrackState& p) {
  const double a = observer.theta + p(1);
  TrackState x;
  x << observer.x + p(0) * std::cos(a), observer.y + p(0) * std::sin(a), p(2), p(3), p(4);
  return x;
}

TrackCovariance percept_jacobian(const csf::model::Pose2D& observer, double range, double bearing) {
  const double a = observer.theta + bearing;
  const double c = std::cos(a), s = std::sin(a);
  TrackCovariance j = TrackCovariance::Identity();
  j(0, 0) = c;
  j(0, 1) = -range * s;
  j(1, 0) = s;
  j(1, 1) = range * c;
  return j;
}

TrackCovariance percept_covariance(double range, const BallObservationConfig& config) {
  const double r = std::max(range, config.min_range);
  TrackCovariance sp = TrackCovariance::Zero();
  sp(0, 0) = r * config.sigma_range * config.sigma_range;  // eq. 7: r_b σ_rb²
  sp(1, 1) = config.sigma_bearing * config.sigma_bearing;
  sp(2, 2) = config.sigma_theta * config.sigma_theta;
  sp(3, 3) = config.sigma_speed * config.sigma_speed;
  sp(4, 4) = config.sigma_turn_rate * config.sigma_turn_rate;
  return sp;
}

BallObservation BallObservation::from_percept(const csf::model::Pose2D& observer, double range,
                                              double bearing, const BallObservationConfig& config) {
  BallObservation o;
  o.observer = observer;
  o.range = range;
  o.bearing = csf::model::normalize_angle(bearing);
  TrackState p;
  p << range, o.bearing, 0.0, 0.0, 0.0;  // θ, v, ω: no information, defaults (see header)
  o.mean = percept_to_global(observer, p);
  // ∇P at the clamped range too: at r → 0 the bearing would otherwise contribute nothing.
  const TrackCovariance j =
      percept_jacobian(observer, std::max(range, config.min_range), o.bearing);
  o.covariance = j * percept_covariance(range, config) * j.transpose();
  o.covariance =
      (0.5 * (o.covariance + o.covariance.transpose())).eval();  // exact symmetry for LDLT
  return o;
}

BallObservation BallObservation::from_global(const csf::model::Pose2D& observer,
                                             const Eigen::Vector2d& ball,
                                             const BallObservationConfig& config) {
  const Eigen::Vector2d d = ball - observer.position();
  const double range = d.norm();
  const double bearing = range > 0.0 ? std::atan2(d.y(), d.x()) - observer.theta : 0.0;
  BallObservation o = from_percept(observer, range, bearing, config);
  o.mean.head<2>() = ball;  // exactly the reported point, not a round trip through cos/sin
  return o;
}

}  // namespace csf::perception
