// csf: the command-line entry point. Parses arguments and hands over to one subcommand.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "csf/log.hpp"
#include "csf/plugin_loader.hpp"
#include "csf/version.hpp"
#include "field_command.hpp"

namespace {

csf::app::OutputFormat to_format(const std::string& name) {
  return name == "json" ? csf::app::OutputFormat::json : csf::app::OutputFormat::text;
}

// A repeatable --plugins taking one value per occurrence: a greedy list would swallow the files
// that follow it ("lint --plugins DIR a.ebn b.ebn" took a.ebn for a plugin).
CLI::Option* add_plugins_option(CLI::App* command, std::vector<std::filesystem::path>& dirs,
                                const std::string& description) {
  return command->add_option("--plugins", dirs, description)
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"csf — a framework for teams of autonomous soccer robots (CS Freiburg design)",
               "csf"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  std::string log_level = "warn";
  app.add_flag("--version", show_version, "Print version, kernel ABI and compiler tag, and exit");
  app.add_option("--log-level", log_level,
                 "Log level: trace, debug, info, warn, error, critical, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();

  csf::app::PluginsOptions plugins;
  std::string plugins_format = "text";
  auto* plugins_cmd = app.add_subcommand(
      "plugins", "List every component of every plugin found, and every plugin that was refused");
  plugins_cmd->add_option("--path", plugins.paths,
                          "Plugin directory or file to search first (repeatable); then "
                          "CSF_PLUGIN_PATH, the build tree and the installed plugins");
  plugins_cmd->add_flag("!--no-default-path", plugins.defaults,
                        "Do not search the build tree's and the installed plugin directories");
  plugins_cmd->add_option("--format", plugins_format, "Output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();

  auto* config_cmd = app.add_subcommand("config", "Work with TOML configuration files");
  config_cmd->require_subcommand(1);
  csf::app::ConfigCheckOptions check;
  std::string check_format = "text";
  auto* check_cmd = config_cmd->add_subcommand(
      "check", "Check a configuration: syntax, keys, plugins, components, parameters, schedules");
  check_cmd->add_option("FILE", check.file, "The configuration file")->required();
  add_plugins_option(check_cmd, check.plugin_paths,
                     "Extra plugin directory or file (repeatable), searched before the file's "
                     "[plugins] path");
  check_cmd->add_option("--format", check_format, "Output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();

  csf::app::LintOptions lint;
  std::string lint_format = "gcc";
  auto* lint_cmd =
      app.add_subcommand("lint",
                         "Check behavior-network files (.ebn): syntax, names, types and "
                         "units, ranges, link-graph warnings");
  lint_cmd->add_option("FILE", lint.files, "Network files")->required();
  lint_cmd->add_option("--format", lint_format, "Diagnostics as gcc-style lines or a JSON array")
      ->check(CLI::IsMember({"gcc", "json"}))
      ->capture_default_str();
  lint_cmd->add_flag("--werror", lint.werror, "Treat warnings as errors");
  add_plugins_option(lint_cmd, lint.plugin_dirs,
                     "Plugin directory or file (repeatable): check skills and their parameters "
                     "against what the plugins declare (E007)");

  csf::app::FmtOptions fmt_options;
  auto* fmt_cmd =
      app.add_subcommand("fmt",
                         "Rewrite behavior-network files (.ebn) in the canonical layout, "
                         "comments kept");
  fmt_cmd->add_option("FILE", fmt_options.files, "Network files")->required();
  fmt_cmd->add_flag(
      "--check", fmt_options.check,
      "Change nothing; list the files that are not formatted and exit 1 if there are any");

  csf::app::GraphOptions graph;
  auto* graph_cmd =
      app.add_subcommand("graph",
                         "Print a behavior network as Graphviz DOT: goals, modules and "
                         "their links with strengths (like Fig. 15 of the paper)");
  graph_cmd->add_option("FILE", graph.file, "Network file")->required();
  graph_cmd->add_option("-o,--output", graph.output,
                        "Write the DOT text to this file instead of stdout");

  csf::app::MatchCommandOptions match;
  std::uint64_t match_seed = 1;
  double match_seconds = 600.0;
  int match_halves = 2;
  int match_plan_iterations = 0;
  std::string match_opponent, match_field;
  auto* match_cmd = app.add_subcommand(
      "match",
      "Play CS Freiburg (goalkeeper and three field players, the full plugin stack each) "
      "against an opponent in the simulator, headless, as fast as the CPU allows; print the "
      "progress and the score, optionally write a log (docs/match.md)");
  match_cmd->add_option("--config", match.config, "Match configuration (TOML, docs/match.md)");
  auto* match_seed_opt =
      match_cmd->add_option("--seed", match_seed, "Seed of the sensor, channel and planner noise");
  auto* match_seconds_opt =
      match_cmd->add_option("--seconds", match_seconds, "Simulated seconds per half (default 600)")
          ->check(CLI::Range(0.1, 86400.0));
  auto* match_halves_opt =
      match_cmd->add_option("--halves", match_halves, "Number of halves (default 2)")
          ->check(CLI::Range(1, 10));
  auto* match_opponent_opt =
      match_cmd
          ->add_option("--opponent", match_opponent,
                       "rushers (default), freiburg (a second CS Freiburg team, the same stack "
                       "in a mirrored field frame) or none")
          ->check(CLI::IsMember({"rushers", "freiburg", "none"}));
  auto* match_field_opt = match_cmd->add_option("--field", match_field, "2001 (default) or 2002")
                              ->check(CLI::IsMember({"2001", "2002"}));
  auto* match_plan_iterations_opt =
      match_cmd
          ->add_option("--plan-iterations", match_plan_iterations,
                       "Bound each path query by N planner iterations instead of 5 ms of wall "
                       "time, so that the same seed plays the same match on any machine "
                       "(default 1000; 0: the 5 ms time budget, as on a robot)")
          ->check(CLI::Range(0, 100000));
  match_cmd->add_option("--log", match.log,
                        "Write the match log here (JSON lines, one per cycle; docs/match.md)");
  add_plugins_option(match_cmd, match.plugin_dirs,
                     "Plugin directory, searched before the default ones (repeatable)");
  match_cmd->add_flag("--realtime", match.realtime, "Run at the speed of the wall clock");
  match_cmd->add_flag("--watch", match.watch,
                      "Reload changed network and role-field files between cycles (a broken "
                      "file is reported and the old version keeps running)");
  match_cmd->add_flag("-q,--quiet", match.quiet, "No progress on stderr");
  std::string match_seeds;
  csf::app::MatchSeriesOptions match_series;
  match_series.log_dir = "match-logs";
  auto* match_seeds_opt = match_cmd->add_option(
      "--seeds", match_seeds,
      "Play a series, one match per seed (\"1-10\", \"1,4,9\", \"1-5,8\"), each in its own "
      "process, logs in --log-dir, then print the series report (csf report LOG...)");
  auto* match_jobs_opt =
      match_cmd
          ->add_option("--jobs", match_series.jobs, "With --seeds: matches at once (default 1)")
          ->check(CLI::Range(1, 256));
  auto* match_log_dir_opt =
      match_cmd
          ->add_option("--log-dir", match_series.log_dir,
                       "With --seeds: directory for seed-N.log and seed-N.out (created if "
                       "missing)")
          ->capture_default_str();
  match_seeds_opt->excludes(match_seed_opt);
  match_jobs_opt->needs(match_seeds_opt);
  match_log_dir_opt->needs(match_seeds_opt);

  csf::app::ReportOptions report;
  std::string report_format = "text";
  auto* report_cmd = app.add_subcommand(
      "report",
      "Compute from a match log, or several pooled: score, roles (Table I), skills per role "
      "(Table II), ball filter, localization error, real-time factor, 10-second violations; "
      "with --plots, pictures of one match");
  report_cmd
      ->add_option("LOG", report.logs,
                   "Match log (csf match --log); several: one line per match, then the series "
                   "pooled (scores and violations summed, Tables I and II over all matches)")
      ->required();
  report_cmd->add_option(
      "--baseline", report.baseline,
      "Directory of logs (*.log, e.g. csf match --seeds ... --log-dir) to compare the LOGs with: "
      "matches paired by seed, the change in goal difference per match with its standard error");
  report_cmd->add_option("--format", report_format, "Output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  report_cmd->add_option(
      "--plots", report.plots,
      "Also write PNG pictures into this directory (created if missing): traces_h<half>_<start "
      "s>.png (true ball, global model's ball, own players, opponents pale; like Fig. 18), "
      "roles.png (role timeline of the field players with goals and referee events), "
      "skills.png (module shares per role); the files are listed after the report");
  report_cmd
      ->add_option("--trace-seconds", report.trace_seconds,
                   "Simulated seconds in one trace picture, counted from the start of each half "
                   "(0: one picture per half; otherwise at least 1)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();

  csf::app::LogDumpOptions log_dump;
  auto* log_cmd = app.add_subcommand("log", "Work with match logs");
  log_cmd->require_subcommand(1);
  auto* log_dump_cmd = log_cmd->add_subcommand(
      "dump", "Print a match log as JSON lines (header, one line per cycle, summary)");
  log_dump_cmd->add_option("LOG", log_dump.log, "Match log (csf match --log)")->required();

  csf::app::SimOptions sim;
  double sim_seconds = 0.0;
  auto* sim_cmd = app.add_subcommand(
      "sim",
      "Run a simulator scenario with scripted or idle robots; write the ground truth (JSON "
      "lines, one per 100 ms cycle), sensor readings and pictures");
  sim_cmd->add_option("--scenario", sim.scenario, "Scenario file (TOML; see sim/scenarios/)")
      ->required();
  sim_cmd->add_option("--seed", sim.seed, "Seed of the sensor and channel noise")
      ->capture_default_str();
  auto* seconds_opt = sim_cmd
                          ->add_option("--seconds", sim_seconds,
                                       "Simulated seconds to run (default: the scenario's "
                                       "duration_s)")
                          ->check(CLI::Range(0.0, 86400.0));
  sim_cmd->add_option("--truth", sim.truth,
                      "Write the ground truth here, one JSON line per cycle ('-': stdout)");
  sim_cmd->add_option("--sensors", sim.sensors,
                      "Write every robot's laser scan, ball percept, goal sightings and odometry "
                      "here, one JSON line per robot and cycle");
  sim_cmd->add_option("--events", sim.events,
                      "Write the referee's events here (goals, violations, ...), one JSON line "
                      "each; needs a [referee] in the scenario");
  sim_cmd->add_option("--render", sim.render_dir,
                      "Write pictures to this directory: start and end state, and the trace of "
                      "the run, as PNG and SVG");
  sim_cmd->add_option("--render-sensors", sim.render_sensors,
                      "Draw this robot's laser beams and ball percept on the state pictures");
  sim_cmd->add_flag("-q,--quiet", sim.quiet, "No progress or summary on stderr");

  csf::app::FuseOptions fuse;
  auto* fuse_cmd = app.add_subcommand(
      "fuse",
      "Re-run the global sensor integration (ball filter and player tracker) on recorded "
      "observations; write the fused ball, player tracks and rejected ball sightings per time. "
      "Exit 0 ok, 1 malformed input lines (reported with their line number, skipped, the rest "
      "fused) or a bad config, 2 usage or I/O error");
  fuse_cmd
      ->add_option("--input", fuse.input,
                   "Observations, one JSON object per line in time order: {\"t\": s, \"robot\": "
                   "n, \"pose\": [x, y, theta], \"ball\": [x, y] or null, \"players\": [[x, y] "
                   "or [x, y, theta, v, omega], ...]}")
      ->required();
  fuse_cmd->add_option("--config", fuse.config,
                       "TOML file with [ball_filter], [ball_filter.grid], [ball_filter.kalman] "
                       "and [player_tracker] settings (see docs/perception.md)");
  fuse_cmd
      ->add_option("--output", fuse.output,
                   "Write one JSON line per distinct t here ('-': stdout): {\"t\", \"ball\": "
                   "{x, y, vx, vy} or null, \"players\": [{id, x, y, team}], \"rejected\": "
                   "[{robot, kind}]}")
      ->required();
  fuse_cmd->add_option("--grid-pictures", fuse.grid_pictures,
                       "Write pictures of the ball filter's position probability grid (like Fig. "
                       "8 of the paper) with the sightings and the fused ball into this "
                       "directory, as grid_<t in ms>.png");
  fuse_cmd
      ->add_option("--grid-every", fuse.grid_every,
                   "Simulated seconds between two grid pictures (default 1; 0: every step)")
      ->check(CLI::NonNegativeNumber);
  fuse_cmd->add_option("--field", fuse.field, "Field drawn under the grid: 2001 or 2002")
      ->check(CLI::IsMember({"2001", "2002"}));
  fuse_cmd->add_flag("-q,--quiet", fuse.quiet, "No summary on stderr");

  auto* ebn_cmd = app.add_subcommand("ebn", "Work with behavior networks");
  ebn_cmd->require_subcommand(1);
  csf::app::EbnEvalOptions eval;
  auto* eval_cmd =
      ebn_cmd->add_subcommand("eval",
                              "Run decisions of a network on a state, without a robot; "
                              "prints the result as JSON");
  eval_cmd->add_option("FILE", eval.file, "Network file")->required();
  eval_cmd
      ->add_option("--state", eval.state,
                   "JSON file: {\"propositions\": {name: value}, \"features\": {name: value}}")
      ->required();
  eval_cmd->add_flag("--trace", eval.trace, "Add every iteration of the last decision");
  eval_cmd->add_option("--decisions", eval.decisions, "Number of decisions to run on the state")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();

  auto* field_cmd = app.add_subcommand("field", "Work with potential fields (fields/)");
  field_cmd->require_subcommand(1);
  csf::app::FieldRenderOptions field_render;
  auto* field_render_cmd = field_cmd->add_subcommand(
      "render",
      "Draw a role's potential field in a scene as a heat map with the players, the ball and "
      "the preferred pose (like Figs. 9-11 of the paper); print the pose");
  field_render_cmd->add_option("--scene", field_render.scene, "Scene file (TOML; fields/scenes/)")
      ->required();
  field_render_cmd->add_option("--role", field_render.role, "active, strategic or support")
      ->required();
  field_render_cmd->add_option("-o,--output", field_render.output, "The PNG to write")->required();
  field_render_cmd->add_option("--definitions", field_render.definitions,
                               "Directory with the field definitions <role>.toml (default: the "
                               "shipped fields/definitions/)");
  field_render_cmd->add_option("--pixels-per-metre", field_render.pixels_per_metre, "Picture scale")
      ->check(CLI::Range(10.0, 400.0))
      ->capture_default_str();
  field_render_cmd->add_flag("-q,--quiet", field_render.quiet, "Do not print the pose");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 uses exit code 0 for --help; everything else is a usage error (2).
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  csf::log::set_level(csf::log::parse_level(log_level));
  if (show_version) {
    fmt::print("csf {}\nkernel ABI {}\ncompiler tag {}\n", CSF_VERSION, csf::kernel_abi_version(),
               csf::kernel_compiler_tag());
    return 0;
  }
  if (plugins_cmd->parsed()) {
    plugins.format = to_format(plugins_format);
    return csf::app::plugins_command(plugins);
  }
  if (lint_cmd->parsed()) {
    lint.format =
        lint_format == "json" ? csf::app::OutputFormat::json : csf::app::OutputFormat::text;
    return csf::app::lint_command(lint);
  }
  if (fmt_cmd->parsed()) return csf::app::fmt_command(fmt_options);
  if (graph_cmd->parsed()) return csf::app::graph_command(graph);
  if (sim_cmd->parsed()) {
    if (*seconds_opt) sim.seconds = sim_seconds;
    return csf::app::sim_command(sim);
  }
  if (match_cmd->parsed()) {
    if (*match_seed_opt) match.seed = match_seed;
    if (*match_seconds_opt) match.seconds = match_seconds;
    if (*match_halves_opt) match.halves = match_halves;
    if (*match_opponent_opt) match.opponent = match_opponent;
    if (*match_field_opt) match.field = match_field;
    if (*match_plan_iterations_opt) match.plan_iterations = match_plan_iterations;
    if (*match_seeds_opt) {
      std::string error;
      const auto seeds = csf::app::parse_seed_list(match_seeds, error);
      if (!seeds) {
        fmt::print(stderr, "csf match: --seeds: {}\n", error);
        return 2;
      }
      if (!match.log.empty() || match.realtime || match.watch) {
        fmt::print(stderr,
                   "csf match: --seeds plays a series: its logs go to --log-dir, and --log, "
                   "--realtime and --watch are for one match\n");
        return 2;
      }
      match_series.seeds = *seeds;
      return csf::app::match_series_command(match, match_series);
    }
    return csf::app::match_command(match);
  }
  if (report_cmd->parsed()) {
    report.format = to_format(report_format);
    return csf::app::report_command(report);
  }
  if (log_dump_cmd->parsed()) return csf::app::log_dump_command(log_dump);
  if (fuse_cmd->parsed()) return csf::app::fuse_command(fuse);
  if (eval_cmd->parsed()) return csf::app::ebn_eval_command(eval);
  if (field_render_cmd->parsed()) return csf::app::field_render_command(field_render);
  if (check_cmd->parsed()) {
    check.format = to_format(check_format);
    return csf::app::config_check_command(check);
  }
  fmt::print("{}", app.help());
  return 2;
}
