// Playing a scenario: scripted commands per cycle, the ground truth and sensor readings as JSON
// lines (formatted in json_lines.cpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <ostream>

#include "csf/sim/scenario.hpp"

namespace csf::sim {
namespace {

// The waypoint controller. Gains are a compromise: fast enough to reach a point metres away in a
// few seconds, slow enough near the target that the drive's acceleration limit (1.5 m/s² by
// default) can still stop the robot without overshooting (k_v · v_max ≤ a_max).
constexpr double kGainDistance = 1.5;  // 1/s: commanded speed per metre to go
constexpr double kGainHeading = 3.0;   // 1/s: commanded turn rate per radian off the target
constexpr double kArrived = 0.03;      // m: closer than this the robot stops
// Differential robots turn on the spot while the target is more than this far off the heading,
// rather than drive a wide arc through other robots.
constexpr double kTurnFirst = std::numbers::pi / 3;

// A time is "in" a cycle [t, t + period) with a little slack, so that a script time written as
// 1.2 s hits the cycle starting at 12 × 0.1 s although 0.1 is not exact in binary.
constexpr double kTimeSlack = 1e-9;

double wrap(double angle) {
  return std::remainder(angle, 2 * std::numbers::pi);
}

template <class Row>
const Row* active(const std::vector<Row>& rows, double t) {
  const Row* found = nullptr;
  for (const Row& r : rows) {
    if (r.t_s <= t + kTimeSlack) found = &r;
  }
  return found;
}

}  // namespace

ScenarioRunner::ScenarioRunner(const Scenario& scenario, std::uint64_t seed)
    : scenario_(scenario), world_(scenario.world), seed_(seed) {
  if (!scenario_.referee) return;
  referee_.emplace(world_, scenario_.referee->config);
  switch (scenario_.referee->start) {
    case RefereeSetup::Start::in_place:
      referee_->start_in_place(Team::own);
      break;
    case RefereeSetup::Start::kick_off_own:
      referee_->kick_off(Team::own);
      break;
    case RefereeSetup::Start::kick_off_opponent:
      referee_->kick_off(Team::opponent);
      break;
  }
}

std::vector<RefereeEvent> ScenarioRunner::take_new_events() {
  return referee_ ? referee_->take_new_events() : std::vector<RefereeEvent>{};
}

csf::model::MotionCommand ScenarioRunner::command_for(int robot) const {
  csf::model::MotionCommand command;
  const RobotScript& script = scenario_.scripts[static_cast<std::size_t>(robot)];
  const double t = world_.time();
  if (const VelocityStep* v = active(script.velocities, t)) {
    command.v = v->v;
    command.omega = v->omega;
  } else if (const Waypoint* w = active(script.waypoints, t)) {
    const RobotState state = world_.robot(robot);
    const DriveLimits& limits = world_.robot_config(robot).limits;
    const double dx = w->x - state.pose.x, dy = w->y - state.pose.y;
    const double distance = std::hypot(dx, dy);
    if (distance > kArrived) {
      const double speed = std::min(kGainDistance * distance, limits.max_speed);
      const double bearing = wrap(std::atan2(dy, dx) - state.pose.theta);
      if (script.kind == RobotKind::omni) {
        // Straight at the target in the robot frame; the heading stays.
        command.v = speed * std::cos(bearing);
        command.vy = speed * std::sin(bearing);
      } else {
        command.omega = std::clamp(kGainHeading * bearing, -limits.max_omega, limits.max_omega);
        if (std::abs(bearing) < kTurnFirst) command.v = speed * std::cos(bearing);
      }
    }
  }
  const double period = world_.config().control_period_s;
  for (const double k : script.kick_at) {
    if (k >= t - kTimeSlack && k < t + period - kTimeSlack) command.kick = script.kick;
  }
  return command;
}

void ScenarioRunner::step() {
  for (int i = 0; i < world_.robot_count(); ++i) world_.set_command(i, command_for(i));
  world_.step_cycle();
  if (referee_) referee_->observe();
}

SensorReadings read_sensors(SensorSuite& suite, int robot, double t) {
  const TimePoint now{Duration{std::llround(t * 1e9)}};
  SensorReadings r;
  r.odometry = suite.odometry(robot, now);
  r.laser = suite.laser(robot, now);
  r.ball = suite.ball(robot, now);
  r.goals = suite.goals(robot, now);
  return r;
}

Snapshot snapshot(const World& world) {
  Snapshot s;
  s.t = world.time();
  s.ball = world.ball();
  for (int i = 0; i < world.robot_count(); ++i) s.robots.push_back(world.robot(i).pose);
  return s;
}

RunResult run_scenario(const Scenario& scenario, const RunOptions& options, std::ostream& truth) {
  ScenarioRunner runner(scenario, options.seed);
  std::optional<SensorSuite> sensors;
  if (options.sensor_lines != nullptr)
    sensors.emplace(runner.world(), scenario.sensors, options.seed);
  const double duration = options.seconds.value_or(scenario.duration_s);
  const double period = scenario.world.control_period_s;
  // Whole cycles, counted rather than compared against an accumulated time.
  const auto cycles = static_cast<std::int64_t>(std::llround(duration / period));
  const std::int64_t progress_every = std::max<std::int64_t>(1, std::llround(10.0 / period));
  RunResult result;
  std::vector<Snapshot>& states = result.states;
  states.reserve(static_cast<std::size_t>(cycles + 1));
  const auto collect_events = [&] {
    for (auto& e : runner.take_new_events()) {
      if (options.events) options.events(e);
      result.events.push_back(std::move(e));
    }
  };
  collect_events();  // the kick-off
  if (options.started) options.started(runner.world());
  truth << truth_line(runner.world()) << '\n';
  states.push_back(snapshot(runner.world()));
  for (std::int64_t c = 1; c <= cycles; ++c) {
    runner.step();
    collect_events();
    truth << truth_line(runner.world()) << '\n';
    if (sensors) {
      for (int r = 0; r < runner.world().robot_count(); ++r) {
        *options.sensor_lines << sensor_line(runner.time(), runner.world().robot_config(r).name,
                                             read_sensors(*sensors, r, runner.time()))
                              << '\n';
      }
    }
    states.push_back(snapshot(runner.world()));
    if (options.progress && c % progress_every == 0) options.progress(runner.time(), duration);
  }
  if (options.finished) options.finished(runner.world());
  if (const Referee* referee = runner.referee()) result.score = referee->score();
  return result;
}

}  // namespace csf::sim
