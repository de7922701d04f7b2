// One role-negotiation round for four players (goalkeeper and three field players): each
// player takes its teammates' latest announcements and decides (team-optimal assignment over
// the permutations, the take-a-role rule, hysteresis), as RoleNegotiation does every cycle.
// And the eq. 16 utility of one preferred pose with seven other robots on the field.
#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <vector>

#include <csf/strategy/negotiator.hpp>
#include <csf/strategy/utility.hpp>

namespace {

using csf::model::Role;
using namespace std::chrono_literals;

csf::strategy::Utilities u(double a, double st, double su) {
  csf::strategy::Utilities x{};
  x[static_cast<std::size_t>(Role::active)] = a;
  x[static_cast<std::size_t>(Role::strategic)] = st;
  x[static_cast<std::size_t>(Role::support)] = su;
  return x;
}

void NegotiationRoundFourPlayers(benchmark::State& state) {
  const std::array<csf::strategy::Utilities, 4> utility{u(0, 0, 0), u(0.9, 0.5, 0.4),
                                                        u(0.6, 0.8, 0.5), u(0.5, 0.6, 0.7)};
  std::array<csf::strategy::RoleNegotiator, 4> players;
  std::array<csf::model::TeamMessage, 4> last;
  csf::TimePoint now{};
  for (auto _ : state) {
    now += 100ms;
    // Every player hears the other three, then decides and announces.
    for (std::size_t i = 0; i < 4; ++i) {
      for (std::size_t j = 0; j < 4; ++j) {
        if (i != j && last[j].role)
          players[i].receive(last[j], static_cast<std::uint8_t>(i + 1), now);
      }
    }
    for (std::size_t i = 0; i < 4; ++i) {
      const auto id = static_cast<csf::model::PlayerId>(i + 1);
      const auto r = players[i].round(id, i == 0, utility[i], now);
      benchmark::DoNotOptimize(r);
      csf::model::RoleState s;
      s.role = players[i].role();
      s.utility = utility[i];
      last[i].header.sender = id;
      last[i].header.sent = now;
      last[i].role = players[i].announcement(s);
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(NegotiationRoundFourPlayers);

void Eq16UtilityOfOnePose(benchmark::State& state) {
  const std::vector<Eigen::Vector2d> objects{{-4.2, 0}, {-1.5, -1}, {0.5, 1.2}, {2, 0},
                                             {1, -1.5}, {3, 1},     {-2, 2}};
  const csf::strategy::UtilityConfig config;
  for (auto _ : state) {
    const auto t = csf::strategy::utility_terms({-1, 0.5, 0.2}, {2.5, -0.4, 0.0}, objects, 0.1);
    benchmark::DoNotOptimize(csf::strategy::role_utility(Role::active, t, config));
  }
}
BENCHMARK(Eq16UtilityOfOnePose);

}  // namespace
