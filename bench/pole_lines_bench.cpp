// The cost of one PoleLineExtractor::extract (paper III-A, 2002 field): clustering a 361-beam
// scan, pole centres, virtual lines, merging into candidate lines and the covering filter, on
// simulated scans of the 2002 field. It runs once per scan (the LMS200 gives ~5–10 per second
// at 0.5°), before the line matcher, so anything well under a millisecond leaves the cycle free.
// Arg 0: from the centre facing the +x end line (~30 poles in view, 3 candidates); arg 1: from
// before the own goal facing a side line along the field, with three robots in the way.
#include <benchmark/benchmark.h>

#include <chrono>
#include <csf/perception/pole_lines.hpp>
#include <csf/sim/field.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>
#include <vector>

namespace {

csf::model::LaserScan scene_scan(int scene) {
  csf::sim::WorldConfig config;
  config.field = csf::sim::Field::rules_2002();
  config.ball_position = {-5.2, -3.2};  // outside the lines, out of the way
  std::vector<csf::model::Pose2D> poses;
  if (scene == 0) {
    poses = {{0.0, 0.0, 0.0}};
  } else {
    poses = {{-3.8, 0.5, 0.9}, {-2.0, 1.6, 0.0}, {-0.5, 2.0, 1.0}, {1.5, 1.2, -0.5}};
  }
  for (const auto& p : poses) {
    csf::sim::RobotConfig rc;
    rc.pose = p;
    config.robots.push_back(rc);
  }
  csf::sim::World world(config);
  csf::sim::SensorSuite suite(world, {}, 17);
  return suite.laser(0, csf::TimePoint(std::chrono::milliseconds(100)));
}

void BM_PoleLineExtraction(benchmark::State& state) {
  const auto scan = scene_scan(static_cast<int>(state.range(0)));
  const csf::perception::PoleLineExtractor extractor;
  csf::perception::PoleLines lines;
  for (auto _ : state) {
    lines = extractor.extract(scan);
    benchmark::DoNotOptimize(lines);
  }
  state.counters["poles"] = static_cast<double>(lines.clusters.size());
  state.counters["virtual_lines"] = static_cast<double>(lines.virtual_lines.size());
  state.counters["matched"] = static_cast<double>(lines.matched.size());
}
BENCHMARK(BM_PoleLineExtraction)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
