// The geometry queries the potential fields and the shooting skill ask many times per cycle
// (paper IV-A, IV-D): free angular intervals of the opponent goal with the 7 other robots on the
// field, and a line of sight from a player to a target past 7 robots and the 2001 field's walls.
// A preferred-pose field of 0.1 m cells over the 9 m × 5 m field asks ~4500 of these per cycle.
#include <benchmark/benchmark.h>

#include <vector>

#include <csf/fields/geometry_goal.hpp>
#include <csf/fields/geometry_rebound.hpp>
#include <csf/fields/geometry_sight.hpp>

namespace {

using csf::fields::Disc;
using csf::fields::Segment;
using V = Eigen::Vector2d;

// Seven robots of a mid-field attack, radius 0.25 m, two of them shadowing the goal.
const std::vector<Disc> kRobots{{V(3.8, 0.2), 0.25},  {V(3.0, -0.6), 0.25}, {V(2.0, 1.2), 0.25},
                                {V(1.0, -1.5), 0.25}, {V(0.5, 0.4), 0.25},  {V(-1.5, 0.0), 0.25},
                                {V(2.6, 0.9), 0.25}};
const csf::fields::GoalMouth kGoal{V(4.5, -1), V(4.5, 1)};
// Inner faces of the walls of the 2001 field: side walls, the end walls beside the goals, the
// goals' side and back walls.
const std::vector<Segment> kWalls{
    {V(-4.5, 2.5), V(4.5, 2.5)}, {V(4.5, -2.5), V(-4.5, -2.5)}, {V(4.5, 1), V(4.5, 2.5)},
    {V(4.5, -2.5), V(4.5, -1)},  {V(-4.5, 2.5), V(-4.5, 1)},    {V(-4.5, -1), V(-4.5, -2.5)},
    {V(4.5, 1), V(5.0, 1)},      {V(5.0, -1), V(4.5, -1)},      {V(5.0, 1), V(5.0, -1)},
    {V(-4.5, -1), V(-5.0, -1)},  {V(-5.0, 1), V(-4.5, 1)},      {V(-5.0, -1), V(-5.0, 1)}};

void BM_FreeGoalIntervals7Robots(benchmark::State& state) {
  const V ball(1.8, -0.3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(csf::fields::free_goal_intervals(ball, kGoal, kRobots, 0.11));
  }
}
BENCHMARK(BM_FreeGoalIntervals7Robots);

void BM_LineOfSight7RobotsAndWalls(benchmark::State& state) {
  const V player(-2.0, -1.0), target(4.0, 1.5);
  for (auto _ : state) {
    benchmark::DoNotOptimize(csf::fields::line_of_sight(player, target, kRobots, kWalls, 0.11));
  }
}
BENCHMARK(BM_LineOfSight7RobotsAndWalls);

void BM_ObjectsBetween7Robots(benchmark::State& state) {
  std::vector<V> centres;
  for (const Disc& d : kRobots) centres.push_back(d.centre);
  const V player(-2.0, -1.0), target(4.0, 1.5);
  for (auto _ : state) {
    benchmark::DoNotOptimize(csf::fields::objects_between(player, target, centres));
  }
}
BENCHMARK(BM_ObjectsBetween7Robots);

void BM_ReboundsOffAllWalls(benchmark::State& state) {
  const V ball(1.0, 1.8), target(4.5, 0.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(csf::fields::rebounds(ball, target, kWalls, 0.8));
  }
}
BENCHMARK(BM_ReboundsOffAllWalls);

}  // namespace
