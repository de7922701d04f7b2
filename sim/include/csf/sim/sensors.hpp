#pragma once
// Sensor models: what the sensor plugins of a simulated robot read — the laser range finder, the
// camera's ball and goal percepts and the wheel odometry — computed from the World's true state
// with the errors the paper's robots had to cope with (section III). Every figure is configuration;
// the defaults say where they come from. All noise comes from generators seeded from (seed, robot,
// sensor kind), so one sensor's draws never depend on another's and one seed gives identical
// outputs.
//
//   csf::sim::SensorConfig sensors;
//   sensors.mounts = {csf::sim::kGoalkeeperMount};   // robot 0 is the goalkeeper
//   sensors.false_balls.push_back({.robot = 2, .position = {0.0, 1.0}});   // Fig. 7
//   csf::sim::SensorSuite suite(world, sensors, /*seed=*/42);
//   auto scan = suite.laser(1, now);
//
// The suite reads the world at the moment of the call; `now` only stamps the output. It keeps a
// reference to the world, which must outlive it.
#include <cstdint>
#include <memory>
#include <numbers>
#include <vector>

#include <csf/model/geometry.hpp>
#include <csf/model/sensors.hpp>
#include <csf/time.hpp>

#include "csf/sim/world.hpp"

namespace csf::sim {

/// The goalkeeper's top part (laser and camera) is "mounted 90° to one side allowing the robot to
/// move quickly parallel to the goal line" (paper IV, Fig. 13): here to its left.
inline const csf::model::Pose2D kGoalkeeperMount{0.0, 0.0, std::numbers::pi / 2};

/// SICK LMS200: "depth information for a 180° field of view with an angular resolution of 0.5°
/// and an accuracy of 1 cm" (paper II-A). Mounted "at a level that prohibits the detection of the
/// ball" (III-B) but below the 50 cm walls: it sees walls, goal walls, poles and robot bodies
/// (not the low flippers), never the ball. Beam i points at -fov/2 + i·fov/(beams-1) in the
/// sensor frame; a range of 0 means no echo.
struct LaserConfig {
  int beams = 361;                // 180° / 0.5° + 1
  double fov = std::numbers::pi;  // rad, 180°
  double max_range = 8.0;         // m: the LMS200's range in its mm (1 cm accuracy) mode
  double range_sigma = 0.01;      // m, 1σ Gaussian range error: the paper's "1 cm"
};

/// The camera pipeline's ball percept (paper III-D). The heading is accurate, the range is not:
/// eq. 7 models the range variance as r·σ_rb², growing with the range r. Here
///   variance(r) = range_variance_base + range_variance_per_m·r + range_variance_per_m2·r²
/// (m²), the default being eq. 7 alone (σ_rb² = 0.01 m²/m: σ = 10 cm at 1 m, 20 cm at 4 m; the
/// paper gives no value, assumed). The quadratic term is there for a plain pinhole-camera model,
/// whose ground-plane range error grows with r².
struct BallSensorConfig {
  // Sony DFW-V500 at 320×240 (paper II-A) behind an assumed ~90° lens: ±45° around the mount's
  // heading. Beyond max_range the ball's blob is too small to be found (assumed 5 m).
  double fov = std::numbers::pi / 2;   // rad, full width
  double max_range = 5.0;              // m
  double heading_sigma = 0.0175;       // rad (1°): a few pixels of blob centroid error, assumed
  double range_variance_base = 0.0;    // m²
  double range_variance_per_m = 0.01;  // m²/m, σ_rb² of eq. 7
  double range_variance_per_m2 = 0.0;  // m²/m²
  // A ball that is in view is still missed this often (bad light, motion blur; assumed).
  double miss_probability = 0.05;
};

/// A false ball (paper Fig. 7: "player 2 observes a false positive on the center line", a
/// reflection on a shiny surface). Seen by `robot` only, at `position` (global frame), whenever
/// the spot is in that robot's camera view (field of view, range, not behind a robot), with
/// `probability` per call. When it fires it is reported instead of the true ball — the pipeline
/// reports one ball and picked the wrong blob — with the same range and heading noise. The paper
/// filtered 0.8% of all observations as such outliers (III-F).
struct FalseBall {
  int robot = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m, global
  double probability = 0.5;
};

/// Dead reckoning from the wheel encoders. Each call integrates the robot's true motion since the
/// previous call (per robot; the first call integrates from construction), as a translation d and
/// a rotation Δθ in the robot's frame, with
///   d' = d·(1 + N(0, translation_sigma²)),  Δθ' = Δθ·(1 + N(0, rotation_sigma²)) + drift·Δt
/// (wheel slip on carpet, encoder quantisation, a slowly drifting heading). Figures assumed: the
/// paper only says a caster roller replaced the rear caster "for more precise motion control".
/// The odometry frame starts at the robot's pose when the suite is built (or, for a robot added to
/// the world later, at its first query); with start_at_origin it starts at (0, 0, 0) instead.
/// Call at least once per control cycle: a turn of more than π between calls is ambiguous.
struct OdometryConfig {
  double translation_sigma = 0.02;  // share of the distance, 1σ per call
  double rotation_sigma = 0.05;     // share of the turned angle, 1σ per call
  double heading_drift = 0.001;     // rad/s, systematic (≈ 1° in 17 s)
  bool start_at_origin = false;
};

/// The camera pipeline's goal percept: the goals are large coloured blobs (yellow, blue), so the
/// pipeline reports the bearing of each goal in view — what tells the field's two ends apart,
/// which the laser cannot (the field is point-symmetric for it). The camera is the ball sensor's:
/// a goal is in view when the centre of its goal line lies within BallSensorConfig::fov around
/// the mount's heading; there is no range limit (a goal is 2 m wide and always big enough) and
/// no occlusion by robots (a robot hides only part of a goal, assumed). Figures assumed: the
/// bearing of a wide blob's centre is less accurate than the ball's (2°), and a goal in view is
/// still missed this often.
struct GoalSensorConfig {
  double heading_sigma = 0.035;    // rad (2°), 1σ Gaussian bearing error, assumed
  double miss_probability = 0.05;  // per goal and call, assumed
};

struct SensorConfig {
  LaserConfig laser;
  BallSensorConfig ball;
  OdometryConfig odometry;
  GoalSensorConfig goals;
  // Pose of the top part carrying laser and camera, in the robot frame, per robot index; robots
  // beyond the end use default_mount. Must lie inside the robot's footprint.
  std::vector<csf::model::Pose2D> mounts;
  csf::model::Pose2D default_mount;  // the centre, facing forward (assumed)
  std::vector<FalseBall> false_balls;

