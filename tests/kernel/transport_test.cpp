#include "csf/transport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "csf/error.hpp"

namespace csf {
namespace {

using std::chrono::microseconds;
using std::chrono::milliseconds;

TimePoint at(Duration d) {
  return TimePoint(d);
}

// What a receiver saw: who sent what, and the `now` of the deliver() call that handed it over.
struct Received {
  Address from;
  std::uint64_t sequence = 0;
  TimePoint sent{};
  TimePoint received{};
  friend bool operator==(const Received&, const Received&) = default;
};

// Drives a bus in fixed steps and records what each subscriber receives.
class Harness {
 public:
  explicit Harness(InProcessBus& bus) : bus_(&bus) {}

  std::vector<Received>& listen(Address self) {
    std::vector<Received>& log = logs_[self];
    bus_->subscribe(self, [this, &log](const model::TeamMessage& m) {
      log.push_back({{m.header.team, m.header.sender}, m.header.sequence, m.header.sent, now_});
    });
    return log;
  }

  void deliver(TimePoint now) {
    now_ = now;
    bus_->deliver(now);
  }

  // Delivers at every step in (now, until].
  void run_until(TimePoint until, Duration step) {
    for (TimePoint t = now_ + step; t <= until; t += step) deliver(t);
  }

  TimePoint now() const { return now_; }

