// The scenario's team channel: addresses of the robots, the default link and per-link overrides
// reach the kernel's bus, and the measured loss follows the figures.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csf/sim/channel.hpp>

namespace {

using ::testing::HasSubstr;

csf::sim::Scenario scenario_with_channel(const std::string& channel) {
  const std::string text = R"(
[[robot]]
name = "a"
pose = [-2.0, 0.0, 0.0]
[[robot]]
name = "b"
pose = [-1.0, 1.0, 0.0]
[[robot]]
name = "c"
pose = [-1.0, -1.0, 0.0]
[[robot]]
name = "x"
team = "opponent"
pose = [2.0, 0.0, 180.0]
)" + channel;
  auto parsed = csf::sim::parse_scenario_string(text, "channel.toml");
  if (!parsed.ok()) {
    std::string all;
    for (const auto& p : parsed.problems) all += csf::format_problem(p) + "\n";
    throw std::runtime_error(all);
  }
  return *parsed.scenario;
}

TEST(SimChannel, AddressesCountPerTeamFromOne) {
  const auto s = scenario_with_channel("");
  EXPECT_EQ(csf::sim::address_of(s, 0), (csf::Address{0, 1}));
  EXPECT_EQ(csf::sim::address_of(s, 2), (csf::Address{0, 3}));
  EXPECT_EQ(csf::sim::address_of(s, 3), (csf::Address{1, 1}));
  EXPECT_THROW(csf::sim::address_of(s, 4), csf::Error);
}

TEST(SimChannel, DefaultAndOverriddenLinksReachTheBus) {
  const auto s = scenario_with_channel(R"(
[channel]
latency_ms = 30
jitter_ms = 10
loss = 0.25
[[channel.link]]
from = "a"
to = "c"
loss = 1.0
)");
  ASSERT_EQ(s.channel.links.size(), 1u);
  EXPECT_EQ(s.channel.links[0].from, 0);
  EXPECT_EQ(s.channel.links[0].to, 2);
  EXPECT_DOUBLE_EQ(s.channel.links[0].latency_ms, 30.0);  // inherited
  auto bus = csf::sim::make_team_channel(s, 5);
  const auto ab = bus->link(csf::sim::address_of(s, 0), csf::sim::address_of(s, 1));
  EXPECT_EQ(ab.latency, std::chrono::milliseconds(30));
  EXPECT_EQ(ab.jitter, std::chrono::milliseconds(10));
  EXPECT_DOUBLE_EQ(ab.loss, 0.25);
  EXPECT_DOUBLE_EQ(bus->link(csf::sim::address_of(s, 0), csf::sim::address_of(s, 2)).loss, 1.0);

  // Send 4000 messages from a: b loses about a quarter, c everything, x (other team) sees none.
  int to_b = 0, to_c = 0, to_x = 0;
  bus->subscribe(csf::sim::address_of(s, 1), [&](const auto&) { ++to_b; });
  bus->subscribe(csf::sim::address_of(s, 2), [&](const auto&) { ++to_c; });
  bus->subscribe(csf::sim::address_of(s, 3), [&](const auto&) { ++to_x; });
  csf::TeamEndpoint a(*bus, csf::sim::address_of(s, 0));
  constexpr int kMessages = 4000;
  for (int i = 0; i < kMessages; ++i) {
    a.send({}, csf::TimePoint{std::chrono::milliseconds(100 * i)});
    bus->deliver(csf::TimePoint{std::chrono::milliseconds(100 * i + 99)});
  }
  bus->deliver(csf::TimePoint{std::chrono::hours(1)});
  // Standard error of the loss rate: sqrt(0.25·0.75/4000) = 0.0068; ±0.035 is 5σ.
  EXPECT_NEAR(1.0 - static_cast<double>(to_b) / kMessages, 0.25, 0.035);
  EXPECT_EQ(to_c, 0);
  EXPECT_EQ(to_x, 0);
}

TEST(SimChannel, BadLinksAreReportedAtTheirKeys) {
  try {
    scenario_with_channel(
        "[channel]\nloss = 2\n[[channel.link]]\nfrom = \"a\"\nto = \"bb\"\ndelay = 3\n");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("channel.toml:16:8: error: 'channel.loss' = 2 is out of range"));
    EXPECT_THAT(e.what(), HasSubstr("channel.toml:19:6: error: 'channel.link.to' = \"bb\" names no "
                                    "robot of the scenario; did you mean 'b'?"));
    EXPECT_THAT(e.what(), HasSubstr("channel.toml:20:1: error: unknown key 'channel.link.delay'"));
  }
}

}  // namespace
