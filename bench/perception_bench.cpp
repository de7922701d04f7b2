// The global ball filter's cost: Markov grid prediction + update on the 2001 field (9 × 5 m plus
// 0.5 m margin) at 5 cm and 10 cm cells, one GlobalBallFilter::integrate, and one Kalman
// prediction + fusion. The global integration runs one integrate per ball sighting: with four
// robots at 10 Hz that is 40 per second, so anything under ~1 ms leaves the cycle free.
#include <benchmark/benchmark.h>

#include <cmath>
#include <csf/perception/ball_fusion.hpp>
#include <csf/perception/player_tracker.hpp>
#include <numbers>
#include <random>
#include <vector>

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

// One global-integration cycle of the player tracker: 8 robots each report their own pose and
// the 7 others (56 sightings, 8 assignments of 7 sightings to 7 candidate tracks), 100 ms after
// the previous cycle. The reports are precomputed (noise included) for one 10 s period of the
// robots' circles, so the loop measures the tracker only.
namespace {

std::vector<std::vector<csf::perception::RobotReport>> player_cycles() {
  using csf::perception::PlayerObservation;
  const csf::perception::PlayerObservationConfig obs;
  std::mt19937_64 engine(7);
  std::normal_distribution<double> gauss(0.0, 1.0);  // a benchmark needs no portable noise
  std::vector<std::vector<csf::perception::RobotReport>> cycles;
  for (int c = 0; c < 100; ++c) {  // 100 cycles of 0.1 s: one revolution, so the loop wraps
    const double psi_t = 2.0 * std::numbers::pi * c / 100.0;
    std::vector<csf::model::TrackState> truth;
    for (int i = 0; i < 8; ++i) {
      const double psi = psi_t + 0.8 * i, cx = -3.0 + 2.0 * (i % 4), cy = i < 4 ? -1.2 : 1.2;
      csf::model::TrackState x;
      x << cx + 0.7 * std::cos(psi), cy + 0.7 * std::sin(psi), psi + std::numbers::pi / 2,
          0.7 * 0.2 * std::numbers::pi, 0.2 * std::numbers::pi;
      truth.push_back(x);
    }
    std::vector<csf::perception::RobotReport> reports;
    for (int k = 0; k < 8; ++k) {
      csf::perception::RobotReport r;
      r.robot = k + 1;
      r.own_pose = PlayerObservation::own_pose(truth[static_cast<std::size_t>(k)], obs);
      for (int j = 0; j < 8; ++j) {
        if (j == k) continue;
        csf::model::TrackState m = truth[static_cast<std::size_t>(j)];
        m(0) += 0.075 * gauss(engine);
        m(1) += 0.075 * gauss(engine);
        r.seen.push_back(PlayerObservation::seen(m, obs));
      }
      reports.push_back(std::move(r));
    }
    cycles.push_back(std::move(reports));
  }
  return cycles;
}

void BM_PlayerTrackerCycle(benchmark::State& state) {
  const auto cycles = player_cycles();
  csf::perception::PlayerTracker tracker;
  long c = 0;
  for (auto _ : state) {
    const auto t = csf::TimePoint(std::chrono::milliseconds(100) * c);
    for (const auto& r : cycles[static_cast<std::size_t>(c % 100)]) {
      benchmark::DoNotOptimize(tracker.integrate(r, t));
    }
    ++c;
  }
  state.counters["tracks"] = static_cast<double>(tracker.size());
}
BENCHMARK(BM_PlayerTrackerCycle)->Unit(benchmark::kMicrosecond);

}  // namespace
