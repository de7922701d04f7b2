// csf report LOG... [--plots DIR] and csf log dump LOG (docs/match.md).
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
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
struct Reported {
  std::vector<match::SeriesMatch> matches;
  std::vector<match::SeriesProblem> left_out;
  bool unreadable = false;  // a log could not be read at all (not just reported)
};

Reported report_all(const std::vector<std::filesystem::path>& files) {
  Reported r;
  for (const auto& file : files) {
    try {
      r.matches.push_back({file, report_of(file, match::read_match_log(file))});
    } catch (const Error& e) {
      fmt::print(stderr, "csf report: {}\n", e.what());
      r.left_out.push_back({file, e.what()});
      r.unreadable = r.unreadable || e.code() == ErrorCode::io;
    }
  }
  return r;
}

// The *.log files of a directory, in name order. Throws csf::Error(io) if it is not one.
std::vector<std::filesystem::path> logs_in(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw Error(ErrorCode::io, fmt::format("--baseline {}: not a directory", dir.string()));
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".log") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    throw Error(ErrorCode::io, fmt::format("--baseline {}: no *.log files in it", dir.string()));
  }
  return files;
}

}  // namespace

int series_report(const ReportOptions& options, const std::vector<MissingMatch>& missing) {
  // The baseline first: a wrong directory is refused before anything is printed.
  std::optional<Reported> baseline;
  if (!options.baseline.empty()) baseline = report_all(logs_in(options.baseline));
  Reported reported = report_all(options.logs);
  const auto& matches = reported.matches;
  auto& left_out = reported.left_out;
  const bool unreadable = reported.unreadable;
  for (const auto& m : missing) left_out.push_back({m.log, m.error});
  if (baseline) {
    for (const auto& p : baseline->left_out) left_out.push_back({p.log, "baseline: " + p.error});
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
  std::optional<match::PairedComparison> comparison;
  if (baseline) comparison = match::compare_series(matches, baseline->matches);
  if (options.format == OutputFormat::json) {
    nlohmann::json j = match::series_json(matches, total, left_out);
    if (comparison) {
      j["baseline"] = match::to_json(*comparison);
      j["baseline"]["dir"] = options.baseline.string();
    }
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("{}", match::series_text(matches, total, left_out));
    if (comparison) fmt::print("{}", match::to_text(*comparison, options.baseline.string()));
  }
  return left_out.empty() ? 0 : 1;
}

int report_command(const ReportOptions& options) {
  try {
    if (options.logs.size() > 1 && !options.plots.empty()) {
      fmt::print(stderr, "csf report: --plots draws one match: give one LOG ({} given)\n",
                 options.logs.size());
      return 2;
    }
    if (!options.baseline.empty() && !options.plots.empty()) {
      fmt::print(stderr,
                 "csf report: --plots draws one match and --baseline compares series: "
                 "give one of them\n");
      return 2;
    }
    return options.logs.size() == 1 && options.baseline.empty() ? one_match(options)
                                                                : series_report(options);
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
