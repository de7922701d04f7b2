#pragma once
// The team-message channel of a scenario: the kernel's InProcessBus (seeded latency, jitter and
// loss per directed link, csf/transport.hpp) configured from the scenario's [channel] table, and
// the addresses of the scenario's robots on it.
//
//   auto bus = csf::sim::make_team_channel(scenario, seed);
//   csf::TeamEndpoint endpoint(*bus, csf::sim::address_of(scenario, robot));
#include <cstdint>
#include <memory>

#include <csf/transport.hpp>

#include "csf/sim/scenario.hpp"

namespace csf::sim {

/// A robot's address: its team (0 own, 1 opponent) and its number in the team, counted from 1
/// in scenario order (player 0 is the team's off-field global sensor integration,
/// model::kGlobalIntegrator). Throws config_invalid on an unknown robot.
Address address_of(const Scenario& scenario, int robot);

/// The channel's figures as the kernel's link model (milliseconds to Duration).
LinkModel link_model(double latency_ms, double jitter_ms, double loss);

/// A bus with the channel's default link and every [[channel.link]] override. The seed is the
/// run's seed: the same seed gives the same deliveries.
std::unique_ptr<InProcessBus> make_team_channel(const Scenario& scenario, std::uint64_t seed);

}  // namespace csf::sim
