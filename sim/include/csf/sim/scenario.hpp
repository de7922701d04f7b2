#pragma once
// Scenarios: a TOML file that sets up a simulated situation — field variant, robots with start
// poses and optional scripted motion, the ball, sensor faults, the team channel and a duration —
// and the runner that plays it with scripted or idle robots and writes the ground truth. The
// format is documented in docs/sim.md and by the files in sim/scenarios/.
//
//   auto parsed = csf::sim::parse_scenario_file("sim/scenarios/kickoff_4v4.toml");
//   if (!parsed.ok()) for (auto& p : parsed.problems) std::cerr << csf::format_problem(p) << "\n";
//   csf::sim::ScenarioRunner runner(*parsed.scenario, /*seed=*/1);
//   while (runner.time() < parsed.scenario->duration_s) { runner.step(); out << truth_line(runner);
//   }
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <csf/config.hpp>

#include "csf/sim/config.hpp"
#include "csf/sim/referee.hpp"
#include "csf/sim/sensors.hpp"
#include "csf/sim/world.hpp"

namespace csf::sim {

/// What a robot is, beyond its drive: the goalkeeper's sensors are mounted 90° to the side
/// (issue 4), which the sensor models read from here; the world itself treats it as a
/// differential-drive robot.
enum class RobotKind : std::uint8_t { field, goalkeeper, omni };

/// From t_s on, the robot heads for (x, y) (a P-controller in the runner), until the next one.
struct Waypoint {
  double t_s = 0.0, x = 0.0, y = 0.0;
};
/// From t_s on, the robot is commanded (v, omega), until the next one. Piecewise constant.
struct VelocityStep {
  double t_s = 0.0, v = 0.0, omega = 0.0;
};

/// The scripted part of one robot; index i belongs to Scenario::world.robots[i].
struct RobotScript {
  RobotKind kind = RobotKind::field;
  std::vector<Waypoint> waypoints;       // sorted by time; empty: no waypoint script
  std::vector<VelocityStep> velocities;  // sorted by time; at most one of the two is non-empty
  std::vector<double> kick_at;           // s, sorted; each fires once in the cycle containing it
  csf::model::Kick kick = csf::model::Kick::strong;
  SourceLocation where;  // the [[robot]] table, for messages about this robot
};

/// The team-message channel: the kernel's link model (InProcessBus) for every link, and
/// overrides for single directed links between two robots (by name, resolved to indices).
/// Build the bus with make_team_channel() (csf/sim/channel.hpp).
struct ChannelLink {
  int from = 0, to = 0;  // robot indices
  double latency_ms = 0.0;
  double jitter_ms = 0.0;
  double loss = 0.0;
};
struct Channel {
  double latency_ms = 0.0;
  double jitter_ms = 0.0;
  double loss = 0.0;
  std::vector<ChannelLink> links;
};

/// Whether a referee watches the run ([referee] in the file), and how the match starts.
struct RefereeSetup {
  enum class Start : std::uint8_t {
    in_place,           // robots and ball stay where the scenario puts them (scripted play)
    kick_off_own,       // the referee places everyone for the own team's kick-off
    kick_off_opponent,  // ... for the opponent's
  };
  Start start = Start::in_place;
  RefereeConfig config;  // goalkeepers: the robots of kind goalkeeper
};

struct Scenario {
  std::string source;                // the file name, for messages
  std::string description;           // free text from the file
  WorldConfig world;                 // field, ball and robots (robot names are always set)
  std::vector<RobotScript> scripts;  // one per world.robots entry
  // The sensor models' figures ([sensors]), the goalkeepers' side mounts (from their kind) and
  // the false balls of [faults] (robot names resolved to indices).
  SensorConfig sensors;
  Channel channel;
  std::optional<RefereeSetup> referee;  // none: no referee
  double duration_s = 10.0;
};

struct ParsedScenario {
  std::optional<Scenario> scenario;  // set only when there are no problems
  std::vector<ConfigProblem> problems;
  bool ok() const { return problems.empty(); }
};

/// Parses and validates: TOML syntax, unknown keys (with "did you mean"), types and ranges, and
/// the placement through the World's own checks (robots outside the field, overlapping robots,
/// the ball inside a robot), each problem at the line and column of the key or robot table.
ParsedScenario parse_scenario_string(std::string_view text, const std::string& source_name);
/// Reads a file; throws csf::Error(io) if it cannot be read.
ParsedScenario parse_scenario_file(const std::filesystem::path& file);

/// Plays a scenario one control cycle at a time. Scripted robots follow their script, the others
/// stand still. Deterministic: the world is, and the scripts use no randomness. The seed is kept
/// for the sensor and channel models that attach to a run; the physics does not use it.
class ScenarioRunner {
 public:
  /// With a [referee], the referee starts the match as the scenario says (placing everyone for a
  /// kick-off, or in place) and judges after every cycle.
  ScenarioRunner(const Scenario& scenario, std::uint64_t seed);
  ScenarioRunner(const ScenarioRunner&) = delete;  // the referee watches this runner's world
  ScenarioRunner& operator=(const ScenarioRunner&) = delete;

