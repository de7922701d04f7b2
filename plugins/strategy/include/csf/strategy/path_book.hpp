#pragma once
// The receiving side of path sharing (paper IV-C): it keeps each teammate's latest path
// announcement, forgets it after `stale_after` (the teammate stopped following a path, or its
// messages are lost), and refuses announcements that cannot be a path (non-finite or absurd
// numbers, too many waypoints) so that a garbled message never reaches the coordination. No
// kernel: the PathSharing component and the tests drive it.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include <csf/model/team_message.hpp>
#include <csf/time.hpp>

namespace csf::strategy {

struct PathSharingConfig {
  double stale_after = 0.35;  // s: older announcements are forgotten (3 lost cycles)
  int max_waypoints = static_cast<int>(model::kMaxPathWaypoints);  // senders thin longer paths
  double max_speed = 5.0;        // m/s: faster is not a robot of this league
  double max_coordinate = 20.0;  // m from the field centre
  /// Throws csf::Error(parameter_range) naming the member.
  void validate() const;
};

/// Why an announcement was refused, or "" if it is a path.
std::string path_problem(const model::PathAnnouncement& path, const PathSharingConfig& config);

class PathBook {
 public:
  explicit PathBook(PathSharingConfig config = {}) : config_(config) {}

  /// Takes the path of a message that arrived at `arrived`, if it has one from a teammate (not
  /// the global integrator). Returns false for a refused one (it is dropped; the teammate's
  /// older path stays until it is stale). An announcement older than the one held is ignored
  /// (reordered delivery).
  bool receive(const model::TeamMessage& message, TimePoint arrived);

  /// The teammates' fresh paths at `now`, by player number.
  model::TeamPaths fresh(TimePoint now) const;

  std::size_t refused() const { return refused_; }
  const PathSharingConfig& config() const { return config_; }

 private:
  PathSharingConfig config_;
  struct Held {
    model::TeammatePath path;
    std::uint64_t sequence = 0;
    TimePoint arrived{};
  };
  std::map<model::PlayerId, Held> latest_;
  std::size_t refused_ = 0;
};

}  // namespace csf::strategy
