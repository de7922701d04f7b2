// One player cycle (csf::Player::run_cycle) of 50 trivial components, and building that player.
#include <benchmark/benchmark.h>

#include <chrono>
#include <stdexcept>
#include <string>

#include <csf/player.hpp>

#include "stages.hpp"

namespace {

// The components listed last first, so the scheduler (not the list) decides the order.
csf::PlayerSetup reversed_setup(const std::string& prefix) {
  csf::PlayerSetup setup;
  setup.name = "bench_" + prefix;
  for (int n = bench::kStages - 1; n >= 0; --n) {
    std::string type = prefix + (n < 10 ? "0" : "") + std::to_string(n);
    setup.components.push_back({std::move(type), {}});
  }
  return setup;
}

void run_cycles(benchmark::State& state, const std::string& prefix) {
  csf::ComponentRegistry registry;
  bench::register_bench_components(registry);
  csf::Player player(registry, reversed_setup(prefix));

  constexpr csf::Duration period = std::chrono::milliseconds(10);
  csf::TimePoint t{};
  for (auto _ : state) {
    csf::CycleReport report = player.run_cycle(t, period);
    benchmark::DoNotOptimize(report);
    t += period;
  }
  state.SetItemsProcessed(state.iterations() * bench::kStages);

  // Every component ran every cycle, without failure.
  const csf::CycleReport last = player.run_cycle(t, period);
  if (!last.ok()) state.SkipWithError(last.failures.front().message.c_str());
  if (prefix == "Stage" && player.blackboard().get<bench::Stage<bench::kStages - 1>>().value !=
                               static_cast<long>(player.cycles_run()) + bench::kStages - 1) {
    state.SkipWithError("the chain did not run in dependency order");
  }
}

void BM_PlayerCycle_Chain50(benchmark::State& state) {
  run_cycles(state, "Stage");
}
BENCHMARK(BM_PlayerCycle_Chain50);

void BM_PlayerCycle_Flat50(benchmark::State& state) {
  run_cycles(state, "Flat");
}
BENCHMARK(BM_PlayerCycle_Flat50);

// Player construction: instantiate + configure 50 components, schedule, create the blackboard.
void BM_PlayerConstruct_Chain50(benchmark::State& state) {
  csf::ComponentRegistry registry;
  bench::register_bench_components(registry);
  const csf::PlayerSetup setup = reversed_setup("Stage");
  for (auto _ : state) {
    csf::Player player(registry, setup);
    benchmark::DoNotOptimize(&player);
  }
  state.SetItemsProcessed(state.iterations() * bench::kStages);
}
BENCHMARK(BM_PlayerConstruct_Chain50);

}  // namespace