 private:
  InProcessBus* bus_;
  std::map<Address, std::vector<Received>> logs_;
  TimePoint now_{};
};

model::TeamMessage empty_message() {
  return {};
}

constexpr Address kA{0, 1};
constexpr Address kB{0, 2};
constexpr Address kC{0, 3};
constexpr Address kOpponent{1, 2};

TEST(TeamEndpoint, StampsTeamSenderSequenceAndSendTime) {
  InProcessBus bus(1, {.latency = milliseconds(10), .jitter = Duration::zero(), .loss = 0.0});
  Harness harness(bus);
  auto& received = harness.listen(kB);
  TeamEndpoint endpoint(bus, kA);

  for (int i = 0; i < 3; ++i) {
    const TimePoint now = at(milliseconds(100 * i));
    const model::TeamMessage sent = endpoint.send(empty_message(), now);
    EXPECT_EQ(sent.header.team, kA.team);
    EXPECT_EQ(sent.header.sender, kA.player);
    EXPECT_EQ(sent.header.sequence, static_cast<std::uint64_t>(i + 1));
    EXPECT_EQ(sent.header.sent, now);
  }
  EXPECT_EQ(endpoint.sent(), 3u);
  EXPECT_EQ(endpoint.address(), kA);

  harness.deliver(at(milliseconds(1000)));
  ASSERT_EQ(received.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(received[i].from, kA);
    EXPECT_EQ(received[i].sequence, i + 1);
    EXPECT_EQ(received[i].sent, at(milliseconds(100 * static_cast<int>(i))));
  }
}

TEST(InProcessBus, DeliversToTeammatesOnlyNotToSenderOrOtherTeams) {
  InProcessBus bus(1);
  Harness harness(bus);
  auto& self = harness.listen(kA);
  auto& mate = harness.listen(kB);
  auto& other_mate = harness.listen(kC);
  auto& opponent = harness.listen(kOpponent);
  TeamEndpoint endpoint(bus, kA);

  endpoint.send(empty_message(), at(Duration::zero()));
  harness.deliver(at(milliseconds(1000)));

  EXPECT_TRUE(self.empty());
  EXPECT_EQ(mate.size(), 1u);
  EXPECT_EQ(other_mate.size(), 1u);
  EXPECT_TRUE(opponent.empty());
  EXPECT_EQ(bus.statistics(kA, kA).sent, 0u);
  EXPECT_EQ(bus.statistics(kA, kOpponent).sent, 0u);
  EXPECT_EQ(bus.statistics(kA, kB).sent, 1u);
  EXPECT_EQ(bus.statistics(kA, kB).delivered, 1u);
}

TEST(InProcessBus, MeasuredLossLatencyAndJitterMatchTheModel) {
  // 50000 messages: the loss rate's standard error is sqrt(0.1 * 0.9 / 50000) = 0.0013, so
  // ±0.01 is over 7 sigma; the mean delay's is 5 ms / sqrt(45000) = 0.024 ms and the standard
  // deviation's about 5 ms / sqrt(2 * 45000) = 0.017 ms, so ±0.3 ms is over 10 sigma. A model
  // that ignored loss (rate 0), latency or jitter (stddev 0) fails by far.
  constexpr int kMessages = 50000;
  constexpr Duration kSendPeriod = microseconds(100);
  constexpr Duration kStep = microseconds(10);  // receive times are late by [0, 10 µs)
  InProcessBus bus(20240501, {.latency = milliseconds(20), .jitter = milliseconds(5), .loss = 0.1});
  Harness harness(bus);
  auto& received = harness.listen(kB);
  TeamEndpoint endpoint(bus, kA);

  for (int i = 0; i < kMessages; ++i) {
    const TimePoint now = at(kSendPeriod * i);
    harness.run_until(now, kStep);
    endpoint.send(empty_message(), now);
  }
  harness.run_until(harness.now() + milliseconds(200), kStep);
  ASSERT_EQ(bus.in_flight(), 0u);

  double sum = 0.0;
  double sq_sum = 0.0;
  for (const Received& r : received) {
    const double delay = seconds(r.received - r.sent);
    sum += delay;
    sq_sum += delay * delay;
  }
  const double n = static_cast<double>(received.size());
  const double loss_rate = 1.0 - n / kMessages;
  const double mean_ms = sum / n * 1e3;
  const double stddev_ms = std::sqrt(sq_sum / n - (sum / n) * (sum / n)) * 1e3;
  EXPECT_NEAR(loss_rate, 0.1, 0.01);
  EXPECT_NEAR(mean_ms, 20.0, 0.3);
  EXPECT_NEAR(stddev_ms, 5.0, 0.3);

  // The bus's own bookkeeping agrees with what the receiver saw (its latencies are exact, the
  // receiver's are late by up to one step).
  const LinkStatistics stats = bus.statistics(kA, kB);
  EXPECT_EQ(stats.sent, static_cast<std::uint64_t>(kMessages));
  EXPECT_EQ(stats.delivered, received.size());
  EXPECT_EQ(stats.sent, stats.lost + stats.delivered);
  const double stats_mean_ms = stats.latency_sum_s / n * 1e3;
  const double stats_stddev_ms = std::sqrt(stats.latency_sq_sum_s2 / n -
                                           (stats.latency_sum_s / n) * (stats.latency_sum_s / n)) *
                                 1e3;
  EXPECT_NEAR(stats_mean_ms, 20.0, 0.3);
  EXPECT_NEAR(stats_stddev_ms, 5.0, 0.3);
  EXPECT_GE(mean_ms, stats_mean_ms);
  EXPECT_LT(mean_ms - stats_mean_ms, seconds(kStep) * 1e3);

  std::printf(
      "[ measured ] loss %.4f, mean latency %.4f ms, stddev %.4f ms (receiver); "
      "mean %.4f ms, stddev %.4f ms (statistics), %zu delivered\n",
      loss_rate, mean_ms, stddev_ms, stats_mean_ms, stats_stddev_ms, received.size());
}

TEST(InProcessBus, LinkOverrideAppliesToThatLinkOnly) {
  const LinkModel fixed{.latency = milliseconds(10), .jitter = Duration::zero(), .loss = 0.0};
  InProcessBus bus(7, fixed);
  bus.set_link(kA, kB, {.latency = milliseconds(10), .jitter = Duration::zero(), .loss = 1.0});
  bus.set_link(kA, kC, {.latency = milliseconds(50), .jitter = Duration::zero(), .loss = 0.0});
  EXPECT_EQ(bus.link(kA, kB).loss, 1.0);
  EXPECT_EQ(bus.link(kA, kC).latency, milliseconds(50));
  EXPECT_EQ(bus.link(kB, kA).loss, 0.0);  // the reverse direction keeps the default
  EXPECT_EQ(bus.link(kB, kA).latency, milliseconds(10));
  EXPECT_EQ(bus.link(kB, kC).latency, milliseconds(10));

  Harness harness(bus);
  auto& a = harness.listen(kA);
  auto& b = harness.listen(kB);
  auto& c = harness.listen(kC);
  TeamEndpoint from_a(bus, kA);
  TeamEndpoint from_b(bus, kB);
  for (int i = 0; i < 100; ++i) {
    from_a.send(empty_message(), at(Duration::zero()));
    from_b.send(empty_message(), at(Duration::zero()));
  }
  harness.run_until(at(milliseconds(100)), milliseconds(1));

  EXPECT_TRUE(b.empty());  // A -> B loses everything
  EXPECT_EQ(bus.statistics(kA, kB).lost, 100u);
  EXPECT_EQ(a.size(), 100u);  // B -> A is the lossless default
  ASSERT_EQ(c.size(), 200u);  // 100 from A (after 50 ms), 100 from B (after 10 ms)
  for (const Received& r : c) {
    EXPECT_EQ(r.received - r.sent, r.from == kA ? milliseconds(50) : milliseconds(10));
  }
}

// The trace of what `to` received from `from`, over 2000 messages with jitter and loss.
std::vector<Received> trace(std::uint64_t seed, bool extra_traffic) {
  InProcessBus bus(seed, {.latency = milliseconds(20), .jitter = milliseconds(5), .loss = 0.2});
  Harness harness(bus);
  auto& received = harness.listen(kB);
  if (extra_traffic) harness.listen(kC);
  TeamEndpoint from_a(bus, kA);
  TeamEndpoint from_c(bus, kC);
  for (int i = 0; i < 2000; ++i) {
    const TimePoint now = at(milliseconds(i));
    harness.run_until(now, microseconds(100));
    from_a.send(empty_message(), now);
    if (extra_traffic) from_c.send(empty_message(), now);
  }
  harness.run_until(at(milliseconds(2200)), microseconds(100));
  std::vector<Received> from_a_only;
  for (const Received& r : received) {
    if (r.from == kA) from_a_only.push_back(r);
  }
  return from_a_only;
}

TEST(InProcessBus, SameSeedGivesIdenticalTraceDifferentSeedDoesNot) {
  const std::vector<Received> first = trace(42, false);
  EXPECT_GT(first.size(), 1000u);
  EXPECT_EQ(first, trace(42, false));
  EXPECT_NE(first, trace(43, false));
  EXPECT_NE(first, trace(42 + (std::uint64_t{1} << 32), false));  // the high bits count too
}

TEST(InProcessBus, LinksFromOneSenderDrawIndependently) {
  // Two receivers of the same messages must not lose the same ones: each link has its own seed.
  InProcessBus bus(42, {.latency = milliseconds(10), .jitter = milliseconds(1), .loss = 0.5});
  Harness harness(bus);
  auto& b = harness.listen(kB);
  auto& c = harness.listen(kC);
  TeamEndpoint endpoint(bus, kA);
  for (int i = 0; i < 200; ++i) endpoint.send(empty_message(), at(Duration::zero()));
  harness.deliver(at(milliseconds(100)));
  std::vector<std::uint64_t> to_b;
  std::vector<std::uint64_t> to_c;
  for (const Received& r : b) to_b.push_back(r.sequence);
  for (const Received& r : c) to_c.push_back(r.sequence);
  EXPECT_NE(to_b, to_c);
}

TEST(InProcessBus, LinkFateDoesNotDependOnOtherLinksTraffic) {
  // With the extra teammate, A also sends to C, and C sends to B: the A -> B link's trace must be
  // unchanged.
  const std::vector<Received> alone = trace(42, false);
  const std::vector<Received> crowded = trace(42, true);
  EXPECT_EQ(alone, crowded);
}

TEST(InProcessBus, DoesNotDeliverBeforeDue) {
  InProcessBus bus(3, {.latency = milliseconds(20), .jitter = Duration::zero(), .loss = 0.0});
  Harness harness(bus);
  auto& received = harness.listen(kB);
  TeamEndpoint endpoint(bus, kA);
  endpoint.send(empty_message(), at(milliseconds(5)));
  EXPECT_EQ(bus.in_flight(), 1u);

  harness.deliver(at(milliseconds(25) - Duration(1)));
  EXPECT_TRUE(received.empty());
  EXPECT_EQ(bus.in_flight(), 1u);
  harness.deliver(at(milliseconds(25)));
  ASSERT_EQ(received.size(), 1u);
  EXPECT_EQ(bus.in_flight(), 0u);
  harness.deliver(at(milliseconds(100)));
  EXPECT_EQ(received.size(), 1u);  // delivered once
}

TEST(InProcessBus, DeliversInArrivalOrderThenPublishOrder) {
  const LinkModel fixed{.latency = milliseconds(10), .jitter = Duration::zero(), .loss = 0.0};
  InProcessBus bus(3, fixed);
  bus.set_link(kA, kC, {.latency = milliseconds(30), .jitter = Duration::zero(), .loss = 0.0});
  Harness harness(bus);
  auto& received = harness.listen(kC);
  TeamEndpoint from_a(bus, kA);
  TeamEndpoint from_b(bus, kB);
  from_a.send(empty_message(), at(milliseconds(0)));   // arrives at 30 ms
  from_b.send(empty_message(), at(milliseconds(20)));  // arrives at 30 ms, published later
  from_b.send(empty_message(), at(milliseconds(5)));   // arrives at 15 ms

  harness.deliver(at(milliseconds(100)));  // one call: the bus orders them, not the steps
  ASSERT_EQ(received.size(), 3u);
  EXPECT_EQ(received[0].from, kB);
  EXPECT_EQ(received[0].sequence, 2u);
  EXPECT_EQ(received[1].from, kA);
  EXPECT_EQ(received[2].from, kB);
  EXPECT_EQ(received[2].sequence, 1u);
}

TEST(InProcessBus, JitterMayReorderAndOneDeliverCallKeepsArrivalOrder) {
  // Jitter of 10 ms on messages 1 ms apart reorders them. Delivering in fine steps gives each
  // message's arrival (to 10 µs); one deliver() at the end must hand them over in that order.
  const LinkModel model{.latency = milliseconds(20), .jitter = milliseconds(10), .loss = 0.0};
  std::vector<Received> stepped;
  std::vector<Received> at_once;
  for (const bool fine : {true, false}) {
    InProcessBus bus(11, model);
    Harness harness(bus);
    auto& received = harness.listen(kB);
    TeamEndpoint endpoint(bus, kA);
    for (int i = 0; i < 500; ++i) {
      const TimePoint now = at(milliseconds(i));
      if (fine) harness.run_until(now, microseconds(10));
      endpoint.send(empty_message(), now);
    }
    if (fine) {
      harness.run_until(at(milliseconds(700)), microseconds(10));
    } else {
      harness.deliver(at(milliseconds(700)));
    }
    (fine ? stepped : at_once) = received;
  }

  ASSERT_EQ(stepped.size(), 500u);
  ASSERT_EQ(at_once.size(), 500u);
  std::vector<TimePoint> arrival(501);
  int inversions = 0;
  for (std::size_t i = 0; i < stepped.size(); ++i) {
    arrival[stepped[i].sequence] = stepped[i].received;
    EXPECT_GE(stepped[i].received, stepped[i].sent);
    if (i > 0) {
      EXPECT_GE(stepped[i].received, stepped[i - 1].received);
      if (stepped[i].sequence < stepped[i - 1].sequence) ++inversions;
    }
  }
  EXPECT_GT(inversions, 50);  // jitter did reorder
  for (std::size_t i = 1; i < at_once.size(); ++i) {
    EXPECT_GE(arrival[at_once[i].sequence], arrival[at_once[i - 1].sequence]) << "at " << i;
  }
}

TEST(InProcessBus, HandlersMayPublishDuringDelivery) {
  // B answers every message from A over a link with no delay, C's answers take 10 ms: in one
  // deliver() call, B's answer arrives (it is due), C's does not.
  InProcessBus bus(5, {.latency = milliseconds(10), .jitter = Duration::zero(), .loss = 0.0});
  bus.set_link(kB, kA, {.latency = Duration::zero(), .jitter = Duration::zero(), .loss = 0.0});
  Harness harness(bus);
  auto& a = harness.listen(kA);
  TeamEndpoint from_a(bus, kA);
  TeamEndpoint from_b(bus, kB);
  TeamEndpoint from_c(bus, kC);
  const auto answer_a = [&harness](TeamEndpoint& endpoint) {
    return [&harness, &endpoint](const model::TeamMessage& m) {
      if (m.header.sender == kA.player) endpoint.send(empty_message(), harness.now());
    };
  };
  bus.subscribe(kB, answer_a(from_b));
  bus.subscribe(kC, answer_a(from_c));

  for (int i = 0; i < 10; ++i) from_a.send(empty_message(), at(Duration::zero()));
  harness.deliver(at(milliseconds(10)));
  ASSERT_EQ(a.size(), 10u);
  for (const Received& r : a) EXPECT_EQ(r.from, kB);
  // C's answers to A (10 ms) and both answers to the other teammate (10 ms) are still in flight.
  EXPECT_EQ(bus.in_flight(), 30u);
  harness.deliver(at(milliseconds(20)));
  EXPECT_EQ(a.size(), 20u);
  EXPECT_EQ(bus.in_flight(), 0u);
}

TEST(InProcessBus, InvalidLinkModelThrowsNamingTheLinkAndValue) {
  const auto expect_error = [](auto&& action, const std::string& message) {
    try {
      action();
      ADD_FAILURE() << "no error, expected: " << message;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::config_invalid);
      EXPECT_EQ(std::string(e.what()), message);
    }
  };
  expect_error([] { InProcessBus bus(1, {.loss = -0.1}); },
               "default link: loss -0.1 is outside [0, 1]");
  expect_error([] { InProcessBus bus(1, {.latency = milliseconds(-5)}); },
               "default link: latency -5 ms is negative");

