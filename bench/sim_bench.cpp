// Simulator throughput: simulated seconds per wall second, one core, no player software. Eight
// robots (4 against 4, the opponents omnidirectional) drive scripted commands through a kick-off
// on the 2001 field while the ball is pushed, held and kicked: physics alone, and physics with
// every robot's sensors (laser scan, ball percept, odometry) read every control cycle. The
// counter sim_s_per_wall_s is the number to watch; issue 4 asks for ≥ 1000.
#include <benchmark/benchmark.h>

#include <optional>

#include <chrono>
#include <cmath>
#include <numbers>

#include <csf/sim/scenario.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

namespace {

csf::sim::WorldConfig kick_off(csf::sim::Boundary boundary) {
  csf::sim::WorldConfig config;
  config.field.boundary = boundary;
  config.ball_velocity = {0.8, 0.3};
  for (int i = 0; i < 8; ++i) {
    const bool own = i < 4;
    csf::sim::RobotConfig rc;
    rc.team = own ? csf::sim::Team::own : csf::sim::Team::opponent;
    rc.drive = own ? csf::sim::Drive::differential : csf::sim::Drive::omnidirectional;
    rc.pose = {(own ? -1.0 : 1.0) * (1.2 + 0.8 * (i % 4)), -1.5 + (i % 4),
               own ? 0.0 : std::numbers::pi};
    config.robots.push_back(rc);
  }
  return config;
}

// Busy, varied, deterministic commands: turning, driving, flippers, the odd kick.
csf::model::MotionCommand scripted(int robot, int cycle) {
  csf::model::MotionCommand c;
  c.v = std::sin(0.05 * cycle + robot);
  c.vy = 0.5 * std::cos(0.07 * cycle + 2 * robot);
  c.omega = 2.0 * std::cos(0.03 * cycle + 3 * robot);
  c.flippers =
      ((cycle / 25 + robot) % 2 == 0) ? csf::model::Flippers::closed : csf::model::Flippers::open;
  c.kick = cycle % 37 == robot ? csf::model::Kick::strong : csf::model::Kick::none;
  return c;
}

// Physics, and with `with_sensors` the sensor models too: every cycle each robot gets its
// command, then (with sensors) odometry, a laser scan (361 beams) and a ball percept are read for
// each of the 8 robots, with the default noise.
void run(benchmark::State& state, csf::sim::Boundary boundary, bool with_sensors) {
  csf::sim::World world(kick_off(boundary));
  std::optional<csf::sim::SensorSuite> sensors;
  if (with_sensors) sensors.emplace(world, csf::sim::SensorConfig{}, 2002);
  int cycle = 0;
  double sink = 0.0;
  for (auto _ : state) {
    for (int r = 0; r < world.robot_count(); ++r) world.set_command(r, scripted(r, cycle));
    world.step_cycle();
    ++cycle;
    if (!sensors) continue;
    for (int r = 0; r < world.robot_count(); ++r) {
      const auto readings = csf::sim::read_sensors(*sensors, r, world.time());
      sink += readings.laser.ranges[180] + readings.ball.range + readings.odometry.pose.x;
    }
  }
  benchmark::DoNotOptimize(world.ball());
  benchmark::DoNotOptimize(sink);
  const double simulated = cycle * world.config().control_period_s;
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

// One laser scan of one robot among the 8 of the kick-off (no physics): the ray caster's cost.
void laser_scan(benchmark::State& state, csf::sim::Boundary boundary) {
  csf::sim::World world(kick_off(boundary));
  csf::sim::SensorSuite sensors(world, csf::sim::SensorConfig{}, 2002);
  int robot = 0;
  double sink = 0.0;
  for (auto _ : state) {
    sink += sensors.laser(robot, csf::TimePoint{}).ranges[180];
    robot = (robot + 1) % world.robot_count();
  }
  benchmark::DoNotOptimize(sink);
}

void BM_Sim8Robots_Walls2001(benchmark::State& state) {
  run(state, csf::sim::Boundary::walls, false);
}
void BM_Sim8Robots_Poles2002(benchmark::State& state) {
  run(state, csf::sim::Boundary::poles, false);
}
void BM_LaserScan_Walls2001(benchmark::State& state) {
  laser_scan(state, csf::sim::Boundary::walls);
}
void BM_LaserScan_Poles2002(benchmark::State& state) {
  laser_scan(state, csf::sim::Boundary::poles);
}
void BM_Sim8RobotsSensors_Walls2001(benchmark::State& state) {
  run(state, csf::sim::Boundary::walls, true);
}
void BM_Sim8RobotsSensors_Poles2002(benchmark::State& state) {
  run(state, csf::sim::Boundary::poles, true);
}

}  // namespace

// One iteration is one 100 ms control cycle (10 physics steps).
BENCHMARK(BM_Sim8Robots_Walls2001)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_Sim8Robots_Poles2002)->UseRealTime()->MinTime(2.0);
// The same with all sensors of all 8 robots read every cycle.
BENCHMARK(BM_Sim8RobotsSensors_Walls2001)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_Sim8RobotsSensors_Poles2002)->UseRealTime()->MinTime(2.0);
// One iteration is one scan of 361 beams.
BENCHMARK(BM_LaserScan_Walls2001);
BENCHMARK(BM_LaserScan_Poles2002);
