#pragma once
// The replay behind `csf fuse`: re-runs the global sensor integration (GlobalBallFilter for the
// ball, PlayerTracker for the players) on recorded observations, one JSON object per line:
//   {"t": 12.3, "robot": 2, "pose": [x, y, theta], "ball": [x, y] or null,
//    "players": [[x, y] or [x, y, theta, v, omega], ...]}
// and writes, after each distinct t, one line with the fused ball, the player tracks and the
// ball sightings of that t the filter rejected. Format and config keys: docs/perception.md.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "csf/model/geometry.hpp"
#include "csf/perception/ball_fusion.hpp"
#include "csf/perception/player_tracker.hpp"

namespace csf::perception {

/// A player one robot sees: a position, and optionally heading θ, speed v, turn rate ω.
struct SeenPlayer {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector3d> motion;  // (θ, v, ω)
};

/// One input line.
struct FusionRecord {
  double t = 0.0;                       // s
  int robot = 1;                        // shirt number, 1..255
  csf::model::Pose2D pose;              // the robot's self-localization
  std::optional<Eigen::Vector2d> ball;  // none: the robot does not see the ball
  std::vector<SeenPlayer> players;
};

/// Parses one input line. On error returns the message "line N: what is wrong" (N is
/// `line_number`). Keys other than t, robot, pose, ball and players are ignored.
std::variant<FusionRecord, std::string> parse_fusion_line(std::string_view line, long line_number);

/// The configuration of the replay.
struct FusionConfig {
  GlobalBallFilterConfig ball_filter;
  PlayerTrackerConfig player_tracker;

  /// Throws csf::Error(config_invalid) from the nested validate()s.
  void validate() const;
};

/// Reads a TOML file with the optional tables [ball_filter], [ball_filter.grid],
/// [ball_filter.kalman] and [player_tracker] (keys: docs/perception.md), then validates.
/// Throws csf::Error: io (unreadable), config_syntax (TOML syntax, "file:line:col: ..."),
/// config_invalid (unknown key or non-number, "file:line:col: ...", or a validate() message).
FusionConfig parse_fusion_config(const std::filesystem::path& file);
FusionConfig parse_fusion_config_string(std::string_view text, const std::string& source_name);

/// One ball sighting of a step, as the filter judged it.
struct StepSighting {
  int robot = 0;
  csf::model::Pose2D pose;  // the reporting robot's pose
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();
  bool fused = false;  // false: rejected as an outlier (or stale)
};

/// The filters' state right after all records of one t were integrated and the tracks predicted
/// to t: what a picture of the step shows (the Markov grid of Fig. 8, the sightings, the poses).
struct FusionStep {
  double t = 0.0;
  const GlobalBallFilter* ball = nullptr;  // valid during the callback only
  std::vector<StepSighting> sightings;
  std::vector<std::pair<int, csf::model::Pose2D>> reporters;  // robot, pose (last record of t)
};
using StepObserver = std::function<void(const FusionStep&)>;

/// Feeds records in time order to a GlobalBallFilter and a PlayerTracker and produces one output
/// line per distinct t.
class FusionReplay {
 public:
  explicit FusionReplay(const FusionConfig& config = {});

  /// False if t is earlier than the last record's t (such a record must not be fed).
  bool in_order(double t) const { return !current_t_ || t >= *current_t_; }
  /// Integrates one record. If its t differs from the previous record's, returns the output
  /// line of the previous t first (without a newline). Throws std::invalid_argument if
  /// !in_order(record.t).
  std::optional<std::string> feed(const FusionRecord& record);
  /// The output line of the last t, if any record was fed and it was not returned yet.
  std::optional<std::string> finish();

  long records() const { return records_; }
  long ball_sightings() const { return sightings_; }
  long ball_rejected() const { return rejected_total_; }
  long output_lines() const { return output_lines_; }
  /// Called at every output line, after the step's records were integrated.
  void on_step(StepObserver observer) { observer_ = std::move(observer); }

 private:
  std::string emit(double t);

  FusionConfig config_;
  GlobalBallFilter ball_;
  PlayerTracker players_;
  std::optional<double> current_t_;
  bool pending_ = false;
  std::vector<int> rejected_;  // robots whose ball sightings at current_t_ were rejected
  StepObserver observer_;
  FusionStep step_;  // what current_t_ has seen so far, for the observer
  long records_ = 0, sightings_ = 0, rejected_total_ = 0, output_lines_ = 0;
};

struct ReplaySummary {
  long lines_skipped = 0;  // malformed or out of time order (empty lines are not counted)
  long records = 0;
  long output_lines = 0;
  long ball_sightings = 0;
  long ball_rejected = 0;
};

/// Reads JSON lines from `in`, writes output lines to `out`; each skipped line's message goes to
/// `report` ("line N: ..."). Empty (whitespace-only) lines are ignored.
/// `on_step`, if set, sees every step (FusionReplay::on_step).
ReplaySummary replay_fusion(std::istream& in, std::ostream& out, const FusionConfig& config,
                            const std::function<void(const std::string&)>& report,
                            const StepObserver& on_step = {});

}  // namespace csf::perception
