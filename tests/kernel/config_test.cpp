// TOML configuration: parsed values, and every problem with file:line:column.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <csf/config.hpp>
#include <csf/log.hpp>

#include "kernel/test_components.hpp"

namespace {

using testing::HasSubstr;

csf::ParsedConfig parse(const std::string& text) {
  return csf::parse_config_string(text, "team.toml", "/etc/csf");
}

std::vector<std::string> messages(const std::vector<csf::ConfigProblem>& problems) {
  std::vector<std::string> out;
  for (const auto& p : problems) out.push_back(csf::format_problem(p));
  return out;
}

TEST(Config, ParsesKernelPluginsTransportAndPlayers) {
  const std::string text = R"(
[kernel]
cycle_period_ms = 50
clock = "wall"
seed = 42

[logging]
level = "debug"

[plugins]
path = ["plugins", "/abs/plugins"]

[transport]
latency_ms = 12.5
jitter_ms = 3
loss = 0.05

[[transport.link]]
from = 2
to = 3
loss = 0.5

[players.keeper]
number = 1
components = ["MakeAlpha"]
skills = ["RecordingSkill"]
inputs = ["csf.model.SkillSelection"]

[players.keeper.params.RecordingSkill]
speed = 1.5
fail = false
)";
  const auto parsed = parse(text);
  ASSERT_TRUE(parsed.ok()) << messages(parsed.problems)[0];
  const auto& c = parsed.config;
  EXPECT_EQ(c.cycle_period, std::chrono::milliseconds(50));
  EXPECT_TRUE(c.wall_clock);
  EXPECT_EQ(c.seed, 42u);
  EXPECT_EQ(c.log_level, "debug");
  ASSERT_EQ(c.plugin_path.size(), 2u);
  EXPECT_EQ(c.plugin_path[0], "/etc/csf/plugins");  // relative to the file
  EXPECT_EQ(c.plugin_path[1], "/abs/plugins");
  EXPECT_EQ(c.default_link.latency, std::chrono::microseconds(12500));
  EXPECT_EQ(c.default_link.jitter, std::chrono::milliseconds(3));
  EXPECT_DOUBLE_EQ(c.default_link.loss, 0.05);
  ASSERT_EQ(c.links.size(), 1u);
  EXPECT_EQ(c.links[0].from.player, 2);
  EXPECT_DOUBLE_EQ(c.links[0].model.loss, 0.5);
  EXPECT_EQ(c.links[0].model.latency, std::chrono::microseconds(12500));  // inherited
  ASSERT_EQ(c.players.size(), 1u);
  const auto& keeper = c.players[0].setup;
  EXPECT_EQ(keeper.name, "keeper");
  ASSERT_EQ(keeper.skills.size(), 1u);
  ASSERT_EQ(keeper.skills[0].parameters.size(), 2u);
  const auto& speed = keeper.skills[0].parameters[0].name == "speed"
                          ? keeper.skills[0].parameters[0]
                          : keeper.skills[0].parameters[1];
  EXPECT_EQ(speed.name, "speed");
  EXPECT_EQ(std::get<double>(speed.value), 1.5);
  // The location is the value's: line of "speed = 1.5", column 9.
  const auto line = std::count(text.begin(), text.begin() + text.find("speed = 1.5"), '\n') + 1;
  EXPECT_EQ(speed.where.line, line);
  EXPECT_EQ(speed.where.column, 9);
}

TEST(Config, SyntaxErrorHasLineAndColumn) {
  const auto parsed = parse("[kernel]\ncycle_period_ms = = 3\n");
  ASSERT_EQ(parsed.problems.size(), 1u);
  EXPECT_EQ(parsed.problems[0].where.line, 2);
  EXPECT_GT(parsed.problems[0].where.column, 0);
  EXPECT_THAT(csf::format_problem(parsed.problems[0]), HasSubstr("team.toml:2:"));
  EXPECT_THAT(parsed.problems[0].message, HasSubstr("TOML syntax error"));
}

