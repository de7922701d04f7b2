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
// With `opponent_players` (a second CS Freiburg team, as `--opponent freiburg` logs it), the
// opponent's records, chosen so that its Table I and II are known (opponent_players() below).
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

// The second CS Freiburg team in cycle i, in the world's frame (goal at +x):
//   - player 1 (goalkeeper) stands at (4, 0) facing −x, module Goalie;
//   - player 2 is active (GoToBall) for cycles 0–9, then strategic (GoToPos) for 10–29;
//   - player 3 is strategic (no module) for cycles 0–11, then active (GoToBall) for 12–29: in
//     cycles 10 and 11 two players are strategic and none is active; in cycles 0–9 it is not
//     localized and its pose is 5 m off (which the localization error must not count);
//   - player 4 is support (ObserveBall) throughout, localized, its pose 0.5 m and 0.1 rad off.
// So: active kept (10 + 18) / 2 cycles = 1.4 s, strategic (20 + 12) / 2 = 1.6 s, support 3.0 s;
// 2 changes each into or out of active and strategic; strategic not unique 2 cycles × 0.1 s / 2
// changes = 0.1 s, active 0; strategic GoToPos 20/32 = 62.5 %, (none) 37.5 %; localization
// error 30 × 0.5 m / 110 localized records, heading 30 × 0.1 rad / 110.
inline nlohmann::json opponent_players(int i) {
  auto p1 = player(1, 4.0, 0.0, "goalkeeper", "Goalie");
  p1["truth"][2] = p1["pose"][2] = 3.14159;
  const bool two_active = i < 10;
  auto p2 =
      player(2, 2.0, 0.5, two_active ? "active" : "strategic", two_active ? "GoToBall" : "GoToPos");
  const bool three_strategic = i < 12;
  auto p3 = player(3, 1.0, -0.5, three_strategic ? "strategic" : "active",
                   three_strategic ? "" : "GoToBall");
  if (i < 10) {
    p3["localized"] = false;
    p3["pose"] = {-2.0, 3.5, 0.0};  // 5 m off: it knows it is lost
  }
  auto p4 = player(4, 0.5, 1.5, "support", "ObserveBall");
  p4["pose"] = {0.8, 1.9, 0.1};
  return {p1, p2, p3, p4};
}

inline nlohmann::json cycle(int i, int second_half_from = 1000, bool with_opponent = false) {
  const double t = 0.1 * i;
  const bool scored = i >= 15;
  nlohmann::json events = nlohmann::json::array();
  if (i == 15) {
    events.push_back(
        {{"t", 1.5}, {"kind", "goal"}, {"text", "goal for CS Freiburg (1:0)"}, {"team", "own"}});
  }
  const char* module2 = i < 15 ? "GoToBall" : i < 20 ? "DribbleBall" : "ObserveBall";
  nlohmann::json record{{"cycle", i},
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
  if (with_opponent) record["opponent_players"] = opponent_players(i);
  return record;
}

/// Writes the header and `cycles` cycle lines (no summary) to `file`.
inline void write(const std::filesystem::path& file, int cycles = 30, int second_half_from = 1000,
                  bool with_opponent = false) {
  std::ofstream out(file, std::ios::trunc);
  nlohmann::json h = header();
  if (with_opponent) h["opponent"] = "freiburg";
  out << h.dump() << '\n';
  for (int i = 0; i < cycles; ++i) out << cycle(i, second_half_from, with_opponent).dump() << '\n';
}

}  // namespace synthetic_log
