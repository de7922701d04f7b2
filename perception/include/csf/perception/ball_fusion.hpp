#pragma once
// The global ball filter of the global sensor integration (paper III-E): a Markov grid used as
// an observation filter in front of the ball Kalman filter. Every sighting updates the grid;
// only sightings close to the grid's most likely cell are fused into the Kalman filter, the
// others are outliers; and when the Kalman estimate has drifted away from the most likely cell
// it is re-initialised there. "High accuracy through Kalman filtering together with high
// robustness through Markov localization."
#include <map>
#include <optional>

#include "csf/model/tracked_object.hpp"
#include "csf/perception/ball_kalman.hpp"
#include "csf/perception/ball_observation.hpp"
#include "csf/perception/markov_grid.hpp"
#include "csf/time.hpp"

namespace csf::perception {

struct GlobalBallFilterConfig {
  BallObservationConfig observation;  // for re-initialised tracks' θ, v, ω and for callers
  BallKalmanConfig kalman;
  MarkovGridConfig grid;
  // The grid covers the field plus a margin. 9 m × 5 m is the 2001 middle-size field (the
  // simulator's FieldConfig default); the 0.5 m margin covers the goals' depth and sightings that
  // land just beyond the lines because of range noise. Assumed.
  double field_length = 9.0;  // m
  double field_width = 5.0;   // m
  double margin = 0.5;        // m
  // Euclidean gate around the most likely cell: a sighting farther away is an outlier. Not a
  // Mahalanobis gate with Σ'_b: a close sighting has σ ≈ 2 cm across the line of sight, less
  // than a cell, and the mode of a 2-D grid without velocity lags a rolling ball, so such a gate
  // would reject good sightings. 0.5 m (assumed) is ≈ 3σ of the range error at 2.5 m plus a
  // cell, and far below the metres that separate a reflection from the ball.
  double gate_distance = 0.5;  // m
  // The Kalman estimate "does not correspond to the most likely position" when it is farther
  // than this from the centre of the most likely cell. Larger than the gate (assumed 0.75 m), so
  // that a track that is being pulled along by sightings the gate accepted is not thrown away.
  double reinit_distance = 0.75;  // m
  // Re-initialisation takes the mean and covariance of the grid in this disc around the most
  // likely cell (assumed 0.3 m, three cells: the peak without the far floor).
  double reinit_radius = 0.3;  // m
  // A track with no accepted sighting for this long is dropped: "e.g., 5 seconds in the current
  // implementation" (paper III-B). The grid keeps running.
  double track_timeout = 5.0;  // s

  GridArea area() const { return GridArea::field(field_length, field_width, margin); }
  /// Validates every member and the nested configs; keys are "ball_filter.<key>".
  void validate() const;
};

class GlobalBallFilter {
 public:
  enum class Outcome {
    initiated,      // gated in, and there was no track: eq. 9
    accepted,       // gated in and fused: eqs. 5–6
    rejected,       // an outlier: farther than gate_distance from the most likely cell
    reinitialised,  // the track was reset to the grid around the most likely cell; `fused` says
                    // whether this sighting was gated in (it is then in the grid moments)
    stale,          // older than the last integrated time: ignored, nothing changed
  };
  struct Result {
    Outcome outcome = Outcome::rejected;
    bool fused = false;  // the sighting went into the track (eqs. 5–6, 9, or via the grid)
    Eigen::Vector2d most_likely = Eigen::Vector2d::Zero();  // centre of the grid's best cell
    double distance = 0.0;                                  // sighting ↔ most_likely, m
    MarkovGrid::Update grid_update = MarkovGrid::Update::normal;
  };
  struct Counters {
    long accepted = 0;  // gated in (Result::fused)
    long rejected = 0;  // outliers (not gated in), whether or not the track was re-initialised
    long stale = 0;
  };

  explicit GlobalBallFilter(const GlobalBallFilterConfig& config = {});

  /// One sighting from `robot` at time t. Sightings must come in time order; equal times are
  /// fine (t' = 0, no prediction). An earlier t is ignored and counted (Outcome::stale): message
  /// reordering on the network is normal and a late sighting is older than what we know.
  Result integrate(const BallObservation& observation, TimePoint t, int robot);
  /// Predicts grid and track to t (t earlier than the last time: nothing happens), and drops the
  /// track after track_timeout without an accepted sighting.
  void predict_to(TimePoint t);

  /// The ball, if there is a track: none before the first accepted sighting or after a timeout.
  std::optional<csf::model::TrackedObject> estimate() const;
  const Counters& counters(int robot) const;
  const std::map<int, Counters>& all_counters() const { return counters_; }
  const MarkovGrid& grid() const { return grid_; }
  const GlobalBallFilterConfig& config() const { return config_; }

 private:
  void reinitialise(const Eigen::Vector2d& mode);

  GlobalBallFilterConfig config_;
  MarkovGrid grid_;
  BallKalman kalman_;
  bool has_track_ = false;
  std::optional<TimePoint> now_;
  TimePoint last_accepted_{};
  std::map<int, Counters> counters_;
};

const char* to_string(GlobalBallFilter::Outcome outcome);

}  // namespace csf::perception
