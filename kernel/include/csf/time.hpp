#pragma once
// Kernel time: integer nanoseconds since the start of a run (match, test, robot boot). Both the
// simulated and the wall clock report this type, so components never know which one runs them.
#include <chrono>
#include <cstdint>

namespace csf {

using Duration = std::chrono::nanoseconds;

/// Tag clock for kernel time points. It has no now(): time comes from a csf::Clock instance.
struct KernelTime {
  using rep = std::int64_t;
  using period = std::nano;
  using duration = Duration;
  using time_point = std::chrono::time_point<KernelTime, Duration>;
  static constexpr bool is_steady = true;
};

using TimePoint = KernelTime::time_point;

/// Seconds as double, for physics and filters.
constexpr double seconds(Duration d) {
  return std::chrono::duration<double>(d).count();
}
constexpr double seconds(TimePoint t) {
  return seconds(t.time_since_epoch());
}
/// Seconds as a kernel duration, rounded to the nanosecond (simulated clocks count in double
/// seconds).
inline Duration from_seconds(double s) {
  return std::chrono::round<Duration>(std::chrono::duration<double>(s));
}

}  // namespace csf
