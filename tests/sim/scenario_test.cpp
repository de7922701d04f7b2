// Scenario files: parsing with precise errors, the shipped scenarios, scripted motion, the truth
// and sensor JSON lines, and determinism (same seed, same bytes).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include <csf/sim/scenario.hpp>

namespace {

using csf::sim::parse_scenario_string;
using ::testing::HasSubstr;
using ::testing::Not;

const std::filesystem::path kScenarios = std::filesystem::path(CSF_SOURCE_DIR) / "sim/scenarios";

std::string all_problems(const csf::sim::ParsedScenario& parsed) {
  std::string out;
  for (const auto& p : parsed.problems) out += csf::format_problem(p) + "\n";
  return out;
}

csf::sim::Scenario parse_ok(const std::string& text) {
  auto parsed = parse_scenario_string(text, "test.toml");
  EXPECT_TRUE(parsed.ok()) << all_problems(parsed);
  if (!parsed.ok()) throw std::runtime_error("scenario has problems");
  return *parsed.scenario;
}

std::string run_truth(const csf::sim::Scenario& s, std::uint64_t seed, double seconds,
                      std::string* sensors = nullptr) {
  std::ostringstream truth, sensor_lines;
  csf::sim::RunOptions options;
  options.seed = seed;
  options.seconds = seconds;
  if (sensors != nullptr) options.sensor_lines = &sensor_lines;
  csf::sim::run_scenario(s, options, truth);
  if (sensors != nullptr) *sensors = sensor_lines.str();
  return truth.str();
}

TEST(Scenario, EveryShippedScenarioParsesAndRuns) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".toml") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    const auto parsed = csf::sim::parse_scenario_file(entry.path());
    ASSERT_TRUE(parsed.ok()) << all_problems(parsed);
    EXPECT_FALSE(parsed.scenario->description.empty());
    std::string sensors;
    const std::string truth = run_truth(*parsed.scenario, 1, 1.0, &sensors);
    // t = 0 and ten cycles.
    EXPECT_EQ(std::count(truth.begin(), truth.end(), '\n'), 11);
    EXPECT_EQ(std::count(sensors.begin(), sensors.end(), '\n'),
              10 * static_cast<long>(parsed.scenario->world.robots.size()));
  }
  EXPECT_GE(count, 6);
}

TEST(Scenario, KickOffHasEightRobotsAndSideMountedGoalkeepers) {
  const auto parsed = csf::sim::parse_scenario_file(kScenarios / "kickoff_4v4.toml");
  ASSERT_TRUE(parsed.ok()) << all_problems(parsed);
  const auto& s = *parsed.scenario;
  ASSERT_EQ(s.world.robots.size(), 8u);
  int own = 0;
  for (const auto& r : s.world.robots) own += r.team == csf::sim::Team::own ? 1 : 0;
  EXPECT_EQ(own, 4);
  ASSERT_EQ(s.sensors.mounts.size(), 8u);
  EXPECT_NEAR(s.sensors.mounts[0].theta, std::numbers::pi / 2, 1e-12);  // own-keeper
  EXPECT_NEAR(s.sensors.mounts[1].theta, 0.0, 1e-12);
  EXPECT_NEAR(s.sensors.mounts[4].theta, std::numbers::pi / 2, 1e-12);  // opp-keeper
  EXPECT_EQ(s.world.robots[6].drive, csf::sim::Drive::omnidirectional);
  EXPECT_DOUBLE_EQ(s.channel.latency_ms, 30.0);
}

TEST(Scenario, FalseBallIsResolvedToTheNamedRobot) {
  const auto parsed = csf::sim::parse_scenario_file(kScenarios / "fig7_false_ball.toml");
  ASSERT_TRUE(parsed.ok()) << all_problems(parsed);
  ASSERT_EQ(parsed.scenario->sensors.false_balls.size(), 1u);
  const auto& fb = parsed.scenario->sensors.false_balls[0];
  EXPECT_EQ(fb.robot, 1);  // own-2
  EXPECT_DOUBLE_EQ(fb.position.x(), 0.0);
  EXPECT_DOUBLE_EQ(fb.position.y(), 1.5);
  EXPECT_DOUBLE_EQ(fb.probability, 0.5);
}

