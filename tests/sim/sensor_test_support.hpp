#pragma once
// Helpers shared by the sensor model tests (sensors_*_test.cpp): the two fields with the ball out
// of the way, a noise-free configuration, laser beam geometry and sample statistics.
#include <chrono>
#include <cstddef>
#include <numbers>
#include <vector>

#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

namespace sensor_test {

inline constexpr double kPi = std::numbers::pi;
inline const csf::TimePoint kNow{std::chrono::milliseconds(1500)};

// The 2001 field with the ball out of the way in a corner.
inline csf::sim::WorldConfig field_2001() {
  csf::sim::WorldConfig c;
  c.ball_position = {-4.0, -2.2};
  return c;
}

inline csf::sim::WorldConfig field_2002() {
  csf::sim::WorldConfig c;
  c.field = csf::sim::Field::rules_2002();
  c.ball_position = {-4.0, -2.2};
  return c;
}

inline std::size_t middle(const csf::model::LaserScan& scan) {
  return scan.ranges.size() / 2;
}

inline double beam_angle(const csf::model::LaserScan& scan, std::size_t i) {
  return scan.angle_min + static_cast<double>(i) * scan.angle_increment;
}

struct Stats {
  double mean = 0.0, variance = 0.0;
};
// Mean and unbiased sample variance.
inline Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.variance += (x - s.mean) * (x - s.mean);
  s.variance /= static_cast<double>(v.size() - 1);
  return s;
}

}  // namespace sensor_test
