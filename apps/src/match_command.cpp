// csf match: CS Freiburg against an opponent (the rushers, a second CS Freiburg team, or none)
// in the simulator, headless (docs/match.md).
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include <csf/error.hpp>
#include <csf/match/match.hpp>
#include <csf/match/match_config.hpp>
#include <csf/match/match_log.hpp>
#include <csf/shipped_data.hpp>

#include "commands.hpp"

namespace csf::app {

namespace {

std::string score_text(const sim::Score& s) {
  return fmt::format("{}:{}", s.own, s.opponent);
}

}  // namespace

int match_command(const MatchCommandOptions& cli) {
  match::MatchOptions options;
  options.networks = shipped_data_dir(ShippedData::networks);
  try {
    if (!cli.config.empty()) {
      const auto problems = match::read_match_config(cli.config, options);
      for (const auto& p : problems) {
        fmt::print(stderr, "{}: error: {}\n", to_string(p.where), p.message);
      }
      if (!problems.empty()) return 1;
    }
    if (cli.seed) options.seed = *cli.seed;
    if (cli.seconds) options.half_seconds = *cli.seconds;
    if (cli.halves) options.halves = *cli.halves;
    if (cli.opponent) options.opponent = *cli.opponent;
    if (cli.field) options.field = *cli.field;
    if (cli.plan_iterations) options.plan_iterations = *cli.plan_iterations;
    options.plugin_dirs = cli.plugin_dirs;
    options.watch = cli.watch;
    options.validate();
  } catch (const Error& e) {
    fmt::print(stderr, "csf match: {}\n", e.what());
    return e.code() == ErrorCode::io ? 2 : 1;
  }

  const auto wall_start = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  try {
    match::Match m(options);
    std::optional<match::MatchLog> log;
    if (!cli.log.empty()) log.emplace(cli.log, m);
    if (!cli.quiet) {
      fmt::print(stderr, "csf match: CS Freiburg vs {} on the {} field, {} × {:.0f} s, seed {}\n",
                 options.opponent, options.field, options.halves, options.half_seconds,
                 options.seed);
    }
    double next_report = 10.0;
    for (bool running = true; running;) {
      running = m.step();
      if (log) log->cycle(m, wall());
      if (!cli.quiet) {
        for (const auto& e : m.new_events()) {
          if (e.kind == sim::EventKind::goal || e.kind == sim::EventKind::penalty_area_violation ||
              e.kind == sim::EventKind::half_time) {
            fmt::print(stderr, "  {:7.1f} s  {}\n", e.t_s, e.text);
          }
        }
        if (m.time() >= next_report) {
          fmt::print(stderr, "  {:7.1f} s  score {}  ({:.1f}× real time)\n", m.time(),
                     score_text(m.score()), m.time() / std::max(1e-9, wall()));
          next_report += 60.0;
        }
      }
      if (cli.realtime) {
        std::this_thread::sleep_until(wall_start + std::chrono::duration<double>(m.time()));
      }
    }
    if (log) log->finish(m, wall());
    fmt::print(
        "score {} (CS Freiburg : {}) after {:.0f} s simulated in {:.1f} s ({:.1f}× real "
        "time); {} component failures\n",
        score_text(m.score()), options.opponent, m.time(), wall(),
        m.time() / std::max(1e-9, wall()), m.failures());
    for (const auto& f : m.first_failures()) fmt::print(stderr, "  failure: {}\n", f);
    if (log) fmt::print("log written to {}\n", log->file().string());
    return 0;
  } catch (const Error& e) {
    fmt::print(stderr, "csf match: {}\n", e.what());
    return e.code() == ErrorCode::io ? 2 : 1;
  }
}

}  // namespace csf::app
