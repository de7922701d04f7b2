#pragma once
// The match log (docs/match.md, "Log format"): JSON lines, written as the match runs and
// flushed after every cycle, so a killed match leaves a readable log up to its last whole line.
// Line 1 is the header; then one line per control cycle with ground truth, every own player's
// world model, role, utilities and selected module (and the same for a second CS Freiburg
// team's players, opponent "freiburg"), the global model, the score and the referee's events of
// that cycle; the last line (if the match ended) is the summary.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "csf/match/match.hpp"

namespace csf::match {

inline constexpr const char* kLogFormat = "csf-match-log";
inline constexpr int kLogVersion = 1;

class MatchLog {
 public:
  /// Creates (truncates) the file and writes the header. Throws csf::Error(io) naming the file.
  MatchLog(const std::filesystem::path& file, const Match& match);
  /// One cycle, after Match::step(); `wall_s` is the wall time since the match started.
  void cycle(const Match& match, double wall_s);
  /// The summary line (score, failures, wall time).
  void finish(const Match& match, double wall_s);
  const std::filesystem::path& file() const { return file_; }

 private:
  void line(const std::string& text);
  std::filesystem::path file_;
  std::ofstream out_;
};

}  // namespace csf::match
