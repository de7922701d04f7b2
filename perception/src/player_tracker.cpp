// Paper III-C: global player tracking — data association, initiation, deletion, identity. Also
// the checks of every player-tracking parameter (as src/validate.cpp does for the ball).
#include "csf/perception/player_tracker.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>

#include <csf/error.hpp>

#include "checks.hpp"
#include "csf/perception/assignment.hpp"

namespace csf::perception {
namespace {

const detail::Checks checks("player_tracker");

}  // namespace

void PlayerMotionConfig::validate() const {
  checks.non_negative("motion.sigma_x", sigma_x);
  checks.non_negative("motion.sigma_y", sigma_y);
  checks.non_negative("motion.sigma_theta", sigma_theta);
  checks.non_negative("motion.sigma_speed", sigma_speed);
  checks.non_negative("motion.sigma_turn_rate", sigma_turn_rate);
}

void PlayerObservationConfig::validate() const {
  // Positive: Σ_s must be invertible for eqs. (5)–(6).
  checks.positive("observation.own_sigma_xy", own_sigma_xy);
  checks.positive("observation.own_sigma_theta", own_sigma_theta);
  checks.positive("observation.own_sigma_speed", own_sigma_speed);
  checks.positive("observation.own_sigma_turn_rate", own_sigma_turn_rate);
  checks.positive("observation.seen_sigma_xy", seen_sigma_xy);
  checks.positive("observation.seen_sigma_theta", seen_sigma_theta);
  checks.positive("observation.seen_sigma_speed", seen_sigma_speed);
  checks.positive("observation.seen_sigma_turn_rate", seen_sigma_turn_rate);
  checks.positive("observation.unknown_sigma_theta", unknown_sigma_theta);
  checks.positive("observation.unknown_sigma_speed", unknown_sigma_speed);
  checks.positive("observation.unknown_sigma_turn_rate", unknown_sigma_turn_rate);
}

void PlayerTrackerConfig::validate() const {
  motion.validate();
  observation.validate();
  checks.positive("gate_distance", gate_distance);
  checks.positive("track_timeout", track_timeout);
}

const char* to_string(Team team) {
  switch (team) {
    case Team::own:
      return "own";
    case Team::opponent:
      return "opponent";
  }
  return "?";
}

csf::model::TrackedObject PlayerEstimate::to_tracked_object() const {
  csf::model::TrackedObject o;
  o.id = id;
  o.identity = team == Team::own ? csf::model::ObjectIdentity::teammate
                                 : csf::model::ObjectIdentity::opponent;
  o.player = static_cast<std::uint8_t>(team == Team::own ? robot : 0);
  o.stamp = stamp;
  o.state = state;
  o.covariance = covariance;
  return o;
}

PlayerTracker::PlayerTracker(const PlayerTrackerConfig& config)
    : config_((config.validate(), config)) {}

void PlayerTracker::predict_to(TimePoint t) {
  if (!now_) {
    now_ = t;
    return;
  }
  if (t <= *now_) return;
  const double dt = seconds(t - *now_);
  for (Entry& e : tracks_) e.track.predict(dt);  // eqs. (2)–(4)
  now_ = t;
  std::erase_if(tracks_,
                [&](const Entry& e) { return seconds(t - e.last_update) > config_.track_timeout; });
}

PlayerTracker::Entry& PlayerTracker::start_track(const PlayerObservation& o, Team team, int robot,
                                                 TimePoint t) {
  Entry e{next_id_++, team, robot, t, PlayerTrack(config_.motion)};
  e.track.initiate(o);  // eq. (1)
  tracks_.push_back(std::move(e));
  return tracks_.back();
}

PlayerTracker::Result PlayerTracker::integrate(const RobotReport& report, TimePoint t) {
  if (report.robot < 1 || report.robot > 255) {
    throw std::invalid_argument(
        fmt::format("PlayerTracker: robot number {} is outside 1..255", report.robot));
  }
  Result result;
  if (now_ && t < *now_) {
    ++stale_;
    result.stale = true;
    return result;
  }
  predict_to(t);
  const double gate = config_.gate_distance;
  const auto is_own_track = [&](const Entry& e) {
    return e.team == Team::own && e.robot == report.robot;
  };

  if (report.own_pose) {
    const PlayerObservation& o = *report.own_pose;
    auto it = std::find_if(tracks_.begin(), tracks_.end(), is_own_track);
    if (it != tracks_.end()) {
      if ((it->track.position() - o.position()).norm() <= gate) {
        it->track.fuse(o);  // eqs. (5)–(6)
      } else {
        it->track.initiate(o);  // relocalized or carried: eq. (1), same id and identity
        result.own_reinitiated = true;
      }
      it->last_update = t;
      result.own_track = it->id;
    } else {
      // Robot k's first report (or the first after its track timed out): adopt the nearest
      // opponent track within the gate — that is robot k as the others have seen it so far.
      Entry* nearest = nullptr;
      double best = std::numeric_limits<double>::infinity();
      for (Entry& e : tracks_) {
        if (e.team != Team::opponent) continue;
        const double d = (e.track.position() - o.position()).norm();
        if (d <= gate && d < best) {
          best = d;
          nearest = &e;
        }
      }
      if (nearest != nullptr) {
        nearest->team = Team::own;
        nearest->robot = report.robot;
        nearest->track.fuse(o);
        nearest->last_update = t;
        result.own_track = nearest->id;
      } else {
        result.own_track = start_track(o, Team::own, report.robot, t).id;
        ++result.initiated;
      }
    }
  }

  // Data association of the seen players with every track but the robot's own.
  std::vector<std::size_t> candidates;
  candidates.reserve(tracks_.size());
  for (std::size_t j = 0; j < tracks_.size(); ++j) {
    if (!is_own_track(tracks_[j])) candidates.push_back(j);
  }
  const auto n = static_cast<Eigen::Index>(report.seen.size());
  const auto m = static_cast<Eigen::Index>(candidates.size());
  Eigen::MatrixXd cost(n, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d p = report.seen[static_cast<std::size_t>(i)].position();
    for (Eigen::Index j = 0; j < m; ++j) {
      cost(i, j) =
          (tracks_[candidates[static_cast<std::size_t>(j)]].track.position() - p).squaredNorm();
    }
  }
  const std::vector<int> assigned = gated_assignment(cost, gate * gate);
  result.seen_tracks.assign(report.seen.size(), 0);
  std::vector<std::size_t> unassigned;
  for (std::size_t i = 0; i < report.seen.size(); ++i) {
    if (assigned[i] < 0) {
      unassigned.push_back(i);
      continue;
    }
    Entry& e = tracks_[candidates[static_cast<std::size_t>(assigned[i])]];
    e.track.fuse(report.seen[i]);  // eqs. (5)–(6)
    e.last_update = t;
    result.seen_tracks[i] = e.id;
  }
  // After the loop above: start_track may reallocate tracks_.
  for (const std::size_t i : unassigned) {
    result.seen_tracks[i] = start_track(report.seen[i], Team::opponent, 0, t).id;
    ++result.initiated;
  }
  return result;
}

PlayerEstimate PlayerTracker::estimate(const Entry& e) const {
  PlayerEstimate out;
  out.id = e.id;
  out.team = e.team;
  out.robot = e.team == Team::own ? e.robot : 0;
  out.last_update = e.last_update;
  out.stamp = now_.value_or(TimePoint{});
  out.state = e.track.state();
  out.covariance = e.track.covariance();
  return out;
}

std::vector<PlayerEstimate> PlayerTracker::estimates() const {
  std::vector<PlayerEstimate> out;
  out.reserve(tracks_.size());
  for (const Entry& e : tracks_) out.push_back(estimate(e));
  return out;
}

std::vector<PlayerEstimate> PlayerTracker::estimates_at(TimePoint t) const {
  std::vector<PlayerEstimate> out;
  out.reserve(tracks_.size());
  const bool ahead = now_ && t > *now_;
  const double dt = ahead ? seconds(t - *now_) : 0.0;
  for (const Entry& e : tracks_) {
    PlayerEstimate est = estimate(e);
    if (ahead) {
      PlayerTrack copy = e.track;
      copy.predict(dt);
      est.state = copy.state();
      est.covariance = copy.covariance();
      est.stamp = t;
    }
    out.push_back(est);
  }
  return out;
}

}  // namespace csf::perception
