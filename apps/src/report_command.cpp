// csf report LOG [--plots DIR] and csf log dump LOG (docs/match.md).
#include <fmt/format.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

#include <csf/error.hpp>
#include <csf/match/report.hpp>
#include <csf/match/report_plots.hpp>

#include "commands.hpp"

namespace csf::app {

int report_command(const ReportOptions& options) {
  try {
    const match::MatchLogData log = match::read_match_log(options.log);
    match::Report report;
    try {
      report = match::compute_report(log);
    } catch (const nlohmann::json::exception& e) {  // a key missing or of the wrong type
      throw Error(ErrorCode::config_invalid,
                  fmt::format("{}: a cycle line lacks what the report needs: {}",
                              options.log.string(), e.what()));
    }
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
