#pragma once
// A simulated match (docs/match.md): CS Freiburg — goalkeeper and three field players, each
// running the whole stack as plugins (simulated sensors, localization, world model, role
// negotiation, path sharing, the behavior network and its skills), plus the off-field global
// sensor integration — against an opponent team (scripted rushers, or a second CS Freiburg team
// that plays in a mirrored field frame), refereed, as fast as the CPU allows. The
// caller drives it one control cycle at a time and may log every cycle (csf/match/match_log.hpp).
//
//   csf::match::Match match(options);
//   while (match.step()) { if (match.cycle() % 100 == 0) show(match.score()); }
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <csf/model/geometry.hpp>
#include <csf/sim/referee.hpp>
#include <csf/sim/team_host.hpp>

namespace csf::match {

/// The path-query bound of a match by default: iterations, not wall time, so that a seeded
/// match is the same match on any machine (a 5 ms budget found different paths under
/// different load: seeds 1-80 gave 17 ten-second violations and 809:576 with it, 9 and 852:576
/// with 1000 iterations).
inline constexpr int kDefaultPlanIterations = 1000;

struct MatchOptions {
  std::uint64_t seed = 1;
  double half_seconds = 600.0;  // "a game lasts 2×10 minutes" (paper, section I)
  int halves = 2;
  // rushers | freiburg (the same stack, robots 4–7) | none (an empty opponent half, for tests)
  std::string opponent = "rushers";
  std::string field = "2001";                     // 2001 (walls) | 2002 (poles)
  std::string localization = "LineLocalization";  // or MonteCarloLocalization
  std::filesystem::path networks;  // directory with field_player.ebn and goalkeeper.ebn
  // Directory with the role fields active/strategic/support.toml (empty: the shipped ones).
  std::filesystem::path fields;
  std::vector<std::filesystem::path> plugin_dirs;  // searched before the default plugin path
  bool watch = false;                              // reload changed networks, fields per cycle
  // BumpShootDefense switched on ("according to the strength of the opponent", paper V-B).
  // Unset: off against the rushers, which it helps (40 matches against the camera rushers,
  // seeds 1–40: 300:407 off, 276:451 on; 20 against the omniscient ones: 42:204 off, 38:206
  // on), on otherwise.
  std::optional<bool> bump_defense;
  bool bump_defense_on() const { return bump_defense.value_or(opponent != "rushers"); }
  // The goalkeeper's tactics (e) and (f), which assume the attacker kicks straight ahead
  // ("switched on or off at game start", paper V-A). Unset: off against the rushers, which
  // push the ball more than they kick it (40 matches against the omniscient rushers: 115:409
  // off, 76:482 on; 20 against the camera rushers: 151:220 off, 162:264 on), on otherwise.
  std::optional<bool> opponent_heading_tactics;
  bool heading_tactics() const { return opponent_heading_tactics.value_or(opponent != "rushers"); }
  double rusher_speed = 1.5;  // m/s, the rushers' top speed (CS Freiburg: 1 m/s)
  // What the rushers know of the ball: camera (their own cameras, shared) | omniscient.
  std::string rusher_perception = "camera";
  // The rushers' cameras (camera perception): field of view (360: omnidirectional vision) and
  // range. Otherwise the simulator's ball sensor, noise and misses included.
  double rusher_camera_fov_deg = 90.0;
  double rusher_camera_range = 5.0;  // m
  // true: the rushers drive through CS Freiburg's robots, pushing them (RusherConfig::charge);
  // false: they stop short of them, as a team under the rules must.
  bool rusher_charge = false;
  // Path queries bounded by this many planner iterations instead of 5 ms of wall time: the
  // same seed then plays the same match on any machine and load. 0: the time budget, as on a
  // robot (matches then depend on the machine and its load).
  int plan_iterations = kDefaultPlanIterations;
  /// Throws csf::Error(config_invalid) naming the option.
  void validate() const;
};

/// One CS Freiburg player's state after a cycle, for logs and reports. Poses and the ball are in
/// the world's frame, whichever frame the player works in.
struct PlayerView {
  int number = 0;          // shirt number, 1 = goalkeeper
  model::Pose2D truth;     // where the robot was when it sensed (before the physics step)
  model::Pose2D believed;  // its world model's own pose
  bool localized = false;
  std::optional<Eigen::Vector2d> ball;  // its world model's ball
  std::string role;
  std::array<double, 5> utility{};
  std::string module;  // the selected module, empty if none
  double activation = 0.0;
};

struct BallFilterCounts {
  std::uint64_t observations = 0;  // ball observations the global integration received
  std::uint64_t rejected = 0;      // of them, rejected by the Markov-grid outlier filter
};

class Match {
 public:
  /// Loads the plugins, builds world, players and referee and kicks off. Throws csf::Error for
  /// bad options, a refused plugin, or a player that cannot be set up (naming it).
  explicit Match(MatchOptions options);
  ~Match();
  Match(const Match&) = delete;
  Match& operator=(const Match&) = delete;

  /// One control cycle (100 ms of simulated time). Returns false once the match is over.
  bool step();

  bool finished() const;
  double time() const;  // simulated seconds since the start
  std::uint64_t cycle() const;
  sim::Score score() const;
  int half() const;
  const sim::HostCycle& last_cycle() const;        // the own team's
  const std::vector<PlayerView>& players() const;  // after the last step
  /// The second CS Freiburg team's players (opponent "freiburg"; empty otherwise), shirt
  /// numbers 1–4, after the last step.
  const std::vector<PlayerView>& opponent_players() const;
  std::optional<Eigen::Vector2d> global_ball() const;  // the global model's ball
  Eigen::Vector2d true_ball() const;                   // at sensing time
  std::vector<model::Pose2D> true_opponents() const;   // at sensing time, world frame
  BallFilterCounts ball_filter() const;
  const std::vector<sim::RefereeEvent>& events() const;      // all so far
  const std::vector<sim::RefereeEvent>& new_events() const;  // of the last step
  std::uint64_t failures() const;  // component failures so far (every player of both CS
                                   // Freiburg teams, every cycle)
  const std::vector<std::string>& first_failures() const;  // up to 20
  const MatchOptions& options() const;
  /// Where player `number`'s cycles spent their time so far (0: the global integration).
  std::vector<ComponentTiming> timings(int number) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace csf::match