TEST(Scenario, SameSeedSameBytesOtherSeedOtherSensors) {
  const auto parsed = csf::sim::parse_scenario_file(kScenarios / "kickoff_4v4.toml");
  ASSERT_TRUE(parsed.ok());
  std::string sensors_a, sensors_b, sensors_c;
  const std::string a = run_truth(*parsed.scenario, 7, 5.0, &sensors_a);
  const std::string b = run_truth(*parsed.scenario, 7, 5.0, &sensors_b);
  const std::string c = run_truth(*parsed.scenario, 8, 5.0, &sensors_c);
  EXPECT_EQ(a, b);
  EXPECT_EQ(sensors_a, sensors_b);
  EXPECT_EQ(a, c);  // the physics does not use the seed
  EXPECT_NE(sensors_a, sensors_c);
}

TEST(Scenario, TruthLinesHaveTheDocumentedShape) {
  const auto s = parse_ok(R"(
duration_s = 0.2
[ball]
position = [1.0, -0.5]
[[robot]]
name = "a"
pose = [-1.0, 0.0, 90.0]
[[robot]]
team = "opponent"
pose = [2.0, 1.0, -90.0]
)");
  const std::string truth = run_truth(s, 1, 0.2);
  std::istringstream lines(truth);
  std::string first;
  std::getline(lines, first);
  EXPECT_EQ(first, R"({"t":0.000,"ball":[1.000000,-0.500000,0.000000,0.000000],"robots":[)"
                   R"({"id":"a","team":0,"pose":[-1.000000,0.000000,1.570796]},)"
                   R"({"id":"opp-1","team":1,"pose":[2.000000,1.000000,-1.570796]}]})");
  std::string line;
  int n = 1;
  while (std::getline(lines, line)) {
    ++n;
    EXPECT_THAT(line, HasSubstr(R"("t":0.)"));
  }
  EXPECT_EQ(n, 3);
}

TEST(Scenario, WaypointScriptReachesItsTarget) {
  const auto s = parse_ok(R"(
duration_s = 8.0
[ball]
position = [3.0, 2.0]
[[robot]]
name = "walker"
pose = [-2.0, -1.0, 0.0]
waypoints = [[0.0, 0.0, 1.0]]
)");
  csf::sim::ScenarioRunner runner(s, 1);
  while (runner.time() < 8.0 - 1e-9) runner.step();
  const auto pose = runner.world().robot(0).pose;
  EXPECT_NEAR(pose.x, 0.0, 0.05);
  EXPECT_NEAR(pose.y, 1.0, 0.05);
}

TEST(Scenario, ScriptedKickMovesTheBall) {
  const auto parsed = csf::sim::parse_scenario_file(kScenarios / "strong_kick.toml");
  ASSERT_TRUE(parsed.ok()) << all_problems(parsed);
  csf::sim::ScenarioRunner runner(*parsed.scenario, 1);
  for (int c = 0; c < 10; ++c) runner.step();  // 1 s: the kick fired at 0.3 s
  const auto ball = runner.world().ball();
  EXPECT_GT(ball.x, -1.0);
  EXPECT_GT(ball.vx, 2.5);  // strong kick: 4 m/s, slowing at 0.4 m/s²
}

TEST(Scenario, SensorLinesHoldLaserBallAndOdometry) {
  const auto parsed = csf::sim::parse_scenario_file(kScenarios / "fig7_false_ball.toml");
  ASSERT_TRUE(parsed.ok());
  std::string sensors;
  run_truth(*parsed.scenario, 3, 0.5, &sensors);
  std::istringstream lines(sensors);
  std::string line;
  int seen = 0, n = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);  // throws on malformed JSON
    ++n;
    EXPECT_EQ(j["laser"]["ranges"].size(), 361u);
    EXPECT_NEAR(j["laser"]["angle_min"].get<double>(), -std::numbers::pi / 2, 1e-6);
    EXPECT_EQ(j["odometry"]["pose"].size(), 3u);
    EXPECT_EQ(j["odometry"]["velocity"].size(), 3u);
    if (j["ball"]["seen"].get<bool>()) {
      ++seen;
      EXPECT_GT(j["ball"]["range"].get<double>(), 0.0);
      EXPECT_GT(j["ball"]["range_variance"].get<double>(), 0.0);
    }
  }
  EXPECT_EQ(n, 5 * 4);
  EXPECT_GT(seen, 0);
  std::istringstream again(sensors);
  std::getline(again, line);
  EXPECT_THAT(line, HasSubstr(R"({"t":0.100,"robot":"own-1","odometry":{"pose":[)"));
}