  /// Computes every robot's command for the coming cycle, then advances the world by one cycle.
  void step();
  double time() const { return world_.time(); }
  std::uint64_t seed() const { return seed_; }
  const World& world() const { return world_; }
  const Scenario& scenario() const { return scenario_; }
  /// The referee, if the scenario has one.
  const Referee* referee() const { return referee_ ? &*referee_ : nullptr; }
  /// The referee's events since the last call (empty without a referee).
  std::vector<RefereeEvent> take_new_events();

 private:
  csf::model::MotionCommand command_for(int robot) const;

  Scenario scenario_;
  World world_;
  std::uint64_t seed_;
  std::optional<Referee> referee_;
};

/// One referee event as a JSON line (no newline): {"t":..,"event":"goal","team":"own"|
/// "opponent"|null,"robot":index|null,"text":".."}.
std::string event_line(const RefereeEvent& event);

/// One line of ground truth (no newline): {"t":..,"ball":[x,y,vx,vy],"robots":[{"id":name,
/// "team":0|1,"pose":[x,y,theta]},..]}. Fixed-point with 6 decimals (µm, µrad), negative zero
/// printed as zero, so equal states give equal bytes on every platform.
std::string truth_line(const World& world);

/// What one robot's sensors read in one cycle.
struct SensorReadings {
  csf::model::LaserScan laser;
  csf::model::BallPercept ball;
  csf::model::Odometry odometry;
  csf::model::GoalPercept goals;
};
/// Reads all four sensors of a robot (in the order odometry, laser, ball, goals) at time `t`.
/// Each sensor has its own noise stream, so reading the goals changes no other reading.
SensorReadings read_sensors(SensorSuite& suite, int robot, double t);
/// One line of sensor readings (no newline): {"t":..,"robot":name,"odometry":{"pose":[x,y,θ],
/// "velocity":[vx,vy,ω]},"ball":{"seen":true,"heading":..,"range":..,"heading_variance":..,
/// "range_variance":..} or {"seen":false},"goals":[{"colour":"yellow"|"blue","bearing":..,
/// "bearing_variance":..},..],"laser":{"angle_min":..,"angle_increment":..,"max_range":..,
/// "ranges":[..]}}. goals lists the goals in view (0, 1 or 2; own first). Same formatting rules
/// as truth_line.
std::string sensor_line(double t, const std::string& robot, const SensorReadings& readings);

/// The states of a run, for pictures: one entry per written truth line.
struct Snapshot {
  double t = 0.0;
  BallState ball;
  std::vector<csf::model::Pose2D> robots;
};
Snapshot snapshot(const World& world);

struct RunOptions {
  std::uint64_t seed = 1;
  std::optional<double> seconds;  // overrides the scenario's duration_s
  // Called about once per simulated 10 s with the time so far and the total, for progress.
  std::function<void(double, double)> progress;
  // When set, the sensors of every robot are read after every cycle (not at t = 0) and written
  // here as sensor lines, robot by robot.
  std::ostream* sensor_lines = nullptr;
  // Called with every referee event as it happens (the kick-off at t = 0 included).
  std::function<void(const RefereeEvent&)> events;
  // Called with the world in its first state (after any kick-off placement) and in its last,
  // e.g. to read sensors for pictures without replaying the run.
  std::function<void(const World&)> started;
  std::function<void(const World&)> finished;
};
struct RunResult {
  std::vector<Snapshot> states;      // one per truth line
  std::vector<RefereeEvent> events;  // the referee's, in order (none without a referee)
  std::optional<Score> score;        // with a referee
};
/// Runs the scenario from t = 0 to its duration, writing a truth line for the start state and
/// after every cycle. Returns the snapshots of those lines (for the trace picture) and what the
/// referee saw.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options, std::ostream& truth);

}  // namespace csf::sim
