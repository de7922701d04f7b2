#pragma once
// What the referee has decided, as the team is told it: whether the ball is in play and who
// kicked off last, with the time of the whistle. Real teams of the paper's time were started by
// hand at a kick-off; from 2002 on, the league's referee box sent these decisions to the teams'
// computers over the network. csf's simulated matches write it from the referee's events
// (csf::sim::TeamHost::set_game_state); a player without a referee keeps the default, which
// says nothing (phase unknown).
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "csf/representation.hpp"
#include "csf/time.hpp"

namespace csf::model {

struct GameState {
  enum class Phase : std::uint8_t {
    unknown,  // no referee information
    stopped,  // before a kick-off: after a goal, at half time, at full time
    playing,  // from a kick-off whistle on
  };
  Phase phase = Phase::unknown;
  std::optional<TimePoint> kick_off;  // the whistle of the last kick-off, if there was one
  bool own_kick_off = false;          // the last kick-off was this team's

  bool operator==(const GameState&) const = default;
};

constexpr std::string_view to_string(GameState::Phase phase) {
  constexpr std::array<std::string_view, 3> names{"unknown", "stopped", "playing"};
  return names[static_cast<std::size_t>(phase)];
}

}  // namespace csf::model

CSF_REPRESENTATION(csf::model::GameState, "csf.model.GameState");
