#pragma once
// The parameters of LocalWorldModel and ObservationReporter: declarations (defaults taken from
// the perception configs, so the library stays the one source of the figures; sources in
// docs/plugins_perception.md) and reading them into the filters' configs, validated.
#include <cstdint>

#include <csf/component.hpp>
#include <csf/perception/ball_observation.hpp>

#include "ball_memory.hpp"
#include "global_entries.hpp"
#include "local_ball.hpp"
#include "local_players.hpp"

namespace csf::world_model {

struct LocalWorldModelSettings {
  std::uint8_t player = 0;     // own shirt number, 0: unknown
  double identity_gate = 0.5;  // m
  double self_gate = 0.3;      // m
  double own_sigma_speed = 0.05;
  double own_sigma_turn_rate = 0.1;
  double memory_after = 1.0;  // s without a sighting: the ball memory takes over
  LocalBallConfig ball;
  LocalPlayersConfig players;
  GlobalEntriesConfig global;
  BallMemoryConfig memory;
};

/// observation_sigma_range, ..._bearing, ..._theta, ..._speed, ..._turn_rate,
/// observation_min_range.
void declare_ball_observation_parameters(ComponentSpec& spec);
/// Throws csf::Error(parameter_range) naming the parameter if validate() refuses.
perception::BallObservationConfig read_ball_observation_parameters(const std::string& component,
                                                                   const Parameters& p);

void declare_local_world_model_parameters(ComponentSpec& spec);
LocalWorldModelSettings read_local_world_model_parameters(const Parameters& p);

}  // namespace csf::world_model
