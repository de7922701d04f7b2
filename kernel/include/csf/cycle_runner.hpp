#pragma once
// Runs players at a fixed period on a clock: cycle k starts at start + k * period. On the
// simulated clock this is as fast as the CPU allows and exactly reproducible; on the wall clock
// the runner sleeps until each deadline and counts the cycles that started late.
#include <cstdint>
#include <functional>
#include <vector>

#include "csf/clock.hpp"
#include "csf/export.hpp"
#include "csf/player.hpp"

namespace csf {

inline constexpr Duration kDefaultCyclePeriod = std::chrono::milliseconds(100);

struct RunStats {
  std::uint64_t cycles = 0;
  std::uint64_t failures = 0;     // component failures over all players and cycles
  std::uint64_t late_cycles = 0;  // wall clock only: started more than one period late
};

class CSF_API CycleRunner {
 public:
  using Observer = std::function<void(const Player&, const CycleReport&)>;

  explicit CycleRunner(Clock& clock, Duration period = kDefaultCyclePeriod);
  void add(Player& player) { players_.push_back(&player); }
  /// Called after every player cycle (logging, the host's I/O).
  void on_cycle(Observer observer) { observers_.push_back(std::move(observer)); }
  /// Called before each cycle with its time (the host writes sensor data and inputs here).
  void before_cycle(std::function<void(TimePoint)> hook) { before_.push_back(std::move(hook)); }

  RunStats run_cycles(std::uint64_t count);
  RunStats run_for(Duration duration) {
    return run_cycles(static_cast<std::uint64_t>(duration / period_));
  }
  Duration period() const { return period_; }
  std::uint64_t cycles_run() const { return next_cycle_; }

 private:
  Clock* clock_;
  Duration period_;
  TimePoint start_;
  std::uint64_t next_cycle_ = 0;
  std::vector<Player*> players_;
  std::vector<Observer> observers_;
  std::vector<std::function<void(TimePoint)>> before_;
};

}  // namespace csf
