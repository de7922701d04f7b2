#include "csf/sim/channel.hpp"

#include <fmt/format.h>

#include <cmath>

#include <csf/error.hpp>

namespace csf::sim {

Address address_of(const Scenario& scenario, int robot) {
  const auto& robots = scenario.world.robots;
  if (robot < 0 || static_cast<std::size_t>(robot) >= robots.size())
    throw Error(ErrorCode::config_invalid,
                fmt::format("robot {} is not in the scenario ({} robots)", robot, robots.size()));
  const Team team = robots[static_cast<std::size_t>(robot)].team;
  int number = 0;
  for (int i = 0; i <= robot; ++i) number += robots[static_cast<std::size_t>(i)].team == team;
  return {static_cast<model::TeamId>(team == Team::own ? 0 : 1),
          static_cast<model::PlayerId>(number)};
}

LinkModel link_model(double latency_ms, double jitter_ms, double loss) {
  const auto ms = [](double v) { return Duration{std::llround(v * 1e6)}; };
  return {ms(latency_ms), ms(jitter_ms), loss};
}

std::unique_ptr<InProcessBus> make_team_channel(const Scenario& scenario, std::uint64_t seed) {
  const Channel& c = scenario.channel;
  auto bus = std::make_unique<InProcessBus>(seed, link_model(c.latency_ms, c.jitter_ms, c.loss));
  for (const ChannelLink& l : c.links) {
    bus->set_link(address_of(scenario, l.from), address_of(scenario, l.to),
                  link_model(l.latency_ms, l.jitter_ms, l.loss));
  }
  return bus;
}

}  // namespace csf::sim
