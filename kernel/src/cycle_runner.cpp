#include "csf/cycle_runner.hpp"

namespace csf {

CycleRunner::CycleRunner(Clock& clock, Duration period)
    : clock_(&clock), period_(period), start_(clock.now()) {}

RunStats CycleRunner::run_cycles(std::uint64_t count) {
  RunStats stats;
  for (std::uint64_t k = 0; k < count; ++k, ++next_cycle_) {
    const TimePoint deadline = start_ + period_ * static_cast<Duration::rep>(next_cycle_);
    clock_->sleep_until(deadline);
    if (!clock_->simulated() && clock_->now() - deadline > period_) ++stats.late_cycles;
    for (auto& hook : before_) hook(deadline);
    for (Player* player : players_) {
      const CycleReport report = player->run_cycle(deadline, period_);
      stats.failures += report.failures.size();
      for (auto& observer : observers_) observer(*player, report);
    }
    ++stats.cycles;
  }
  return stats;
}

}  // namespace csf
