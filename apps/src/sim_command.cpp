// csf sim --scenario FILE: plays a scenario with scripted or idle robots and writes what
// happened — the ground truth, optionally the sensor readings, and pictures to look at.
#include <fmt/format.h>

#include <unistd.h>
#include <chrono>
#include <fstream>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "csf/config.hpp"
#include "csf/error.hpp"
#include "csf/sim/render.hpp"
#include "csf/sim/scenario.hpp"
#include "csf/sim/sensors.hpp"

namespace csf::app {
namespace {

// An output file, or stdout for "-". Opening fails loudly before the run starts, so that a long
// run never ends in "cannot write".
class Output {
 public:
  explicit Output(const std::filesystem::path& path) {
    if (path.empty()) return;
    if (path == "-") {
      stream_ = &std::cout;
      return;
    }
    file_.open(path, std::ios::binary | std::ios::trunc);
    if (!file_)
      throw Error(ErrorCode::io, fmt::format("{}: cannot open for writing", path.string()));
    stream_ = &file_;
  }
  std::ostream* stream() const { return stream_; }

 private:
  std::ofstream file_;
  std::ostream* stream_ = nullptr;
};

// Discards what it is given: the truth when nobody asked for it.
class NullBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return c; }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

int robot_index(const sim::Scenario& scenario, const std::string& name) {
  for (std::size_t i = 0; i < scenario.world.robots.size(); ++i) {
    if (scenario.world.robots[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

// The picked robot's laser beams (from the mount to each echo) and its ball percept, at the
// state `world` is in.
std::vector<sim::Layer> sensor_layers(const sim::World& world, const sim::Scenario& scenario,
                                      int robot, std::uint64_t seed) {
  sim::SensorSuite suite(world, scenario.sensors, seed);
  const sim::SensorReadings r = sim::read_sensors(suite, robot, world.time());
  const model::Pose2D sensor = world.robot(robot).pose * suite.mount(robot);
  sim::Layer beams;
  beams.name = "laser";
  beams.colour = {1.0, 0.1, 0.1, 0.12};  // 361 beams: faint, so that the echoes stand out
  beams.line_width_m = 0.004;
  sim::Layer echoes;
  echoes.name = "laser echoes";
  echoes.colour = {0.9, 0.0, 0.0, 0.9};
  echoes.point_radius_m = 0.035;  // ~3 px at the default scale
  for (std::size_t i = 0; i < r.laser.ranges.size(); ++i) {
    const double range = r.laser.ranges[i];
    if (range <= 0.0) continue;
    const double a =
        sensor.theta + r.laser.angle_min + static_cast<double>(i) * r.laser.angle_increment;
    const Eigen::Vector2d echo{sensor.x + range * std::cos(a), sensor.y + range * std::sin(a)};
    beams.segments.push_back({Eigen::Vector2d{sensor.x, sensor.y}, echo});
    echoes.points.push_back(echo);
  }
  std::vector<sim::Layer> layers{beams, echoes};
  if (r.ball.seen) {
    const model::Pose2D pose = world.robot(robot).pose;
    const double a = pose.theta + r.ball.heading;
    sim::Layer percept;
    percept.name = "ball percept";
    percept.colour = {1.0, 1.0, 0.0, 0.9};
    percept.point_radius_m = 0.07;
    percept.points.push_back(
        {pose.x + r.ball.range * std::cos(a), pose.y + r.ball.range * std::sin(a)});
    layers.push_back(percept);
  }
  return layers;
}

}  // namespace

int sim_command(const SimOptions& options) {
  sim::ParsedScenario parsed;
  try {
    parsed = sim::parse_scenario_file(options.scenario);
  } catch (const Error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  }
  if (!parsed.ok()) {
    for (const auto& p : parsed.problems) fmt::print(stderr, "{}\n", format_problem(p));
    fmt::print(stderr, "{}: {} problem{}; nothing was run\n", options.scenario.string(),
               parsed.problems.size(), parsed.problems.size() == 1 ? "" : "s");
    return 1;
  }
  const sim::Scenario& scenario = *parsed.scenario;
  int sensor_robot = -1;
  if (!options.render_sensors.empty()) {
    sensor_robot = robot_index(scenario, options.render_sensors);
    if (sensor_robot < 0) {
      std::string names;
      for (const auto& r : scenario.world.robots) names += (names.empty() ? "" : ", ") + r.name;
      fmt::print(stderr, "error: --render-sensors: no robot '{}' in {}; robots: {}\n",
                 options.render_sensors, options.scenario.string(), names);
      return 2;
    }
    if (options.render_dir.empty()) {
      fmt::print(stderr, "error: --render-sensors needs --render DIR\n");
      return 2;
    }
  }
  try {
    if (!options.render_dir.empty()) std::filesystem::create_directories(options.render_dir);
    Output truth_file(options.truth);
    Output sensor_file(options.sensors);
    if (!options.events.empty() && !scenario.referee) {
      fmt::print(stderr, "error: --events: {} has no [referee] table, so there are no events\n",
                 options.scenario.string());
      return 2;
    }
    Output event_file(options.events);
    NullBuffer null_buffer;
    std::ostream null_stream(&null_buffer);
    std::ostream& truth = truth_file.stream() != nullptr ? *truth_file.stream() : null_stream;

    sim::RunOptions run;
    run.seed = options.seed;
    run.seconds = options.seconds;
    run.sensor_lines = sensor_file.stream();
    const bool tty = isatty(STDERR_FILENO) != 0;
    if (!options.quiet) {
      run.progress = [tty](double t, double total) {
        if (tty)
          fmt::print(stderr, "\rsim: {:.0f} / {:.0f} s", t, total);
        else
          fmt::print(stderr, "sim: {:.0f} / {:.0f} s\n", t, total);
      };
    }
    run.events = [&](const sim::RefereeEvent& e) {
      if (event_file.stream() != nullptr) *event_file.stream() << sim::event_line(e) << '\n';
      if (!options.quiet) {
        if (tty && run.progress) fmt::print(stderr, "\r");
        fmt::print(stderr, "sim: {:7.1f} s  {}\n", e.t_s, e.text);
      }
    };
    // The picked robot's sensors at the first and last state, read while the run has the world.
    std::vector<sim::Layer> start_layers, end_layers;
    if (sensor_robot >= 0) {
      run.started = [&](const sim::World& w) {
        start_layers = sensor_layers(w, scenario, sensor_robot, options.seed);
      };
      run.finished = [&](const sim::World& w) {
        end_layers = sensor_layers(w, scenario, sensor_robot, options.seed);
      };
    }
    const auto started = std::chrono::steady_clock::now();
    const sim::RunResult result = sim::run_scenario(scenario, run, truth);
    const std::vector<sim::Snapshot>& states = result.states;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    truth.flush();
    if (!truth) throw Error(ErrorCode::io, fmt::format("{}: write failed", options.truth.string()));

    if (!options.render_dir.empty()) {
      const sim::Scene scene = sim::scene_of(scenario.world);
      const auto& dir = options.render_dir;
      sim::RenderOptions look;
      look.title = fmt::format("{}  t = 0 s", options.scenario.filename().string());
      sim::render_state_png(scene, states.front(), start_layers, dir / "start.png", look);
      sim::render_state_svg(scene, states.front(), start_layers, dir / "start.svg", look);
      look.title =
          fmt::format("{}  t = {:.1f} s", options.scenario.filename().string(), states.back().t);
      sim::render_state_png(scene, states.back(), end_layers, dir / "end.png", look);
      sim::render_state_svg(scene, states.back(), end_layers, dir / "end.svg", look);
      look.title = fmt::format("{}  trace 0–{:.1f} s", options.scenario.filename().string(),
                               states.back().t);
      sim::render_trace_png(scene, states, dir / "trace.png", look);
      sim::render_trace_svg(scene, states, dir / "trace.svg", look);
    }
    if (!options.quiet) {
      const double simulated = states.back().t;
      if (tty && run.progress) fmt::print(stderr, "\n");
      fmt::print(stderr,
                 "sim: {} — {:.1f} simulated s ({} cycles) in {:.3f} s wall ({:.0f}× real time), "
                 "seed {}\n",
                 options.scenario.string(), simulated, states.size() - 1, wall,
                 wall > 0 ? simulated / wall : 0.0, options.seed);
      const sim::BallState& b = states.back().ball;
      fmt::print(stderr, "sim: ball at ({:.2f}, {:.2f}) m\n", b.x, b.y);
      if (result.score)
        fmt::print(stderr, "sim: score own {} : {} opponent, {} referee event{}\n",
                   result.score->own, result.score->opponent, result.events.size(),
                   result.events.size() == 1 ? "" : "s");
      if (!options.truth.empty() && options.truth != "-")
        fmt::print(stderr, "sim: truth written to {}\n", options.truth.string());
      if (!options.sensors.empty() && options.sensors != "-")
        fmt::print(stderr, "sim: sensor readings written to {}\n", options.sensors.string());
      if (!options.events.empty() && options.events != "-")
        fmt::print(stderr, "sim: referee events written to {}\n", options.events.string());
      if (!options.render_dir.empty())
        fmt::print(stderr, "sim: pictures start, end and trace (.png, .svg) in {}\n",
                   options.render_dir.string());
    }
  } catch (const Error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace csf::app
