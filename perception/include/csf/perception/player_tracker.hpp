#pragma once
// Global player tracking (paper III-C): the set of player tracks the global sensor integration
// keeps from the observations of all robots, with data association, track initiation and
// deletion, and the teammate/opponent identity.
//
// One integration is the report of one robot at time t: its own pose from self-localization
// and the players it sees, all in global coordinates. Per integration:
//  1. All tracks are predicted to t (eqs. 2–4); a track without an observation for
//     track_timeout is deleted ("e.g., 5 seconds in the current implementation", III-B).
//  2. The own pose of robot k goes to robot k's track — always, it is never part of the
//     assignment, and no other observation can take that track's identity. It is fused (eqs.
//     5–6) if within gate_distance, else the track is re-initiated from it (eq. 1, same id): self-
//     localization is accurate, so a jump means the robot was relocalized or carried. If robot k
//     has no track yet, the nearest opponent track within the gate is adopted — it is robot k
//     seen by others before k's first report — else a new track is started.
//     "Tracks containing a robot's own reported pose are teammates, all others opponents."
//  3. The seen players are assigned to the tracks except robot k's own (a robot does not see
//     itself) by an optimal assignment (assignment.hpp) on squared Euclidean distances between
//     observation and predicted track; pairs farther than gate_distance are never associated.
//     The number of associations is maximised first, the sum of squared distances second.
//     Associated observations are fused, the others start opponent tracks (eq. 1).
// Veloso et al.'s geometric method as the paper says; the distance is Euclidean, not Mahalanobis,
// as in the paper (and a Mahalanobis distance would let a track with a large Σ_r attract
// everything).
#include <cstdint>
#include <optional>
#include <vector>

#include "csf/model/tracked_object.hpp"
#include "csf/perception/player_track.hpp"
#include "csf/time.hpp"

namespace csf::perception {

enum class Team : std::uint8_t { own, opponent };
const char* to_string(Team team);

struct PlayerTrackerConfig {
  PlayerMotionConfig motion;
  PlayerObservationConfig observation;  // for callers building PlayerObservations
  // Pairs of observation and track farther apart than this are never associated (assumed 1 m:
  // 10σ of a seen player's position error, two robot diameters, and what a robot at 1 m/s
  // covers in a second of missed sightings). Also the distance within which an own pose adopts
  // an opponent track or is fused into its own track.
  double gate_distance = 1.0;  // m
  // A track without an associated observation for longer than this is deleted (paper III-B:
  // "e.g., 5 seconds").
  double track_timeout = 5.0;  // s

  /// Validates every member and the nested configs; keys are "player_tracker.<key>".
  void validate() const;
};

/// The observations of one robot at one time.
struct RobotReport {
  int robot = 1;                              // shirt number, 1..255
  std::optional<PlayerObservation> own_pose;  // none while self-localization is lost
  std::vector<PlayerObservation> seen;        // the players it sees
};

/// One track as the tracker reports it.
struct PlayerEstimate {
  std::uint32_t id = 0;  // unique for the tracker's lifetime, never reused
  Team team = Team::opponent;
  int robot = 0;  // the teammate's shirt number for Team::own, 0 for opponents
  TimePoint last_update{};
  TimePoint stamp{};  // the time state and covariance are predicted to
  TrackState state = TrackState::Zero();
  TrackCovariance covariance = TrackCovariance::Identity();

  csf::model::TrackedObject to_tracked_object() const;
};

class PlayerTracker {
 public:
  struct Result {
    bool stale = false;            // t was earlier than the last integration: nothing changed
    std::uint32_t own_track = 0;   // the track of the own pose (0: no own pose)
    bool own_reinitiated = false;  // the own pose was beyond the gate of its track
    std::vector<std::uint32_t> seen_tracks;  // per seen observation, the track it went into
    int initiated = 0;                       // new tracks (own pose included)
  };

  explicit PlayerTracker(const PlayerTrackerConfig& config = {});

  /// One robot's report at time t. Reports must come in time order; equal times are fine. An
  /// earlier t is ignored and counted (Result::stale). Throws std::invalid_argument for a robot
  /// number outside 1..255.
  Result integrate(const RobotReport& report, TimePoint t);
  /// Predicts all tracks to t (no-op for t not after the last time) and deletes the timed-out.
  void predict_to(TimePoint t);

  /// The tracks at the last integration time, in order of creation.
  std::vector<PlayerEstimate> estimates() const;
  /// The tracks predicted to t (t before the last time: as at the last time). The timeout is
  /// not applied: a query does not change the tracker.
  std::vector<PlayerEstimate> estimates_at(TimePoint t) const;
  std::size_t size() const { return tracks_.size(); }
  long stale_reports() const { return stale_; }
  std::optional<TimePoint> now() const { return now_; }
  const PlayerTrackerConfig& config() const { return config_; }

 private:
  struct Entry {
    std::uint32_t id;
    Team team;
    int robot;
    TimePoint last_update;
    PlayerTrack track;
  };
  Entry& start_track(const PlayerObservation& o, Team team, int robot, TimePoint t);
  PlayerEstimate estimate(const Entry& e) const;

  PlayerTrackerConfig config_;
  std::vector<Entry> tracks_;
  std::uint32_t next_id_ = 1;
  std::optional<TimePoint> now_;
  long stale_ = 0;
};

}  // namespace csf::perception
