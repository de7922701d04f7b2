// The global ball filter's cost: Markov grid prediction + update on the 2001 field (9 × 5 m plus
// 0.5 m margin) at 5 cm and 10 cm cells, one GlobalBallFilter::integrate, and one Kalman
// prediction + fusion. The global integration runs one integrate per ball sighting: with four
// robots at 10 Hz that is 40 per second, so anything under ~1 ms leaves the cycle free.
#include <benchmark/benchmark.h>

#include <csf/perception/ball_fusion.hpp>

namespace {

using csf::perception::BallObservation;

BallObservation sighting(int i) {
  // Cycle over a few positions so the grid keeps moving.
  const double x = 2.0 + 0.05 * (i % 20), y = 0.5 - 0.03 * (i % 10);
  return BallObservation::from_global(csf::model::Pose2D{0.5, -1.0, 0.3}, {x, y});
}

void BM_MarkovGridPredictUpdate(benchmark::State& state) {
  csf::perception::MarkovGridConfig config;
  config.cell_size = static_cast<double>(state.range(0)) / 100.0;
  csf::perception::MarkovGrid grid(csf::perception::GridArea::field(9.0, 5.0, 0.5), config);
  int i = 0;
  for (auto _ : state) {
    grid.predict(0.033);  // one sighting period at 30 Hz: σ = 18 cm
    const auto o = sighting(i++);
    benchmark::DoNotOptimize(grid.update(o.position(), o.position_covariance()));
  }
  state.counters["cells"] = static_cast<double>(grid.probabilities().size());
}
BENCHMARK(BM_MarkovGridPredictUpdate)->Arg(5)->Arg(10)->Unit(benchmark::kMicrosecond);

void BM_GlobalBallFilterIntegrate(benchmark::State& state) {
  csf::perception::GlobalBallFilter filter;
  int i = 0;
  for (auto _ : state) {
    const auto t = csf::TimePoint(std::chrono::milliseconds(33) * i);
    benchmark::DoNotOptimize(filter.integrate(sighting(i), t, i % 3));
    ++i;
  }
}
BENCHMARK(BM_GlobalBallFilterIntegrate)->Unit(benchmark::kMicrosecond);

void BM_KalmanPredictFuse(benchmark::State& state) {
  csf::perception::BallKalman kalman;
  const auto first = sighting(0);
  kalman.initiate(first.mean, first.covariance);
  int i = 1;
  for (auto _ : state) {
    kalman.predict(0.033);
    const auto o = sighting(i++);
    kalman.fuse(o.mean, o.covariance);
    benchmark::DoNotOptimize(kalman.state());
  }
}
BENCHMARK(BM_KalmanPredictFuse);

}  // namespace
