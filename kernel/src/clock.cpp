#include "csf/clock.hpp"

#include <thread>

namespace csf {

Clock::~Clock() = default;

WallClock::WallClock() : origin_(std::chrono::steady_clock::now()) {}

TimePoint WallClock::now() const {
  return TimePoint(
      std::chrono::duration_cast<Duration>(std::chrono::steady_clock::now() - origin_));
}

void WallClock::sleep_until(TimePoint t) {
  std::this_thread::sleep_until(origin_ + t.time_since_epoch());
}

}  // namespace csf
