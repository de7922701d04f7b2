#include "local_ball.hpp"

#include <algorithm>

namespace csf::world_model {

void LocalBall::observe(const model::Pose2D& observer, double range, double bearing, TimePoint t) {
  const auto o =
      perception::BallObservation::from_percept(observer, range, bearing, config_.observation);
  expire(t);
  if (last_seen_ && t >= *last_seen_) {
    kalman_.predict(seconds(t - *last_seen_));
    if ((kalman_.state().head<2>() - o.position()).norm() <= config_.jump_distance) {
      kalman_.fuse(o.mean, o.covariance);
    } else {
      kalman_.initiate(o.mean, o.covariance);
    }
  } else {
    // No track, or a sighting older than the track (a clock going backwards): start afresh.
    kalman_.initiate(o.mean, o.covariance);
  }
  last_seen_ = t;
}

void LocalBall::expire(TimePoint t) {
  if (last_seen_ && seconds(t - *last_seen_) > config_.stale_after) last_seen_.reset();
}

std::optional<model::TrackedObject> LocalBall::estimate(TimePoint t) const {
  if (!last_seen_) return std::nullopt;
  perception::BallKalman k = kalman_;
  k.predict(std::max(0.0, seconds(t - *last_seen_)));
  model::TrackedObject b;
  b.identity = model::ObjectIdentity::ball;
  b.stamp = t;
  b.state = k.state();
  b.covariance = k.covariance();
  return b;
}

}  // namespace csf::world_model