  InProcessBus bus(1);
  expect_error(
      [&] {
        bus.set_link({0, 2}, {0, 3}, {.loss = 1.5});
      },
      "link 0:2 -> 0:3: loss 1.5 is outside [0, 1]");
  expect_error(
      [&] {
        bus.set_link({0, 2}, {0, 3}, {.loss = std::numeric_limits<double>::quiet_NaN()});
      },
      "link 0:2 -> 0:3: loss nan is outside [0, 1]");
  expect_error(
      [&] {
        bus.set_link({1, 4}, {1, 0}, {.latency = microseconds(-2500)});
      },
      "link 1:4 -> 1:0: latency -2.5 ms is negative");
  expect_error(
      [&] {
        bus.set_link({0, 2}, {0, 3}, {.jitter = milliseconds(-1)});
      },
      "link 0:2 -> 0:3: jitter -1 ms is negative");
  // A rejected model leaves the link as it was; the bounds themselves are valid.
  EXPECT_EQ(bus.link({0, 2}, {0, 3}).loss, 0.0);
  EXPECT_NO_THROW(bus.set_link(
      {0, 2}, {0, 3}, {.latency = Duration::zero(), .jitter = Duration::zero(), .loss = 1.0}));
  EXPECT_NO_THROW(InProcessBus(1, {.loss = 0.0}));
}

TEST(InProcessBus, UnsubscribeStopsDelivery) {
  InProcessBus bus(9, {.latency = milliseconds(10), .jitter = Duration::zero(), .loss = 0.0});
  Harness harness(bus);
  auto& b = harness.listen(kB);
  TeamEndpoint endpoint(bus, kA);

  endpoint.send(empty_message(), at(Duration::zero()));
  harness.deliver(at(milliseconds(10)));
  ASSERT_EQ(b.size(), 1u);

  endpoint.send(empty_message(), at(milliseconds(20)));  // in flight when B leaves: dropped
  bus.unsubscribe(kB);
  endpoint.send(empty_message(), at(milliseconds(21)));  // after B left: not sent at all
  harness.deliver(at(milliseconds(100)));
  EXPECT_EQ(b.size(), 1u);
  EXPECT_EQ(bus.in_flight(), 0u);
  const LinkStatistics stats = bus.statistics(kA, kB);
  EXPECT_EQ(stats.sent, 2u);
  EXPECT_EQ(stats.delivered, 1u);
  EXPECT_EQ(stats.lost, 0u);
  EXPECT_EQ(stats.dropped, 1u);  // published before, due after the unsubscribe

  bus.unsubscribe(kB);  // unsubscribing twice is harmless
  harness.listen(kB);   // and subscribing again receives again
  endpoint.send(empty_message(), at(milliseconds(200)));
  harness.deliver(at(milliseconds(300)));
  EXPECT_EQ(b.size(), 2u);
}

TEST(InProcessBus, HandlerMayUnsubscribeItselfOrReplaceItsHandler) {
  InProcessBus bus(9, {.latency = milliseconds(10), .jitter = Duration::zero(), .loss = 0.0});
  TeamEndpoint endpoint(bus, kA);
  int first = 0;
  int second = 0;
  bus.subscribe(kB, [&](const model::TeamMessage&) {
    ++first;
    bus.subscribe(kB, [&](const model::TeamMessage&) {
      ++second;
      bus.unsubscribe(kB);
    });
  });
  for (int i = 0; i < 5; ++i) endpoint.send(empty_message(), at(Duration::zero()));
  bus.deliver(at(milliseconds(10)));
  EXPECT_EQ(first, 1);
  EXPECT_EQ(second, 1);
  EXPECT_EQ(bus.statistics(kA, kB).delivered, 2u);
  EXPECT_EQ(bus.in_flight(), 0u);
}

}  // namespace
}  // namespace csf
