// csf report LOG and csf log dump LOG (docs/match.md).
#include <fmt/format.h>

#include <cstdio>

#include <csf/error.hpp>
#include <csf/match/report.hpp>

#include "commands.hpp"

namespace csf::app {

int report_command(const ReportOptions& options) {
  try {
    const match::MatchLogData log = match::read_match_log(options.log);
    const match::Report report = match::compute_report(log);
    if (options.format == OutputFormat::json) {
      fmt::print("{}\n", match::to_json(report).dump(2));
    } else {
      fmt::print("{}", match::to_text(report));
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
