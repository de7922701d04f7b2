// csf report LOG... [--plots DIR] and csf log dump LOG (docs/match.md).
#include <fmt/format.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

#include <csf/error.hpp>
#include <csf/match/report.hpp>
#include <csf/match/report_plots.hpp>

#include "commands.hpp"

namespace csf::app {

namespace {

// A log's report; a key missing or of the wrong type in a cycle becomes a csf::Error naming it.
match::Report report_of(const std::filesystem::path& file, const match::MatchLogData& log) {
  try {
    return match::compute_report(log);
  } catch (const nlohmann::json::exception& e) {
    throw Error(
        ErrorCode::config_invalid,
        fmt::format("{}: a cycle line lacks what the report needs: {}", file.string(), e.what()));
  }
}

int one_match(const ReportOptions& options) {
  const std::filesystem::path& file = options.logs.front();
  const match::MatchLogData log = match::read_match_log(file);
  const match::Report report = report_of(file, log);
  // The pictures first: if they cannot be written, the error is the last thing printed.
  std::vector<std::filesystem::path> plots;
  if (!options.plots.empty()) {
    plots = match::write_plots(log, options.plots, {.trace_seconds = options.trace_seconds});
  }
  if (options.format == OutputFormat::json) {
    nlohmann::json j = match::to_json(report);
    if (!options.plots.empty()) {
      j["plots"] = nlohmann::json::array();
      for (const auto& p : plots) j["plots"].push_back(p.string());
    }
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("{}", match::to_text(report));
    if (!options.plots.empty()) {
      fmt::print("\npictures written ({}):\n", plots.size());
      for (const auto& p : plots) fmt::print("  {}\n", p.string());
    }
  }
  return 0;
}

// Several logs: every readable one is reported and pooled; one that is not is named with its
// error, left out of the totals, and makes the exit status 1 (2 if none could be read).
int series(const ReportOptions& options) {
  std::vector<match::SeriesMatch> matches;
  std::vector<match::SeriesProblem> left_out;
  bool unreadable = false;
  for (const auto& file : options.logs) {
    try {
      matches.push_back({file, report_of(file, match::read_match_log(file))});
    } catch (const Error& e) {
      fmt::print(stderr, "csf report: {}\n", e.what());
      left_out.push_back({file, e.what()});
      unreadable = unreadable || e.code() == ErrorCode::io;
    }
  }
  if (matches.empty()) {
    fmt::print(stderr, "csf report: none of the {} logs could be reported\n", options.logs.size());
    return unreadable ? 2 : 1;
  }
  const match::Report total = match::combine_reports([&] {
    std::vector<match::Report> reports;
    for (const auto& m : matches) reports.push_back(m.report);
    return reports;
  }());
  if (options.format == OutputFormat::json) {
    fmt::print("{}\n", match::series_json(matches, total, left_out).dump(2));
  } else {
    fmt::print("{}", match::series_text(matches, total, left_out));
  }
  return left_out.empty() ? 0 : 1;
}

}  // namespace

int report_command(const ReportOptions& options) {
  try {
    if (options.logs.size() > 1 && !options.plots.empty()) {
      fmt::print(stderr, "csf report: --plots draws one match: give one LOG ({} given)\n",
                 options.logs.size());
      return 2;
    }
    return options.logs.size() == 1 ? one_match(options) : series(options);
  } catch (const Error& e) {
    fmt::print(stderr, "csf report: {}\n", e.what());
    return e.code() == ErrorCode::io ? 2 : 1;
  }
}

int log_dump_command(const LogDumpOptions& options) {
  try {
    const match::MatchLogData log = match::read_match_log(options.log);
    fmt::print("{}\n", log.header.dump());
    for (const auto& c : log.cycles) fmt::print("{}\n", c.dump());
    if (log.summary) fmt::print("{}\n", log.summary->dump());
    if (log.truncated) {
      fmt::print(stderr,
                 "csf log dump: the last line of {} was cut off (the match was killed); "
                 "everything before it is printed\n",
                 options.log.string());
    }
    return 0;
  } catch (const Error& e) {
    fmt::print(stderr, "csf log dump: {}\n", e.what());
    return e.code() == ErrorCode::io ? 2 : 1;
  }
}

}  // namespace csf::app
