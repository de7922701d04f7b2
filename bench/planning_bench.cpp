// One path-planning query in a crowded scene: the 2001 field with seven robots, six of them a
// wall across the field, so the straight segment is blocked and the sampling planner must find
// the gap (docs/planning.md). Each repetition is one query (Iterations(1)), so the aggregates
// are per-query statistics: median and p95 of the query time, and the success rate within the
// default 5 ms budget. One benchmark per planner kind, plus the free straight segment and the
// enclosed target (failure: the whole budget, then the flood fill).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <csf/planning/planner.hpp>
#include <csf/sim/field.hpp>

namespace {

using csf::planning::PathPlanner;
using csf::planning::PlannerConfig;
using csf::planning::PlannerKind;
using csf::planning::Scene;

Scene field_scene() {
  const csf::sim::Field field = csf::sim::Field::rules_2001();
  Scene scene;
  const csf::sim::Rect r = field.outer_bounds();
  scene.bounds = {{r.x_min, r.y_min}, {r.x_max, r.y_max}};
  for (const csf::sim::Rect& w : field.wall_blocks())
    scene.walls.push_back({{w.x_min, w.y_min}, {w.x_max, w.y_max}});
  return scene;
}

Scene crowded() {
  Scene scene = field_scene();
  for (double y = -2.2; y < 1.0; y += 0.6) scene.obstacles.push_back({{0.0, y}, 0.31});
  scene.obstacles.push_back({{-3.0, -1.5}, 0.31});
  return scene;
}

Scene enclosed_target() {
  Scene scene = field_scene();
  for (int k = 0; k < 7; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 7.0;
    scene.obstacles.push_back({{2.0 + 0.8 * std::cos(a), 0.8 * std::sin(a)}, 0.31});
  }
  return scene;
}

double p95(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  std::vector<double> s = v;
  std::sort(s.begin(), s.end());
  return s[static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(s.size()))) - 1];
}

void query(benchmark::State& state, const Scene& scene, PlannerKind kind) {
  PlannerConfig config;
  config.planner = kind;
  PathPlanner planner(config);
  double found = 0.0;
  for (auto _ : state) {
    const auto result = planner.plan(scene, {-2.0, 0.0}, {2.0, 0.0});
    benchmark::DoNotOptimize(result);
    found += result ? 1.0 : 0.0;
  }
  state.counters["success"] = benchmark::Counter(found, benchmark::Counter::kAvgIterations);
}

void BM_PlanCrowded(benchmark::State& state, PlannerKind kind) {
  query(state, crowded(), kind);
}

void BM_PlanStraight(benchmark::State& state) {
  query(state, field_scene(), PlannerKind::rrt_connect);
}

void BM_PlanEnclosed(benchmark::State& state) {
  query(state, enclosed_target(), PlannerKind::rrt_connect);
}

void per_query(benchmark::internal::Benchmark* b, int repetitions) {
  b->Iterations(1)
      ->Repetitions(repetitions)
      ->ComputeStatistics("p95", p95)
      ->ReportAggregatesOnly(true)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
}

}  // namespace

BENCHMARK_CAPTURE(BM_PlanCrowded, rrt_connect, PlannerKind::rrt_connect)
    ->Apply([](benchmark::internal::Benchmark* b) { per_query(b, 200); });
BENCHMARK_CAPTURE(BM_PlanCrowded, prm, PlannerKind::prm)
    ->Apply([](benchmark::internal::Benchmark* b) { per_query(b, 200); });
BENCHMARK_CAPTURE(BM_PlanCrowded, rrt_star, PlannerKind::rrt_star)
    ->Apply([](benchmark::internal::Benchmark* b) { per_query(b, 200); });
BENCHMARK(BM_PlanStraight)->Apply([](benchmark::internal::Benchmark* b) { per_query(b, 200); });
BENCHMARK(BM_PlanEnclosed)->Apply([](benchmark::internal::Benchmark* b) { per_query(b, 50); });