TEST(Scenario, GoalSensorTableSetsEveryFigure) {
  const auto s = parse_ok(R"([sensors.goals]
heading_sigma_deg = 3
miss_probability = 0.25
)");
  EXPECT_NEAR(s.sensors.goals.heading_sigma, 3.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(s.sensors.goals.miss_probability, 0.25);
  // Without the table the figures are GoalSensorConfig's defaults.
  const auto plain = parse_ok("[sensors.ball]\nmiss_probability = 0.1\n");
  EXPECT_DOUBLE_EQ(plain.sensors.goals.heading_sigma, csf::sim::GoalSensorConfig{}.heading_sigma);
  EXPECT_DOUBLE_EQ(plain.sensors.goals.miss_probability,
                   csf::sim::GoalSensorConfig{}.miss_probability);
}

// The goal sightings in the sensor lines, with the [sensors.goals] figures of the file: exact
// bearings without noise, none at all when every goal is missed.
TEST(Scenario, SensorLinesHoldTheGoalsInView) {
  const std::string robots = R"(
[[robot]]
name = "east"
pose = [-2.0, -1.0, 0.0]
[[robot]]
name = "west"
pose = [2.0, 1.0, 180.0]
[[robot]]
name = "south"
pose = [0.0, 1.0, -90.0]
)";
  const auto exact =
      parse_ok(robots + "[sensors.goals]\nheading_sigma_deg = 0\nmiss_probability = 0\n");
  std::string sensors;
  run_truth(exact, 5, 0.3, &sensors);
  std::istringstream lines(sensors);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    ++n;
    const auto& goals = j["goals"];
    ASSERT_TRUE(goals.is_array()) << line;
    const std::string robot = j["robot"].get<std::string>();
    if (robot == "south") {
      // Facing −y with a 90° camera: both goals lie ≈ 78° off the heading, out of view.
      EXPECT_TRUE(goals.empty()) << line;
      continue;
    }
    ASSERT_EQ(goals.size(), 1u) << line;
    // east looks at the blue goal at +x (goal-line centre (4.5, 0)), west at the yellow one at
    // −x; each sees its goal 6.5 m ahead and 1 m to the left.
    EXPECT_EQ(goals[0]["colour"], robot == "east" ? "blue" : "yellow") << line;
    EXPECT_NEAR(goals[0]["bearing"].get<double>(), std::atan2(1.0, 6.5), 1e-6) << line;
    EXPECT_DOUBLE_EQ(goals[0]["bearing_variance"].get<double>(), 0.0);
  }
  EXPECT_EQ(n, 3 * 3);
  EXPECT_THAT(sensors, HasSubstr(R"("goals":[{"colour":"blue","bearing":0.152649,)"
                                 R"("bearing_variance":0.000000000}],"laser":)"));

  const auto blind = parse_ok(robots + "[sensors.goals]\nmiss_probability = 1\n");
  run_truth(blind, 5, 0.3, &sensors);
  EXPECT_THAT(sensors, Not(HasSubstr(R"("colour")")));
  EXPECT_THAT(sensors, HasSubstr(R"("goals":[],"laser":)"));
}

TEST(ScenarioReferee, TenSecondRuleScenarioRecordsOneViolationForTheFieldPlayer) {
  const auto parsed = csf::sim::parse_scenario_file(kScenarios / "penalty_area_10s.toml");
  ASSERT_TRUE(parsed.ok()) << all_problems(parsed);
  ASSERT_TRUE(parsed.scenario->referee.has_value());
  EXPECT_EQ(parsed.scenario->referee->config.goalkeepers, std::vector<int>{0});
  std::ostringstream truth;
  csf::sim::RunOptions options;
  const auto result = csf::sim::run_scenario(*parsed.scenario, options, truth);
  int violations = 0;
  for (const auto& e : result.events) {
    if (e.kind != csf::sim::EventKind::penalty_area_violation) continue;
    ++violations;
    EXPECT_EQ(e.robot, 1);  // own-2, never the goalkeeper
    EXPECT_GT(e.t_s, 10.0);
    EXPECT_LT(e.t_s, 15.0);
    EXPECT_THAT(csf::sim::event_line(e),
                HasSubstr(R"("event":"penalty_area_violation","team":"own","robot":1,)"));
  }
  EXPECT_EQ(violations, 1);
  ASSERT_TRUE(result.score.has_value());
  EXPECT_EQ(*result.score, (csf::sim::Score{0, 0}));
}

