#pragma once
// The robot's own ball track (paper III-A/III-B): each ball percept becomes a global position
// with the covariance of eqs. 7–8 (BallObservation::from_percept, the observer's pose from
// self-localization) and is fused into a ball Kalman filter with the motion model of eqs. 10–11
// (BallKalman, the same filter the global integration uses). The robot has no Markov grid: the
// paper's robots picked "the blob closest to the previously selected blob", so a sighting farther
// than jump_distance from the predicted track (a kick the filter cannot follow, a new blob) starts
// the track again instead of being fused. A track without a sighting for stale_after seconds is
// dropped: the ball is then no longer "observed by the robot" and the global model may fill it in.
#include <optional>

#include <csf/model/tracked_object.hpp>
#include <csf/perception/ball_kalman.hpp>
#include <csf/perception/ball_observation.hpp>
#include <csf/time.hpp>

namespace csf::world_model {

struct LocalBallConfig {
  perception::BallObservationConfig observation;
  perception::BallKalmanConfig kalman;
  double jump_distance = 1.0;  // m
  double stale_after = 0.5;    // s
};

class LocalBall {
 public:
  explicit LocalBall(const LocalBallConfig& config) : config_(config), kalman_(config.kalman) {}

  /// One sighting at range/bearing (robot frame) from a robot at `observer` (global), time t.
  void observe(const model::Pose2D& observer, double range, double bearing, TimePoint t);
  /// Drops the track when its last sighting is more than stale_after before t.
  void expire(TimePoint t);
  /// The track predicted to t (identity ball), none without a track.
  std::optional<model::TrackedObject> estimate(TimePoint t) const;
  std::optional<TimePoint> last_seen() const { return last_seen_; }

 private:
  LocalBallConfig config_;
  perception::BallKalman kalman_;
  std::optional<TimePoint> last_seen_;  // also the time the Kalman state refers to
};

}  // namespace csf::world_model
