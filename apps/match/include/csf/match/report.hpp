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

/// The counts a team's Table I, Table II and localization error are computed from. Reports keep
/// them so that several matches pool exactly (combine_reports): the mean over every holding of
/// every match, not the mean of the matches' means.
struct TeamTally {
  struct Role {
    std::int64_t holdings = 0;           // uninterrupted holdings by one player
    std::int64_t held_cycles = 0;        // their cycles, summed
    std::int64_t duplicated_cycles = 0;  // cycles in which two or more held it
    std::int64_t changes = 0;            // changes into or out of it
  };
  std::map<std::string, Role> roles;  // active, strategic, support
  // Per role (field roles and goalkeeper): module → cycles it ran in that role.
  std::map<std::string, std::map<std::string, std::int64_t>> module_cycles;
  double error_sum_m = 0.0, error_sum_rad = 0.0;  // over the records that say localized
  std::int64_t localized_records = 0;

  void add(const TeamTally& other);
};

/// One CS Freiburg team's Table I, Table II and localization error.
struct TeamFigures {
  std::map<std::string, RoleFigures> roles;  // active, strategic, support
  // Per role (field roles and goalkeeper): module → percent of the cycles in that role.
  std::map<std::string, std::map<std::string, double>> skills;
  double mean_error_m = 0.0, mean_error_deg = 0.0;  // over the records that say localized
  TeamTally tally;                                  // what the figures above come from
};

/// The figures of a tally; `period_s` is the cycle period.
TeamFigures figures_of(const TeamTally& tally, double period_s);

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
  TeamTally tally;                   // the own team's counts behind roles, skills, mean_error
  double period_s = 0.1;             // the cycle period of the log
  std::optional<std::int64_t> seed;  // from the log header
};

/// Throws nlohmann::json::exception if a cycle lacks a key it needs (`opponent_players` too, in
/// every cycle, once one cycle has a non-empty one).
Report compute_report(const MatchLogData& log);
nlohmann::json to_json(const Report& report);
std::string to_text(const Report& report);

/// Several matches as one (csf report LOG LOG ...): scores, violations, failures, observations
/// and times summed; Table I, Table II and the localization error pooled from the tallies; the
/// real-time factor of all simulated over all wall seconds; `against` the common opponent or
/// "various opponents"; the second team's figures pooled over the matches that have them.
/// Throws csf::Error(config_invalid) for no reports or logs of different cycle periods.
Report combine_reports(const std::vector<Report>& reports);

/// One match of a series and the log it came from.
struct SeriesMatch {
  std::filesystem::path log;
  Report report;
};
/// A log that could not be reported, and why.
struct SeriesProblem {
  std::filesystem::path log;
  std::string error;
};
/// The series report: `total` (combine_reports of the matches) under the single report's keys,
/// plus "matches" (per log: log, seed, score, violations, failures, real-time factor, truncated)
/// and, if any, "left_out" (log, error).
nlohmann::json series_json(const std::vector<SeriesMatch>& matches, const Report& total,
                           const std::vector<SeriesProblem>& left_out);
/// The same as text: one line per match, then the pooled report.
std::string series_text(const std::vector<SeriesMatch>& matches, const Report& total,
                        const std::vector<SeriesProblem>& left_out);

/// A series against a baseline series on the same seeds (csf report LOG... --baseline DIR): an
/// A/B test of a change. Matches are paired by the seed in their log headers.
struct PairedComparison {
  int paired = 0;
  double goal_difference = 0.0;           // own − opp per match, this series, over the pairs
  double baseline_goal_difference = 0.0;  // the same, the baseline
  double delta = 0.0;                     // mean over the pairs of this − baseline
  double standard_error = 0.0;            // of delta (sample sd / √pairs); 0 below two pairs
  int violations = 0, baseline_violations = 0;  // CS Freiburg's, over the pairs
  std::vector<std::filesystem::path> unpaired;  // logs without a partner (or without a seed)
};
PairedComparison compare_series(const std::vector<SeriesMatch>& series,
                                const std::vector<SeriesMatch>& baseline);
nlohmann::json to_json(const PairedComparison& comparison);
std::string to_text(const PairedComparison& comparison, const std::string& baseline_name);

}  // namespace csf::match
