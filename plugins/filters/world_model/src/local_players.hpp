#pragma once
// The players this robot observes itself (paper III-B): each frame of player percepts goes to
// the global frame through the pose from self-localization, and "for each object detected ... the
// on-board perception system computes heading and velocity information based on the last few
// observations belonging to this object using differentiation" — csf::perception::
// ObjectDifferentiator, which associates each frame with the previous frame's objects by nearest
// neighbour within its gate.
//
// The differentiator forgets an object the first frame it is missed. Here an object stays for
// stale_after seconds after its last sighting (moved on at its differentiated velocity), so one
// missed frame does not make a teammate vanish from the world model; when an object reappears the
// differentiator gives it a new id, and the lingering entry nearest to it within the gate is
// replaced (keeping its identity) rather than left as a duplicate.
//
// Identity (teammate/opponent and shirt number) cannot be told from a scan (III-A); it is set
// from the global model by the caller (set_identity) and kept by the entry.
#include <cstdint>
#include <vector>

#include <csf/model/tracked_object.hpp>
#include <csf/perception/player_extraction.hpp>
#include <csf/time.hpp>

namespace csf::world_model {

struct LocalPlayersConfig {
  perception::ObjectDifferentiatorConfig differentiation;
  double stale_after = 0.5;  // s
  // Σ of a reported player: position σ, and θ, v, ω σ's when the heading is known (moving
  // faster than heading_min_speed) — else the uninformative ones.
  double sigma_xy = 0.1;                            // m
  double sigma_theta = 0.3;                         // rad
  double sigma_speed = 0.3;                         // m/s
  double sigma_turn_rate = 1.0;                     // rad/s
  double unknown_sigma_theta = 1.8137993642342178;  // rad, π/√3
  double unknown_sigma_speed = 10.0;                // m/s
  double unknown_sigma_turn_rate = 10.0;            // rad/s
};

struct LocalPlayer {
  perception::DifferentiatedObject object;
  TimePoint last_seen{};
  model::ObjectIdentity identity = model::ObjectIdentity::unknown;
  std::uint8_t player = 0;  // shirt number of a teammate
};

class LocalPlayers {
 public:
  explicit LocalPlayers(const LocalPlayersConfig& config)
      : config_(config), differentiator_(config.differentiation) {}

  /// One frame of global positions at time t (frames in time order).
  void observe(const std::vector<Eigen::Vector2d>& positions, TimePoint t);
  /// Drops entries whose last sighting is more than stale_after before t.
  void expire(TimePoint t);

  std::vector<LocalPlayer>& entries() { return entries_; }
  const std::vector<LocalPlayer>& entries() const { return entries_; }
  /// An entry as a track predicted to t (constant differentiated velocity), with its Σ.
  model::TrackedObject track(const LocalPlayer& entry, TimePoint t) const;

 private:
  LocalPlayersConfig config_;
  perception::ObjectDifferentiator differentiator_;
  std::vector<LocalPlayer> entries_;
};

}  // namespace csf::world_model