  /// Every sensor exact: no range, heading or odometry noise, no misses, no drift (scripted
  /// tests of plugins and of the sensor models).
  static SensorConfig noise_free() {
    SensorConfig s;
    s.laser.range_sigma = 0.0;
    s.ball.heading_sigma = 0.0;
    s.ball.range_variance_per_m = 0.0;
    s.ball.miss_probability = 0.0;
    s.odometry.translation_sigma = 0.0;
    s.odometry.rotation_sigma = 0.0;
    s.odometry.heading_drift = 0.0;
    s.goals.heading_sigma = 0.0;
    s.goals.miss_probability = 0.0;
    return s;
  }
};

/// The sensor kinds, one independent noise stream each per robot.
enum class SensorKind : std::uint8_t { laser = 1, ball = 2, odometry = 3, goals = 4 };

class SensorSuite {
 public:
  /// Throws csf::Error(config_invalid) naming the key and value of a bad figure, e.g.
  /// "sensors.laser.beams = 1 must be at least 2".
  SensorSuite(const World& world, SensorConfig config, std::uint64_t seed);
  ~SensorSuite();
  SensorSuite(SensorSuite&&) noexcept;
  SensorSuite& operator=(SensorSuite&&) = delete;  // holds a reference to the world
  SensorSuite(const SensorSuite&) = delete;
  SensorSuite& operator=(const SensorSuite&) = delete;

  /// One scan of the robot's laser. Throws config_invalid on an unknown robot.
  csf::model::LaserScan laser(int robot, TimePoint now);
  /// The ball as the robot's camera sees it (seen = false if not). Heading and range are those
  /// of the ball centre from the robot centre, in the robot frame (so range·(cos, sin)(heading)
  /// is the ball in the robot frame whatever the mount); max_range and the range variance are
  /// taken at that same true range. The field of view and the line of sight (occlusion by other
  /// robots' bodies) are judged from the camera, at the mount. range_variance and
  /// heading_variance are the model's, at the true range.
  csf::model::BallPercept ball(int robot, TimePoint now);
  /// The goals as the robot's camera sees them: for each goal (own, then opponent) whose
  /// goal-line centre lies in the camera's field of view (BallSensorConfig::fov, judged at the
  /// mount; no range limit, no occlusion), unless missed, its colour and the bearing of that
  /// centre from the robot centre in the robot frame, with Gaussian noise
  /// (GoalSensorConfig::heading_sigma, also the reported variance's root).
  csf::model::GoalPercept goals(int robot, TimePoint now);
  /// The robot's dead-reckoned pose and velocity since the previous call.
  csf::model::Odometry odometry(int robot, TimePoint now);

  /// The mount (laser and camera) of a robot, in its frame.
  csf::model::Pose2D mount(int robot) const;
  const SensorConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace csf::sim
