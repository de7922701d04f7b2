#pragma once
// The subcommands of `csf`, as plain functions (CLI11 stays in main.cpp). Each returns the
// process exit status: 0 ok, 1 the input has errors, 2 usage or I/O error.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace csf::app {

enum class OutputFormat { text, json };

struct PluginsOptions {
  std::vector<std::filesystem::path> paths;  // --path, searched before CSF_PLUGIN_PATH
  bool defaults = true;                      // also the build tree and the installed directory
  OutputFormat format = OutputFormat::text;
};
int plugins_command(const PluginsOptions& options);

struct ConfigCheckOptions {
  std::filesystem::path file;
  std::vector<std::filesystem::path> plugin_paths;  // --plugins, in addition to the file's
  OutputFormat format = OutputFormat::text;
};
int config_check_command(const ConfigCheckOptions& options);

struct LintOptions {
  std::vector<std::filesystem::path> files;
  std::vector<std::filesystem::path> plugin_dirs;  // --plugins: check skills against these
  bool werror = false;
  OutputFormat format = OutputFormat::text;
};
int lint_command(const LintOptions& options);

struct EbnEvalOptions {
  std::filesystem::path file;
  std::filesystem::path state;
  bool trace = false;
  int decisions = 1;
};
int ebn_eval_command(const EbnEvalOptions& options);

struct FmtOptions {
  std::vector<std::filesystem::path> files;
  bool check = false;  // report files that are not formatted, change nothing
};
int fmt_command(const FmtOptions& options);

struct GraphOptions {
  std::filesystem::path file;
  std::filesystem::path output;  // empty: stdout
};
int graph_command(const GraphOptions& options);

struct SimOptions {
  std::filesystem::path scenario;
  std::uint64_t seed = 1;
  std::optional<double> seconds;     // overrides the scenario's duration
  std::filesystem::path truth;       // ground truth JSON lines; "-": stdout; empty: none
  std::filesystem::path sensors;     // sensor readings JSON lines; empty: none
  std::filesystem::path events;      // referee events JSON lines; empty: none
  std::filesystem::path render_dir;  // pictures; empty: none
  std::string render_sensors;        // robot whose laser and percept the pictures show
  bool quiet = false;                // no progress and summary on stderr
};
int sim_command(const SimOptions& options);

struct MatchCommandOptions {
  std::filesystem::path config;  // --config; empty: defaults
  std::optional<std::uint64_t> seed;
  std::optional<double> seconds;  // per half
  std::optional<int> halves;
  std::optional<std::string> opponent;
  std::optional<std::string> field;
  std::optional<int> plan_iterations;
  std::filesystem::path log;  // empty: no log
  std::vector<std::filesystem::path> plugin_dirs;
  bool realtime = false;
  bool watch = false;
  bool quiet = false;
};
int match_command(const MatchCommandOptions& options);

/// csf match --seeds: the seeds, how many matches run at once, where their logs go.
struct MatchSeriesOptions {
  std::vector<std::uint64_t> seeds;
  int jobs = 1;
  std::filesystem::path log_dir;
};
/// "1-10", "3", "1-5,8,20-22" as seeds in that order; nullopt with `error` set if malformed.
std::optional<std::vector<std::uint64_t>> parse_seed_list(std::string_view text,
                                                          std::string& error);
/// Plays each seed as `csf match --seed N --log DIR/seed-N.log` (the other options as given), up
/// to `jobs` at once, each in its own process, then prints the series report of their logs.
/// Exit 0 all played, 1 a match failed (named, left out of the totals), 2 no log directory.
int match_series_command(const MatchCommandOptions& options, const MatchSeriesOptions& series);

struct ReportOptions {
  std::vector<std::filesystem::path> logs;  // one: that match; several: the series, pooled
  std::filesystem::path baseline;  // --baseline: a directory of logs to compare with, by seed
  OutputFormat format = OutputFormat::text;
  std::filesystem::path plots;  // --plots: write the pictures here; empty: none
  double trace_seconds = 60.0;  // --trace-seconds: window of one trace picture; 0: per half
};
int report_command(const ReportOptions& options);
/// A match of a series that left no log to report, and why (csf match --seeds).
struct MissingMatch {
  std::filesystem::path log;
  std::string error;
};
/// csf report's series report of options.logs (one or more), `missing` named among the logs
/// left out. Exit status as csf report's.
int series_report(const ReportOptions& options, const std::vector<MissingMatch>& missing = {});

struct LogDumpOptions {
  std::filesystem::path log;
};
int log_dump_command(const LogDumpOptions& options);

struct FuseOptions {
  std::filesystem::path input;   // observations, JSON lines
  std::filesystem::path config;  // TOML with [ball_filter] and [player_tracker]; empty: defaults
  std::filesystem::path output;  // fused world, JSON lines; "-": stdout
  bool quiet = false;            // no summary on stderr
  // Pictures of the ball filter's Markov grid (Fig. 8 of the paper), one PNG per `grid_every`
  // simulated seconds, into this directory; empty: none.
  std::filesystem::path grid_pictures;
  double grid_every = 1.0;     // s
  std::string field = "2001";  // the field drawn under the grid: 2001 (walls) or 2002 (poles)
};
/// 0 ok, 1 a malformed input line (skipped, the rest is fused) or a bad config, 2 usage or I/O.
int fuse_command(const FuseOptions& options);

}  // namespace csf::app
