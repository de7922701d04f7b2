// Monte-Carlo localization's cost (paper III-A): one update (motion + measurement + resampling +
// estimate) while tracking, with the default 500 particles × 30 beams (and 1000 × 60 for
// comparison), on scans and odometry of the simulator's robot driving a circle on the 2002 field;
// one global update with the 20000 particles of a global start; building the likelihood field
// (2 cm grid) of either field. At 10 Hz the budget is 100 ms per cycle for everything.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include <csf/localization/field_maps.hpp>
#include <csf/perception/mcl.hpp>
#include <csf/sim/field.hpp>
#include <csf/sim/field_outline.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

namespace {

using csf::perception::LikelihoodField;
using csf::perception::StaticCircle;
using csf::perception::StaticSegment;

csf::sim::Field field_of(int variant) {
  return variant == 2001 ? csf::sim::Field::rules_2001() : csf::sim::Field::rules_2002();
}

// As the MonteCarloLocalization plugin builds it (reachable space and wall blocks included).
std::shared_ptr<const LikelihoodField> map_of(const csf::sim::Field& field) {
  return csf::localization::likelihood_map(field);
}

// 100 cycles of odometry and scans of a robot circling in the own half.
struct Recording {
  std::vector<csf::model::Odometry> odometry;
  std::vector<csf::model::LaserScan> scans;
};
Recording record(const csf::sim::Field& field) {
  csf::sim::WorldConfig config;
  config.field = field;
  config.ball_position = {3.0, -2.0};
  csf::sim::RobotConfig robot;
  robot.pose = {-2.0, -1.0, 0.0};
  config.robots.push_back(robot);
  csf::sim::World world(config);
  csf::sim::SensorSuite suite(world, {}, 1);
  Recording r;
  for (int i = 0; i < 100; ++i) {
    csf::model::MotionCommand c;
    c.v = 0.5;
    c.omega = 0.5;
    world.set_command(0, c);
    world.step_cycle();
    const csf::TimePoint now{std::chrono::milliseconds(100 * (i + 1))};
    r.odometry.push_back(suite.odometry(0, now));
    r.scans.push_back(suite.laser(0, now));
  }
  return r;
}

// Arguments: particles, beams. The filter starts at the true pose and tracks.
void BM_MclTrackingUpdate(benchmark::State& state) {
  const auto field = field_of(2002);
  const auto recording = record(field);
  csf::perception::MclConfig config;
  config.particles = static_cast<int>(state.range(0));
  config.global_particles = std::max(config.global_particles, config.particles);
  config.beams = static_cast<int>(state.range(1));
  csf::perception::MonteCarloLocalizer mcl(map_of(field), config, 7);
  mcl.reset_at(recording.odometry.front().pose, 0.05, 0.05);
  std::size_t i = 0;
  for (auto _ : state) {
    // Replays the recording in a loop; the jump at the wrap is one odd motion in 100.
    const std::size_t k = i++ % recording.scans.size();
    benchmark::DoNotOptimize(mcl.update(recording.odometry[k], recording.scans[k]));
  }
  state.counters["resamplings/update"] =
      static_cast<double>(mcl.resamplings()) / static_cast<double>(i);
}
BENCHMARK(BM_MclTrackingUpdate)->Args({500, 30})->Args({1000, 60})->Unit(benchmark::kMicrosecond);

// The first update after a global start: 20000 particles weighed, resampled to 500.
void BM_MclGlobalStartUpdate(benchmark::State& state) {
  const auto field = field_of(2002);
  const auto recording = record(field);
  csf::perception::MonteCarloLocalizer mcl(map_of(field), {}, 7);
  for (auto _ : state) {
    state.PauseTiming();
    mcl.reset_global();
    mcl.predict(recording.odometry[0]);
    state.ResumeTiming();
    benchmark::DoNotOptimize(mcl.update(recording.odometry[1], recording.scans[1]));
  }
}
BENCHMARK(BM_MclGlobalStartUpdate)->Unit(benchmark::kMicrosecond);

// Argument: the field variant (2001, 2002).
void BM_LikelihoodFieldBuild(benchmark::State& state) {
  const auto field = field_of(static_cast<int>(state.range(0)));
  std::size_t cells = 0;
  for (auto _ : state) {
    const auto map = map_of(field);
    cells = static_cast<std::size_t>(map->columns()) * static_cast<std::size_t>(map->rows());
    benchmark::DoNotOptimize(map.get());
  }
  state.counters["cells"] = static_cast<double>(cells);
}
BENCHMARK(BM_LikelihoodFieldBuild)->Arg(2001)->Arg(2002)->Unit(benchmark::kMillisecond);

}  // namespace