TEST(ScenarioReferee, KickOffStartPlacesEveryone) {
  const auto s = parse_ok(R"(
[ball]
position = [2.0, 2.0]
[[robot]]
pose = [3.0, 1.0, 0.0]
[[robot]]
team = "opponent"
pose = [-3.0, 1.0, 0.0]
[referee]
start = "kick_off_opponent"
)");
  csf::sim::ScenarioRunner runner(s, 1);
  EXPECT_LT(runner.world().robot(0).pose.x, 0.0);  // own half: -x
  EXPECT_GT(runner.world().robot(1).pose.x, 0.0);
  EXPECT_NEAR(runner.world().ball().x, 0.0, 1e-9);
  EXPECT_NEAR(runner.world().ball().y, 0.0, 1e-9);
  const auto events = runner.take_new_events();
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().kind, csf::sim::EventKind::kick_off);
  EXPECT_EQ(events.front().team, csf::sim::Team::opponent);
}

TEST(ScenarioReferee, BallOutOnThePoleField) {
  const auto parsed = csf::sim::parse_scenario_file(kScenarios / "poles_2002.toml");
  ASSERT_TRUE(parsed.ok()) << all_problems(parsed);
  std::ostringstream truth;
  const auto result = csf::sim::run_scenario(*parsed.scenario, {}, truth);
  bool out = false;
  for (const auto& e : result.events) out = out || e.kind == csf::sim::EventKind::ball_out;
  EXPECT_TRUE(out);
  const auto& ball = result.states.back().ball;
  EXPECT_LT(std::abs(ball.y), 2.5);  // back inside the lines
}

TEST(ScenarioErrors, BadRefereeFigures) {
  auto parsed = parse_scenario_string(R"([referee]
start = "kick_of_own"
half_duration_s = -5
)",
                                      "ref.toml");
  ASSERT_FALSE(parsed.ok());
  const std::string text = all_problems(parsed);
  EXPECT_THAT(text,
              HasSubstr("ref.toml:2:9: error: 'referee.start' = \"kick_of_own\" is not allowed"));
  EXPECT_THAT(text, HasSubstr("did you mean 'kick_off_own'?"));
  auto negative = parse_scenario_string("[referee]\nhalf_duration_s = -5\n", "ref.toml");
  ASSERT_FALSE(negative.ok());
  EXPECT_THAT(all_problems(negative),
              HasSubstr("ref.toml:2:19: error: referee.half_duration_s = -5"));
}

// ---- errors: every problem at its file, line and column --------------------------------------

TEST(ScenarioErrors, UnknownKeysWithSuggestion) {
  auto parsed = parse_scenario_string(R"(
duraton_s = 3
[[robot]]
pose = [0.0, 1.0, 0.0]
max_sped = 2.0
)",
                                      "bad.toml");
  ASSERT_FALSE(parsed.ok());
  const std::string text = all_problems(parsed);
  EXPECT_THAT(
      text, HasSubstr("bad.toml:2:1: error: unknown key 'duraton_s'; did you mean 'duration_s'?"));
  EXPECT_THAT(
      text,
      HasSubstr("bad.toml:5:1: error: unknown key 'robot.max_sped'; did you mean 'max_speed'?"));
}

TEST(ScenarioErrors, RobotOutsideTheField) {
  auto parsed = parse_scenario_string(R"([[robot]]
name = "lost"
pose = [7.0, 0.0, 0.0]
)",
                                      "out.toml");
  ASSERT_FALSE(parsed.ok());
  ASSERT_EQ(parsed.problems.size(), 1u);
  EXPECT_EQ(parsed.problems[0].where.file, "out.toml");
  EXPECT_EQ(parsed.problems[0].where.line, 3);
  EXPECT_THAT(parsed.problems[0].message, HasSubstr("lost"));
  EXPECT_THAT(parsed.problems[0].message, HasSubstr("outside"));
}

TEST(ScenarioErrors, OverlappingRobots) {
  auto parsed = parse_scenario_string(R"([[robot]]
name = "a"
pose = [0.0, 1.0, 0.0]
[[robot]]
name = "b"
pose = [0.2, 1.1, 0.0]
)",
                                      "overlap.toml");
  ASSERT_FALSE(parsed.ok());
  ASSERT_EQ(parsed.problems.size(), 1u);
  EXPECT_EQ(parsed.problems[0].where.line, 6);
  EXPECT_THAT(parsed.problems[0].message, HasSubstr("overlaps"));
}