TEST(Config, UnknownKeysWrongTypesAndRangesAreAllReported) {
  const auto parsed = parse(R"([kernel]
cycle_period = 100
clock = "sundial"
[transport]
loss = 1.5
[logging]
level = "loud"
[players.a]
components = "MakeAlpha"
)");
  const auto m = messages(parsed.problems);
  ASSERT_EQ(m.size(), 5u);
  EXPECT_EQ(m[0],
            "team.toml:2:1: error: unknown key 'kernel.cycle_period'; did you mean "
            "'cycle_period_ms'?; known keys: cycle_period_ms, clock, seed");
  EXPECT_EQ(m[1],
            "team.toml:3:9: error: 'kernel.clock' = \"sundial\" is not allowed; allowed: one "
            "of {simulated, wall}");
  EXPECT_THAT(m[2], HasSubstr("team.toml:7:9: error: unknown log level 'loud'"));
  EXPECT_EQ(m[3], "team.toml:5:8: error: 'transport.loss' = 1.5 is out of range; allowed: [0, 1]");
  EXPECT_EQ(m[4], "team.toml:9:14: error: 'players.a.components' must be an array of strings");
}

TEST(Config, ParamsForAComponentThePlayerDoesNotHaveAreReported) {
  const auto parsed =
      parse("[players.a]\ncomponents = [\"MakeAlpha\"]\n[players.a.params.MakeAlfa]\nx = 1\n");
  ASSERT_EQ(parsed.problems.size(), 1u);
  EXPECT_THAT(
      parsed.problems[0].message,
      HasSubstr(
          "'MakeAlfa' is not in this player's components or skills; did you mean 'MakeAlpha'?"));
}

TEST(Config, CheckFindsUnknownComponentsBadParametersAndScheduleProblems) {
  csf::ComponentRegistry registry;
  kernel_test::register_all(registry);
  const auto parsed = parse(R"([players.a]
components = ["MakeAlpha", "AlphaToBeta"]
skills = ["RecordingSkill"]
inputs = ["csf.model.SkillSelection"]
[players.a.params.RecordingSkill]
speed = 3.0
spede = 1.0
[players.b]
components = ["AlphaToBeta"]
[players.c]
components = ["MakeAlpa"]
)");
  ASSERT_TRUE(parsed.ok()) << messages(parsed.problems)[0];
  const auto m = messages(csf::check_config(parsed.config, registry));
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0],
            "team.toml:6:9: error: RecordingSkill: parameter 'speed' = 3 is out of range; "
            "allowed: [0, 2] m/s");
  EXPECT_THAT(m[1], HasSubstr("team.toml:7:9: error: RecordingSkill: unknown parameter 'spede'; "
                              "did you mean 'speed'?"));
  EXPECT_EQ(m[2],
            "team.toml:8:1: error: player 'b': component 'AlphaToBeta' requires 'test.Alpha', "
            "which no component provides");
  EXPECT_EQ(
      m[3],
      "team.toml:10:1: error: player 'c': unknown component 'MakeAlpa'; did you mean 'MakeAlpha'?");
}

TEST(Config, LoggingLevelIsAppliedToTheCsfLogger) {
  const auto parsed = parse("[logging]\nlevel = \"error\"\n");
  ASSERT_TRUE(parsed.ok());
  const auto before = csf::log::get().level();
  csf::apply_logging(parsed.config);
  EXPECT_EQ(csf::log::get().level(), spdlog::level::err);
  csf::log::set_level(before);
}

TEST(Config, AMissingFileIsAnIoError) {
  try {
    csf::parse_config_file("/nonexistent/team.toml");
    FAIL();
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::io);
    EXPECT_EQ(std::string(e.what()), "/nonexistent/team.toml: cannot open configuration file");
  }
}

TEST(Config, TheShippedExampleConfigurationParses) {
  const auto parsed =
      csf::parse_config_file(std::string(CSF_TEST_SOURCE_DIR) + "/../examples/config/hello.toml");
  EXPECT_TRUE(parsed.ok()) << (parsed.ok() ? "" : csf::format_problem(parsed.problems[0]));
}

}  // namespace
