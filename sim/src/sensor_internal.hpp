#pragma once
// Internals of the sensor models (sensors.hpp): noise streams, configuration checks and the
// models. Private to csf_sim; nothing here is installed.
#include <array>
#include <bit>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <csf/model/geometry.hpp>
#include <csf/model/sensors.hpp>

#include "csf/sim/sensors.hpp"
#include "csf/sim/world.hpp"

namespace csf::sim::sensor_detail {

// ---- Noise (sensor_random.cpp) -------------------------------------------------------------

/// splitmix64's finaliser: a bijective 64-bit mix.
std::uint64_t splitmix64(std::uint64_t x);
/// The seed of the stream for one robot's sensor of one kind.
std::uint64_t stream_seed(std::uint64_t seed, int robot, SensorKind kind);

/// The ziggurat's tables (sensor_random.cpp): x[i] the right edge of layer i, f[i] = f(x[i]).
struct ZigguratTables {
  static constexpr int kLayers = 256;
  double x[kLayers + 1];
  double f[kLayers + 1];
};
const ZigguratTables& ziggurat_tables();

/// One noise stream: xoshiro256** (Blackman and Vigna), seeded through splitmix64 — fully
/// specified, so a seed gives the same numbers on every platform, and about three times faster
/// than std::mt19937_64, which matters at one draw per laser beam. Uniform and normal draws are
/// our own (no std::*_distribution, whose algorithms are implementation-defined). normal() is a
/// 256-layer ziggurat (Marsaglia and Tsang 2000): one 64-bit draw for ~99% of samples.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : z_(&ziggurat_tables()) {
    for (auto& word : s_) word = seed = splitmix64(seed);
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, 1), 53 bits.
  double uniform() { return unit(next()); }
  /// Standard normal N(0, 1).
  double normal() {
    const std::uint64_t bits = next();
    const auto i = static_cast<std::size_t>(bits & 0xFF);
    const double x = unit(bits) * z_->x[i];  // the uniform uses bits 11..63 only
    if (x < z_->x[i + 1]) {  // a layer's core: ~99%. Bit 8 is the sign, set without a branch.
      return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) ^ ((bits & 0x100) << 55));
    }
    return normal_slow(bits, x);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  // Through a signed integer: converting a uint64 to double is slow on x86-64.
  static double unit(std::uint64_t bits) {
    return static_cast<double>(static_cast<std::int64_t>(bits >> 11)) * 0x1.0p-53;
  }
  double normal_slow(std::uint64_t bits, double x);  // the tail and the wedges

  std::uint64_t s_[4];
  const ZigguratTables* z_;
};

/// Rngs per robot of one sensor kind, created on first use from (seed, robot, kind).
class Streams {
 public:
  Streams(std::uint64_t seed, SensorKind kind) : seed_(seed), kind_(kind) {}
  Rng& at(int robot);

 private:
  std::uint64_t seed_;
  SensorKind kind_;
  std::vector<std::optional<Rng>> rngs_;
};

// ---- Configuration (sensor_validate.cpp) ---------------------------------------------------

/// Checks the figures that do not depend on robots (laser, ball, odometry, false balls' numbers
/// and robot indices against the world as it is now, mounts' finiteness).
void validate_config(const SensorConfig& config, const World& world);
/// Checks that robot's mount lies inside its footprint.
void validate_mount(const SensorConfig& config, const World& world, int robot);
/// Throws config_invalid unless robot indexes a robot of the world.
void require_robot(const World& world, int robot, const char* sensor);

// ---- Geometry shared by the laser and the ball sensor (sensor_geometry.cpp) -----------------

/// A robot body as a convex quadrilateral, corners counter-clockwise, global frame.
struct Body {
  std::array<Eigen::Vector2d, 4> corners;
};
Body body_of(const csf::model::Pose2D& pose, double length, double width);
/// Whether the segment from a to b crosses the robot rectangle (length × width at pose).
bool segment_hits_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      const csf::model::Pose2D& pose, double length, double width);

// ---- Laser (sensor_laser.cpp) --------------------------------------------------------------

/// Analytic ray caster. The static scene (wall and goal-wall blocks, poles) is built once; robot
/// bodies are added per scan. Instead of testing every beam against every obstacle, each
/// obstacle face (and each pole) is projected onto the scan: only the beams within its angular
/// span are intersected with it, so a scan costs about (beams × faces covering a beam), not
/// (beams × obstacles).
class LaserModel {
 public:
  LaserModel(const World& world, const LaserConfig& config);
  csf::model::LaserScan scan(const World& world, int robot, const csf::model::Pose2D& mount,
                             Rng& rng, TimePoint now);

 private:
  struct Circle {
    double cx, cy, r;
  };
  void reset(const csf::model::Pose2D& origin);
  void add_polygon(const Eigen::Vector2d* corners, int n);
  void add_circle(const Circle& c);
  // Beams whose angle (relative to angle_min, in [0, fov]) lies in [lo, lo + span], lo in
  // [0, 2π), padded by one beam on each side: calls range(begin, end) with beam indices.
  template <class Range>
  void for_beams(double lo, double span, Range&& range);
  double relative_angle(double gx, double gy) const;  // of a global offset, in [0, 2π)

  LaserConfig config_;
  std::vector<std::array<Eigen::Vector2d, 4>> walls_;  // static blocks, counter-clockwise
  std::vector<Circle> poles_;
  std::vector<double> local_cos_, local_sin_;  // beam directions in the sensor frame
  // Per-scan scratch (sized once; no allocation per scan but the returned ranges).
  std::vector<double> dir_x_, dir_y_, best_;
  double ox_ = 0.0, oy_ = 0.0, heading_ = 0.0, hx_ = 1.0, hy_ = 0.0, inc_ = 0.0;
};

// ---- Ball sensor (sensor_ball.cpp) ---------------------------------------------------------

class BallModel {
 public:
  explicit BallModel(const SensorConfig& config) : config_(config) {}
  csf::model::BallPercept percept(const World& world, int robot, const csf::model::Pose2D& mount,
                                  Rng& rng, TimePoint now) const;
  /// The model's range variance at true range r (m²).
  double range_variance(double r) const;

 private:
  bool in_view(const World& world, int robot, const csf::model::Pose2D& pose,
               const csf::model::Pose2D& camera, const Eigen::Vector2d& target) const;
  const SensorConfig& config_;
};

// ---- Goal sensor (sensor_goals.cpp) ---------------------------------------------------------

class GoalModel {
 public:
  explicit GoalModel(const SensorConfig& config) : config_(config) {}
  csf::model::GoalPercept percept(const World& world, int robot, const csf::model::Pose2D& mount,
                                  Rng& rng, TimePoint now) const;

 private:
  const SensorConfig& config_;
};

// ---- Odometry (sensor_odometry.cpp) --------------------------------------------------------

class OdometryModel {
 public:
  explicit OdometryModel(const OdometryConfig& config) : config_(config) {}
  /// Starts the robot's odometry frame now (a no-op if it has started).
  void start(const World& world, int robot);
  csf::model::Odometry read(const World& world, int robot, Rng& rng, TimePoint now);

 private:
  struct State {
    csf::model::Pose2D last_true;       // the true pose at the previous call
    double last_time = 0.0;             // world time at the previous call, s
    csf::model::Pose2D pose;            // in the odometry frame
    std::uint64_t last_placements = 0;  // RobotState::placements at the previous call
  };
  const OdometryConfig& config_;
  std::vector<std::optional<State>> states_;
};

}  // namespace csf::sim::sensor_detail
