// The cycle runner on the simulated clock: fixed period, deterministic, as fast as possible.
#include <gtest/gtest.h>
#include <csf/cycle_runner.hpp>

#include "kernel/test_components.hpp"

namespace {

using namespace std::chrono_literals;

TEST(SimulatedClock, JumpsForwardNeverBack) {
  csf::SimulatedClock clock;
  EXPECT_EQ(clock.now(), csf::TimePoint{});
  clock.sleep_until(csf::TimePoint(250ms));
  EXPECT_EQ(clock.now(), csf::TimePoint(250ms));
  clock.sleep_until(csf::TimePoint(100ms));
  EXPECT_EQ(clock.now(), csf::TimePoint(250ms));
  clock.advance(50ms);
  EXPECT_DOUBLE_EQ(csf::seconds(clock.now()), 0.3);
}

TEST(CycleRunner, RunsCyclesAtFixedPeriodOnTheSimulatedClock) {
  csf::ComponentRegistry registry;
  kernel_test::register_all(registry);
  csf::Player a(registry, {"a", {{"MakeAlpha", {}}}, {}, {}});
  csf::Player b(registry, {"b", {{"MakeAlpha", {}}, {"AlphaToBeta", {}}}, {}, {}});
  csf::SimulatedClock clock;
  csf::CycleRunner runner(clock, 100ms);
  runner.add(a);
  runner.add(b);
  std::vector<std::pair<std::string, double>> seen;
  std::vector<double> before;
  runner.before_cycle([&](csf::TimePoint t) { before.push_back(csf::seconds(t)); });
  runner.on_cycle([&](const csf::Player& p, const csf::CycleReport& r) {
    seen.emplace_back(p.name(), csf::seconds(r.time));
  });
  const auto stats = runner.run_cycles(3);
  EXPECT_EQ(stats.cycles, 3u);
  EXPECT_EQ(stats.failures, 0u);
  EXPECT_EQ(stats.late_cycles, 0u);
  ASSERT_EQ(seen.size(), 6u);
  EXPECT_EQ(seen[0], (std::pair<std::string, double>{"a", 0.0}));
  EXPECT_EQ(seen[1], (std::pair<std::string, double>{"b", 0.0}));
  EXPECT_EQ(seen[5], (std::pair<std::string, double>{"b", 0.2}));
  EXPECT_EQ(before, (std::vector<double>{0.0, 0.1, 0.2}));
  EXPECT_EQ(clock.now(), csf::TimePoint(200ms));
  runner.run_for(1s);
  EXPECT_EQ(runner.cycles_run(), 13u);
  EXPECT_EQ(b.blackboard().get<kernel_test::Beta>().value, 130);
}

TEST(CycleRunner, CountsFailuresOverPlayers) {
  csf::ComponentRegistry registry;
  kernel_test::register_all(registry);
  csf::Player p(registry, {"p", {{"MakeAlpha", {}}, {"Throws", {}}}, {}, {}});
  csf::SimulatedClock clock;
  csf::CycleRunner runner(clock);
  runner.add(p);
  EXPECT_EQ(runner.period(), csf::kDefaultCyclePeriod);
  EXPECT_EQ(runner.run_cycles(4).failures, 4u);
}

}  // namespace
