// Paper III-E: the Markov grid as observation filter for the ball Kalman filter.
#include "csf/perception/ball_fusion.hpp"

namespace csf::perception {

const char* to_string(GlobalBallFilter::Outcome outcome) {
  switch (outcome) {
    case GlobalBallFilter::Outcome::initiated:
      return "initiated";
    case GlobalBallFilter::Outcome::accepted:
      return "accepted";
    case GlobalBallFilter::Outcome::rejected:
      return "rejected";
    case GlobalBallFilter::Outcome::reinitialised:
      return "reinitialised";
    case GlobalBallFilter::Outcome::stale:
      return "stale";
  }
  return "?";
}

GlobalBallFilter::GlobalBallFilter(const GlobalBallFilterConfig& config)
    : config_((config.validate(), config)),
      grid_(config.area(), config.grid),
      kalman_(config.kalman) {}

const GlobalBallFilter::Counters& GlobalBallFilter::counters(int robot) const {
  static const Counters none;
  const auto it = counters_.find(robot);
  return it == counters_.end() ? none : it->second;
}

void GlobalBallFilter::predict_to(TimePoint t) {
  if (!now_) {
    now_ = t;
    return;
  }
  if (t <= *now_) return;
  const double dt = seconds(t - *now_);
  grid_.predict(dt);                    // eqs. 12–13
  if (has_track_) kalman_.predict(dt);  // eqs. 10–11
  now_ = t;
  if (has_track_ && seconds(t - last_accepted_) > config_.track_timeout) has_track_ = false;
}

void GlobalBallFilter::reinitialise(const Eigen::Vector2d& mode) {
  const auto [mean, cov] = grid_.local_moments(mode, config_.reinit_radius);
  TrackState x = TrackState::Zero();
  x.head<2>() = mean;
  TrackCovariance p = TrackCovariance::Zero();
  p.topLeftCorner<2, 2>() = cov;
  const BallObservationConfig& o = config_.observation;
  // Nothing is known of the motion: the same uninformative θ, v, ω as a sighting (eq. 9 style).
  p(2, 2) = o.sigma_theta * o.sigma_theta;
  p(3, 3) = o.sigma_speed * o.sigma_speed;
  p(4, 4) = o.sigma_turn_rate * o.sigma_turn_rate;
  kalman_.initiate(x, p);
  has_track_ = true;
}

GlobalBallFilter::Result GlobalBallFilter::integrate(const BallObservation& observation,
                                                     TimePoint t, int robot) {
  Counters& count = counters_[robot];
  Result result;
  if (now_ && t < *now_) {
    ++count.stale;
    result.outcome = Outcome::stale;
    return result;
  }
  predict_to(t);
  result.grid_update =
      grid_.update(observation.position(), observation.position_covariance());  // eqs. 14–15
  const MarkovGrid::Cell best = grid_.most_likely();
  result.most_likely = grid_.centre(best.ix, best.iy);
  result.distance = (observation.position() - result.most_likely).norm();

  const bool gated_in = result.distance <= config_.gate_distance;
  if (has_track_ &&
      (kalman_.state().head<2>() - result.most_likely).norm() > config_.reinit_distance) {
    // The track no longer corresponds to the most likely position: re-initialise it from the
    // grid around that cell. This is checked before fusing: the grid already holds this
    // sighting, so a gated-in sighting is used through the grid moments and not fused a second
    // time; and fusing first would drag a track that sat on a false peak only part of the way.
    reinitialise(result.most_likely);
    last_accepted_ = t;  // the new track is backed by the grid, i.e. by recent sightings
    result.outcome = Outcome::reinitialised;
    result.fused = gated_in;
  } else if (gated_in) {
    if (has_track_) {
      kalman_.fuse(observation.mean, observation.covariance);  // eqs. 5–6
      result.outcome = Outcome::accepted;
    } else {
      kalman_.initiate(observation.mean, observation.covariance);  // eq. 9
      has_track_ = true;
      result.outcome = Outcome::initiated;
    }
    result.fused = true;
    last_accepted_ = t;
  } else {
    result.outcome = Outcome::rejected;
  }
  if (result.fused) {
    ++count.accepted;
  } else {
    ++count.rejected;
  }
  return result;
}

std::optional<csf::model::TrackedObject> GlobalBallFilter::estimate() const {
  if (!has_track_) return std::nullopt;
  csf::model::TrackedObject ball;
  ball.identity = csf::model::ObjectIdentity::ball;
  ball.stamp = now_.value_or(TimePoint{});
  ball.state = kalman_.state();
  ball.covariance = kalman_.covariance();
  return ball;
}

}  // namespace csf::perception
