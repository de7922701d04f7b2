#pragma once
// What `csf report` computes from a match log (docs/match.md, "Report"): the score; the paper's
// Table I (mean time a role was kept; mean time a role was not unique per role change) and
// Table II (share of time each module ran, per role); the share of ball observations the
// Markov filter rejected; the localization error; simulated seconds per wall second. For a
// second CS Freiburg team (a log with `opponent_players`) its Table I, Table II and localization
// error too.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace csf::match {

/// A log as read back: the header, every whole cycle line, the summary if the match ended. A
/// last line cut short (the process was killed while writing it) is dropped and noted.
struct MatchLogData {
  nlohmann::json header;
  std::vector<nlohmann::json> cycles;
  std::optional<nlohmann::json> summary;
  bool truncated = false;  // the last line was incomplete
};

/// Reads a log. Throws csf::Error: io if it cannot be read, config_invalid (with the line
/// number) if it is not a csf match log or a line other than the last is not JSON.
MatchLogData read_match_log(const std::filesystem::path& file);

struct RoleFigures {
  double kept_mean_s = 0.0;              // mean length of one player's uninterrupted holding
  double not_unique_per_change_s = 0.0;  // time held by two or more, per change into or out of it
  int changes = 0;
};

/// One CS Freiburg team's Table I, Table II and localization error.
struct TeamFigures {
  std::map<std::string, RoleFigures> roles;  // active, strategic, support
  // Per role (field roles and goalkeeper): module → percent of the cycles in that role.
  std::map<std::string, std::map<std::string, double>> skills;
  double mean_error_m = 0.0, mean_error_deg = 0.0;  // over the records that say localized
};

struct Report {
  int own = 0, opp = 0;
  // Who the opponent was, from the log header: "rushers (camera 90°, 5 m; 1.5 m/s)",
  // "rushers (omniscient; 1.5 m/s)", "freiburg", "none"; "opponent" if the header does not say.
  std::string against = "opponent";
  std::map<std::string, RoleFigures> roles;  // active, strategic, support
  // Per role (field roles and goalkeeper): module → percent of the cycles in that role.
  std::map<std::string, std::map<std::string, double>> skills;
  std::uint64_t ball_observations = 0, ball_rejected = 0;
  double mean_error_m = 0.0, mean_error_deg = 0.0;
  double duration_s = 0.0;
  double wall_s = 0.0;
  double realtime_factor = 0.0;
  std::uint64_t failures = 0;
  int own_penalty_violations = 0;       // 10-second violations by CS Freiburg
  int opponent_penalty_violations = 0;  // by the opponent (rushers or the second team)
  bool truncated = false;
  // The second CS Freiburg team's figures, if the log has players of it (opponent "freiburg");
  // the own team's stay in the fields above.
  std::optional<TeamFigures> opponent;
};

/// Throws nlohmann::json::exception if a cycle lacks a key it needs (`opponent_players` too, in
/// every cycle, once one cycle has a non-empty one).
Report compute_report(const MatchLogData& log);
nlohmann::json to_json(const Report& report);
std::string to_text(const Report& report);

}  // namespace csf::match
