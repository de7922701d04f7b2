// The scheduler alone: csf::build_schedule over 50 nodes, as Player's constructor calls it.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include <csf/schedule.hpp>

#include "stages.hpp"

namespace {

// The 50-stage chain, declared last stage first so every provider must be moved ahead.
std::vector<csf::ScheduleNode> reversed_chain() {
  const auto ids = bench::ids_of<bench::Stage>(std::make_integer_sequence<int, bench::kStages>{});
  std::vector<csf::ScheduleNode> nodes;
  for (int n = bench::kStages - 1; n >= 0; --n) {
    csf::ScheduleNode node{"Stage" + std::to_string(n), csf::ComponentKind::filter, {}, {}};
    if (n > 0) node.required.push_back(ids[static_cast<std::size_t>(n - 1)]);
    node.provided.push_back(ids[static_cast<std::size_t>(n)]);
    nodes.push_back(std::move(node));
  }
  return nodes;
}

// 50 independent providers of 50 different representations.
std::vector<csf::ScheduleNode> flat_layer() {
  const auto ids = bench::ids_of<bench::Flat>(std::make_integer_sequence<int, bench::kStages>{});
  std::vector<csf::ScheduleNode> nodes;
  for (int n = bench::kStages - 1; n >= 0; --n) {
    nodes.push_back({"Flat" + std::to_string(n),
                     csf::ComponentKind::filter,
                     {},
                     {ids[static_cast<std::size_t>(n)]}});
  }
  return nodes;
}

void run(benchmark::State& state, const std::vector<csf::ScheduleNode>& nodes) {
  for (auto _ : state) {
    std::vector<std::size_t> order = csf::build_schedule(nodes);
    benchmark::DoNotOptimize(order.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(nodes.size()));
}

void BM_BuildSchedule_Chain50(benchmark::State& state) {
  run(state, reversed_chain());
}
BENCHMARK(BM_BuildSchedule_Chain50);

void BM_BuildSchedule_Flat50(benchmark::State& state) {
  run(state, flat_layer());
}
BENCHMARK(BM_BuildSchedule_Flat50);

}  // namespace