TEST(ScenarioErrors, BadSensorFiguresAndFalseBallRobot) {
  auto parsed = parse_scenario_string(R"([[robot]]
name = "own-2"
pose = [0.0, 1.0, 0.0]
[sensors.laser]
beams = 1
[sensors.ball]
miss_probability = 1.5
[sensors.odometry]
drift = 0.1
[faults]
false_ball = { robot = "own-3", position = [0.0, 1.5] }
)",
                                      "sensors.toml");
  ASSERT_FALSE(parsed.ok());
  const std::string text = all_problems(parsed);
  EXPECT_THAT(text,
              HasSubstr("sensors.toml:5:9: error: 'sensors.laser.beams' = 1 is out of range"));
  EXPECT_THAT(text, HasSubstr("sensors.toml:7:20: error: 'sensors.ball.miss_probability' = 1.5"));
  EXPECT_THAT(text, HasSubstr("sensors.toml:9:1: error: unknown key 'sensors.odometry.drift'"));
  EXPECT_THAT(text, HasSubstr("names no robot of the scenario; did you mean 'own-2'?"));
}

TEST(ScenarioErrors, BadGoalSensorFigures) {
  auto parsed = parse_scenario_string(R"([sensors.goals]
heading_sigma_deg = "two"
miss_probability = 1.5
fov_deg = 90.0
miss_probabilty = 0.1
)",
                                      "goals.toml");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.problems.size(), 4u) << all_problems(parsed);
  const std::string text = all_problems(parsed);
  EXPECT_THAT(
      text,
      HasSubstr("goals.toml:2:21: error: 'sensors.goals.heading_sigma_deg' must be a number"));
  EXPECT_THAT(text, HasSubstr("goals.toml:3:20: error: 'sensors.goals.miss_probability' = 1.5 is "
                              "out of range; allowed: [0, 1]"));
  EXPECT_THAT(text, HasSubstr("goals.toml:4:1: error: unknown key 'sensors.goals.fov_deg'"));
  EXPECT_THAT(text, HasSubstr("known keys: heading_sigma_deg, miss_probability"));
  EXPECT_THAT(text, HasSubstr("goals.toml:5:1: error: unknown key 'sensors.goals.miss_probabilty'; "
                              "did you mean 'miss_probability'?"));

  auto range = parse_scenario_string("[sensors.goals]\nheading_sigma_deg = -1\n", "goals.toml");
  ASSERT_FALSE(range.ok());
  EXPECT_THAT(all_problems(range), HasSubstr("goals.toml:2:21: error: "
                                             "'sensors.goals.heading_sigma_deg' = -1 is out of "
                                             "range; allowed: [0, 180]"));
  auto not_a_table = parse_scenario_string("[sensors]\ngoals = 2\n", "goals.toml");
  ASSERT_FALSE(not_a_table.ok());
  EXPECT_THAT(all_problems(not_a_table),
              HasSubstr("goals.toml:2:9: error: 'sensors.goals' must be a table"));
}

TEST(ScenarioErrors, SyntaxErrorAndWrongTypes) {
  auto syntax = parse_scenario_string("[ball\nposition = [0, 0]\n", "syntax.toml");
  ASSERT_FALSE(syntax.ok());
  EXPECT_THAT(all_problems(syntax), HasSubstr("syntax.toml:1:"));
  EXPECT_THAT(all_problems(syntax), HasSubstr("TOML syntax error"));

  auto types = parse_scenario_string(R"(duration_s = "long"
[[robot]]
pose = [0.0, 1.0]
kind = "goalkeper"
)",
                                     "types.toml");
  ASSERT_FALSE(types.ok());
  const std::string text = all_problems(types);
  EXPECT_THAT(text, HasSubstr("types.toml:1:14: error: 'duration_s' must be a number"));
  EXPECT_THAT(text, HasSubstr("types.toml:3:8: error: 'robot.pose' must be an array of 3"));
  EXPECT_THAT(text, HasSubstr("did you mean 'goalkeeper'?"));
}

TEST(ScenarioErrors, MissingFileIsAnIoError) {
  try {
    csf::sim::parse_scenario_file("/nonexistent/scenario.toml");
    FAIL() << "expected an error";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::io);
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/scenario.toml"));
  }
}

}  // namespace
