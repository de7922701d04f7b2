#pragma once
// A small match log written by hand (docs/match.md, "Log format"), for the tests of
// `csf report --plots` and the command: 3 s at 100 ms, every figure chosen so that where and in
// what colour it is drawn is known.
//   - player 1 (goalkeeper) stands at (−4, 0), role goalkeeper, module Goalie;
//   - player 2 drives along y = 1 from x = −3 at 0.5 m/s: active (GoToBall for cycles 0–14,
//     DribbleBall for 15–19, so 75 % and 25 %), then support (ObserveBall) for cycles 20–29;
//   - player 3 stands at (1, −1), strategic (GoToPos);
//   - the true ball rolls along y = −1.5 from x = 0 at 1 m/s; the global model puts it 0.5 m
//     lower, along y = −2;
//   - one opponent drives along x = 3 from y = 0 at 0.5 m/s;
//   - CS Freiburg scores at t = 1.5 s (cycle 15).
// `second_half_from`: cycles from this one on are in half 2 (default: none).
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace synthetic_log {

inline nlohmann::json header() {
  return {{"format", "csf-match-log"},
          {"version", 1},
          {"csf", "0.1.0"},
          {"seed", 1},
          {"field", "2001"},
          {"opponent", "rushers"},
          {"half_seconds", 3},
          {"halves", 1},
          {"localization", "LineLocalization"},
          {"period_s", 0.1},
          {"players", {1, 2, 3, 4}},
          {"goalkeeper", 1}};
}

inline nlohmann::json player(int number, double x, double y, const std::string& role,
                             const std::string& module) {
  return {{"number", number},           {"truth", {x, y, 0.0}}, {"pose", {x, y, 0.0}},
          {"localized", true},          {"ball", nullptr},      {"role", role},
          {"utility", {{"none", 0.0}}}, {"module", module},     {"activation", 0.9}};
}

inline nlohmann::json cycle(int i, int second_half_from = 1000) {
  const double t = 0.1 * i;
  const bool scored = i >= 15;
  nlohmann::json events = nlohmann::json::array();
  if (i == 15) {
    events.push_back(
        {{"t", 1.5}, {"kind", "goal"}, {"text", "goal for CS Freiburg (1:0)"}, {"team", "own"}});
  }
  const char* module2 = i < 15 ? "GoToBall" : i < 20 ? "DribbleBall" : "ObserveBall";
  return {{"cycle", i},
          {"t", t},
          {"wall_s", 0.01 * (i + 1)},
          {"half", i >= second_half_from ? 2 : 1},
          {"score", {scored ? 1 : 0, 0}},
          {"ball", {0.1 * i, -1.5}},
          {"opponents", {{3.0, 0.05 * i, 1.57}}},
          {"players",
           {player(1, -4.0, 0.0, "goalkeeper", "Goalie"),
            player(2, -3.0 + 0.05 * i, 1.0, i < 20 ? "active" : "support", module2),
            player(3, 1.0, -1.0, "strategic", "GoToPos")}},
          {"global_ball", {0.1 * i, -2.0}},
          {"ball_filter", {{"observations", 3 * i}, {"rejected", 0}}},
          {"failures", nlohmann::json::array()},
          {"events", events}};
}

/// Writes the header and `cycles` cycle lines (no summary) to `file`.
inline void write(const std::filesystem::path& file, int cycles = 30, int second_half_from = 1000) {
  std::ofstream out(file, std::ios::trunc);
  out << header().dump() << '\n';
  for (int i = 0; i < cycles; ++i) out << cycle(i, second_half_from).dump() << '\n';
}

}  // namespace synthetic_log
