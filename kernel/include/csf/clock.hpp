#pragma once
// Clocks. Matches and tests run on the simulated clock (as fast as the CPU allows, exactly
// reproducible); robots on the wall clock. Both count from zero at construction.
#include <chrono>

#include "csf/export.hpp"
#include "csf/time.hpp"

namespace csf {

class CSF_API Clock {
 public:
  virtual ~Clock();
  virtual TimePoint now() const = 0;
  /// Returns once now() >= t. The simulated clock jumps there; the wall clock sleeps.
  virtual void sleep_until(TimePoint t) = 0;
  virtual bool simulated() const = 0;
};

class CSF_API SimulatedClock final : public Clock {
 public:
  explicit SimulatedClock(TimePoint start = TimePoint{}) : now_(start) {}
  TimePoint now() const override { return now_; }
  void sleep_until(TimePoint t) override {
    if (t > now_) now_ = t;
  }
  bool simulated() const override { return true; }
  void advance(Duration d) { now_ += d; }

 private:
  TimePoint now_;
};

class CSF_API WallClock final : public Clock {
 public:
  WallClock();
  TimePoint now() const override;
  void sleep_until(TimePoint t) override;
  bool simulated() const override { return false; }

 private:
  std::chrono::steady_clock::time_point origin_;
};

}  // namespace csf
