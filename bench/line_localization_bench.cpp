// Self-localization by line matching (paper III-A), per 100 ms cycle: line extraction from a
// simulated 361-beam scan of the 2001 field with seven other robots in view, matching with the
// wall model from a prediction 5 cm / 1° off, and one whole LaserLocalizer::update (extraction +
// matching + Kalman prediction and update). Anything well under a millisecond leaves the cycle
// free.
#include <benchmark/benchmark.h>

#include <chrono>
#include <csf/perception/laser_localizer.hpp>
#include <csf/sim/field_outline.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>
#include <vector>

namespace {

using csf::model::Pose2D;

struct Scene {
  Pose2D pose{-1.5, -0.4, 0.2};
  std::vector<csf::perception::ModelLine> model;
  csf::model::LaserScan scan;
  csf::model::Odometry odometry;
};

// The observer and seven robots in front of it and along the walls; one noisy scan.
const Scene& scene() {
  static const Scene s = [] {
    Scene out;
    csf::sim::WorldConfig wc;
    wc.ball_position = {-4.0, -2.2};
    const std::vector<Pose2D> poses{out.pose,         {0.0, 0.5, 1.0},  {0.5, -1.2, 0.0},
                                    {1.5, 0.2, 2.0},  {2.5, 2.15, 0.0}, {3.0, -2.15, 3.1},
                                    {4.1, 0.3, 1.57}, {-0.5, 1.6, -0.5}};
    for (const auto& p : poses) {
      csf::sim::RobotConfig rc;
      rc.pose = p;
      wc.robots.push_back(rc);
    }
    csf::sim::World world(wc);
    csf::sim::SensorSuite suite(world, {}, 42);
    out.scan = suite.laser(0, csf::TimePoint{});
    out.odometry = suite.odometry(0, csf::TimePoint{});
    for (const auto& f : csf::sim::visible_wall_faces(wc.field)) out.model.push_back({f.a, f.b});
    return out;
  }();
  return s;
}

void BM_LineExtraction(benchmark::State& state) {
  const csf::perception::LineExtractor extractor;
  std::size_t lines = 0;
  for (auto _ : state) {
    const auto out = extractor.extract(scene().scan);
    lines = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["lines"] = static_cast<double>(lines);
}
BENCHMARK(BM_LineExtraction)->Unit(benchmark::kMicrosecond);

void BM_LineMatching(benchmark::State& state) {
  const auto lines = csf::perception::LineExtractor().extract(scene().scan);
  const csf::perception::LineMatcher matcher(scene().model);
  const Pose2D p = scene().pose;
  const Pose2D predicted{p.x + 0.05, p.y - 0.03, p.theta + 0.017};
  int iterations = 0;
  for (auto _ : state) {
    const auto m = matcher.match(lines, predicted);
    iterations = m.iterations;
    benchmark::DoNotOptimize(m.pose);
  }
  state.counters["gauss_newton_rounds"] = iterations;
}
BENCHMARK(BM_LineMatching)->Unit(benchmark::kMicrosecond);

// One cycle: the robot stands still (odometry reports the same pose 100 ms later), so every
// iteration does the full prediction, extraction, matching and gated update.
void BM_LocalizationUpdate(benchmark::State& state) {
  csf::perception::LaserLocalizer localizer(scene().model, scene().pose);
  csf::model::Odometry odometry = scene().odometry;
  csf::model::LaserScan scan = scene().scan;
  for (auto _ : state) {
    odometry.stamp += std::chrono::milliseconds(100);
    scan.stamp = odometry.stamp;
    benchmark::DoNotOptimize(localizer.update(odometry, scan));
  }
}
BENCHMARK(BM_LocalizationUpdate)->Unit(benchmark::kMicrosecond);

}  // namespace
