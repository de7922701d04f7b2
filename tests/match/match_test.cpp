// A whole match through csf::match: CS Freiburg with the full plugin stack against the rushers,
// refereed; its log written as it runs and read back (also after a kill); the report's figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>

#include <csf/error.hpp>
#include <csf/match/match.hpp>
#include <csf/match/match_config.hpp>
#include <csf/match/match_log.hpp>
#include <csf/match/report.hpp>
#include <vector>

#include "match/synthetic_log.hpp"

namespace {

namespace fs = std::filesystem;
using csf::match::Match;
using csf::match::MatchOptions;

MatchOptions short_match(double seconds) {
  MatchOptions o;
  o.seed = 5;
  // A bound on the planner's iterations, not its 5 ms of wall time: the same match on any
  // machine and in any build (the sanitizers' build is several times slower), so that what the
  // tests below assert of the play is decided once, not by the CPU.
  o.plan_iterations = 100;
  o.half_seconds = seconds;
  o.halves = 1;
  o.networks = CSF_NETWORKS_DIR;
  o.plugin_dirs = {CSF_BUILD_PLUGIN_DIR};
  return o;
}

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() /
         (name + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
}

// A 20 s match's log for the tests that only read it; per test (ctest runs them in parallel
// processes), once per process.
const fs::path& played_log() {
  static const fs::path log = [] {
    const fs::path file = temp_file("csf_match_test_played.log");
    Match m(short_match(20.0));
    csf::match::MatchLog writer(file, m);
    double wall = 0.0;
    while (m.step()) writer.cycle(m, wall += 0.01);
    writer.cycle(m, wall += 0.01);
    writer.finish(m, wall);
    return file;
  }();
  return log;
}

TEST(Match, PlaysRefereedWithEveryPlayerRunningTheWholeStack) {
  Match m(short_match(20.0));
  long cycles = 0, distinct_roles = 0, modules_seen = 0;
  while (m.step()) {
    ++cycles;
    ASSERT_EQ(m.players().size(), 4u);
    EXPECT_EQ(m.players()[0].role, "goalkeeper");
    std::set<std::string> roles;
    for (std::size_t i = 1; i < 4; ++i) roles.insert(m.players()[i].role);
    distinct_roles += roles.size() == 3 && !roles.contains("none");
    for (const auto& p : m.players()) modules_seen += !p.module.empty();
  }
  EXPECT_EQ(cycles, 199);  // 20 s at 100 ms, the last step reports the end
  EXPECT_TRUE(m.finished());
  EXPECT_EQ(m.failures(), 0u) << (m.first_failures().empty() ? "" : m.first_failures().front());
  EXPECT_GT(distinct_roles, cycles * 9 / 10);    // field roles unique almost always
  EXPECT_GT(modules_seen, cycles * 4 * 9 / 10);  // every player runs a module nearly always
  EXPECT_GE(m.ball_filter().observations, 50u);
  EXPECT_FALSE(m.events().empty());  // at least the kick-off
}

TEST(MatchLog, HasAHeaderOneLinePerCycleAndASummary) {
  const auto log = csf::match::read_match_log(played_log());
  EXPECT_EQ(log.header.at("format"), "csf-match-log");
  EXPECT_EQ(log.header.at("seed"), 5);
  // The options that decide the play: the defaults against the rushers, and short_match's
  // planner bound.
  EXPECT_EQ(log.header.at("bump_defense"), false);
  EXPECT_EQ(log.header.at("opponent_heading_tactics"), false);
  EXPECT_EQ(log.header.at("plan_iterations"), 100);  // short_match's
  EXPECT_EQ(log.header.at("rushers").at("perception"), "camera");
  EXPECT_DOUBLE_EQ(log.header.at("rushers").at("camera_fov_deg").get<double>(), 90.0);
  EXPECT_DOUBLE_EQ(log.header.at("rushers").at("camera_range").get<double>(), 5.0);
  EXPECT_FALSE(log.header.at("rushers").at("charge").get<bool>());
  EXPECT_DOUBLE_EQ(log.header.at("rushers").at("speed").get<double>(), 1.5);
  EXPECT_EQ(log.cycles.size(), 200u);
  ASSERT_TRUE(log.summary.has_value());
  EXPECT_FALSE(log.truncated);
  const auto& c = log.cycles.at(100);
  EXPECT_EQ(c.at("cycle"), 100);
  EXPECT_NEAR(c.at("t").get<double>(), 10.0, 1e-9);
  ASSERT_EQ(c.at("players").size(), 4u);
  for (const char* key :
       {"truth", "pose", "localized", "ball", "role", "utility", "module", "activation"}) {
    EXPECT_TRUE(c.at("players")[1].contains(key)) << key;
  }
  for (const char* key : {"ball", "opponents", "global_ball", "score", "ball_filter", "events"}) {
    EXPECT_TRUE(c.contains(key)) << key;
  }
  // Rushers have no players to record: the key is left out, the line is as before.
  for (const auto& cycle : log.cycles) ASSERT_FALSE(cycle.contains("opponent_players"));
}

TEST(MatchLog, StaysReadableWhenTheMatchIsKilledMidLine) {
  const fs::path cut = temp_file("csf_cut.log");
  {
    std::ifstream in(played_log());
    std::ofstream out(cut);
    std::string line;
    for (int k = 0; k < 51 && std::getline(in, line); ++k) out << line << '\n';
    std::getline(in, line);
    out << line.substr(0, line.size() / 2);  // killed while writing cycle 50
  }
  const auto log = csf::match::read_match_log(cut);
  EXPECT_TRUE(log.truncated);
  EXPECT_EQ(log.cycles.size(), 50u);
  EXPECT_FALSE(log.summary.has_value());
  const auto report = csf::match::compute_report(log);
  EXPECT_NEAR(report.duration_s, 5.0, 1e-9);
  EXPECT_TRUE(report.truncated);
  fs::remove(cut);
}

TEST(Report, CountsTheTenSecondViolationsOfEachTeam) {
  // The hand-written log with one violation by CS Freiburg (cycle 5) and two by the opponent.
  const fs::path file = temp_file("csf_violations.log");
  synthetic_log::write(file);
  std::vector<nlohmann::json> lines;
  {
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  }
  const auto violation = [](const char* team) {
    return nlohmann::json{
        {"t", 0.5}, {"kind", "penalty_area_violation"}, {"team", team}, {"text", "10-second rule"}};
  };
  lines[1 + 5]["events"].push_back(violation("own"));
  lines[1 + 6]["events"].push_back(violation("opponent"));
  lines[1 + 7]["events"].push_back(violation("opponent"));
  {
    std::ofstream out(file, std::ios::trunc);
    for (const auto& j : lines) out << j.dump() << '\n';
  }
  const auto report = csf::match::compute_report(csf::match::read_match_log(file));
  EXPECT_EQ(report.own_penalty_violations, 1);
  EXPECT_EQ(report.opponent_penalty_violations, 2);
  const auto json = csf::match::to_json(report);
  EXPECT_EQ(json.at("own_penalty_area_violations"), 1);
  EXPECT_EQ(json.at("opponent_penalty_area_violations"), 2);
  EXPECT_NE(csf::match::to_text(report).find("by CS Freiburg: 1, by the opponent: 2"),
            std::string::npos);
  fs::remove(file);
}

TEST(Report, NamesTheOpponentFromTheHeaderAndCopesWithOldOrOddHeaders) {
  auto log = csf::match::read_match_log(played_log());
  log.header["rushers"]["perception"] = "omniscient";
  EXPECT_EQ(csf::match::compute_report(log).against, "rushers (omniscient; 1.5 m/s)");
  log.header["rushers"]["charge"] = true;  // `rusher_charge = true`: a different opponent
  EXPECT_EQ(csf::match::compute_report(log).against, "rushers (omniscient; 1.5 m/s, charging)");
  log.header["rushers"].erase("charge");  // a log from before the key existed: not known
  EXPECT_EQ(csf::match::compute_report(log).against, "rushers (omniscient; 1.5 m/s)");
  log.header.erase("rushers");  // a log from before the key existed
  EXPECT_EQ(csf::match::compute_report(log).against, "rushers");
  log.header["opponent"] = 7;  // the wrong type: not worth refusing the log for
  EXPECT_EQ(csf::match::compute_report(log).against, "opponent");
}

TEST(MatchLog, AFileThatIsNotAMatchLogIsRefusedWithItsLine) {
  const fs::path bad = temp_file("csf_bad.log");
  std::ofstream(bad) << "{\"format\": \"something-else\"}\n";
  EXPECT_THROW(csf::match::read_match_log(bad), csf::Error);
  std::ofstream(bad) << "{\"format\": \"csf-match-log\", \"version\": 1}\nnot json\n{}\n";
  try {
    csf::match::read_match_log(bad);
    FAIL() << "read";
  } catch (const csf::Error& e) {
    EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(csf::match::read_match_log(bad.string() + ".missing"), csf::Error);
  fs::remove(bad);
}

TEST(Report, ComputesTheTablesFromTheLog) {
  const auto report = csf::match::compute_report(csf::match::read_match_log(played_log()));
  EXPECT_NEAR(report.duration_s, 20.0, 1e-9);
  EXPECT_NEAR(report.realtime_factor, 20.0 / 2.0, 1e-6);  // the test wrote 0.01 s per cycle
  for (const char* role : {"active", "strategic", "support"}) {
    ASSERT_TRUE(report.roles.contains(role)) << role;
    EXPECT_GT(report.roles.at(role).kept_mean_s, 0.0) << role;
  }
  // Each role's module shares add up to 100 %.
  for (const auto& [role, modules] : report.skills) {
    double sum = 0.0;
    for (const auto& [m, p] : modules) sum += p;
    EXPECT_NEAR(sum, 100.0, 1e-6) << role;
  }
  EXPECT_TRUE(report.skills.contains("goalkeeper"));
  EXPECT_LT(report.mean_error_m, 0.1);
  const auto json = csf::match::to_json(report);
  for (const char* key : {"score", "roles", "skills", "ball_filter", "localization", "duration_s",
                          "realtime_factor"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_TRUE(json.at("score").contains("own"));
  EXPECT_TRUE(json.at("roles").at("active").contains("not_unique_per_change_s"));
  EXPECT_TRUE(json.at("ball_filter").contains("rejected_percent"));
  EXPECT_TRUE(json.at("localization").contains("mean_error_deg"));
  EXPECT_FALSE(report.opponent.has_value());
  EXPECT_FALSE(json.contains("opponent"));  // no second CS Freiburg team in a rushers' log
  // The header says who the opponent was, and the report repeats it.
  EXPECT_EQ(report.against, "rushers (camera 90°, 5 m; 1.5 m/s)");
  EXPECT_EQ(json.at("against"), report.against);
  EXPECT_NE(csf::match::to_text(report).find("(CS Freiburg : rushers (camera 90°, 5 m; 1.5 m/s))"),
            std::string::npos);
}

// CS Freiburg against a second CS Freiburg team (robots 4–7, the mirrored field frame): both
// run the whole stack without a failure, both localize in their own frames (their world models'
// poses, turned back into the world's frame, match the truth), both go for the ball and both
// goalkeepers keep to their own goals. LineLocalization uses only the odometry's increments and
// no goal colours; Monte-Carlo localization weighs the goals' colours, so a wrong mirror of
// the goal sensor shows there. The log records the second team's players beside the own ones,
// in the world's frame, and the report gives its figures.
class FreiburgAgainstFreiburg
    : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(FreiburgAgainstFreiburg, BothTeamsPlayInTheirOwnFrames) {
  MatchOptions o = short_match(25.0);
  o.opponent = "freiburg";
  o.field = GetParam().first;
  o.localization = GetParam().second;
  Match m(o);
  // Not temp_file(): a parameterized test's name has a '/'.
  const fs::path log_file =
      fs::temp_directory_path() /
      (std::string("csf_freiburg_against_") + GetParam().first + "_" + GetParam().second + ".log");
  csf::match::MatchLog writer(log_file, m);
  double wall = 0.0;
  const Eigen::Vector2d own_goal(-4.5, 0.0), other_goal(4.5, 0.0);
  double own_closest = 1e9, other_closest = 1e9, own_keeper_off = 0.0, other_keeper_off = 0.0;
  long cycles = 0, own_localized = 0, other_localized = 0, other_roles_unique = 0;
  while (m.step()) {
    ++cycles;
    writer.cycle(m, wall += 0.01);
    ASSERT_EQ(m.players().size(), 4u);
    ASSERT_EQ(m.opponent_players().size(), 4u);
    const auto truth = m.true_opponents();
    ASSERT_EQ(truth.size(), 4u);
    const Eigen::Vector2d ball = m.true_ball();
    for (int i = 0; i < 4; ++i) {
      const auto& own = m.players()[static_cast<std::size_t>(i)];
      const auto& other = m.opponent_players()[static_cast<std::size_t>(i)];
      // The log's opponents are the true world poses, the same as the second team's truth.
      EXPECT_EQ(other.truth.x, truth[static_cast<std::size_t>(i)].x);
      own_closest = std::min(own_closest, (own.truth.position() - ball).norm());
      other_closest = std::min(other_closest, (other.truth.position() - ball).norm());
      own_localized +=
          own.localized && (own.believed.position() - own.truth.position()).norm() < 0.3;
      other_localized +=
          other.localized && (other.believed.position() - other.truth.position()).norm() < 0.3;
    }
    EXPECT_EQ(m.players()[0].role, "goalkeeper");
    EXPECT_EQ(m.opponent_players()[0].role, "goalkeeper");
    std::set<std::string> roles;
    for (std::size_t i = 1; i < 4; ++i) roles.insert(m.opponent_players()[i].role);
    other_roles_unique += roles.size() == 3 && !roles.contains("none");
    own_keeper_off = std::max(own_keeper_off, (m.players()[0].truth.position() - own_goal).norm());
    other_keeper_off = std::max(other_keeper_off, (truth[0].position() - other_goal).norm());
  }
  EXPECT_EQ(cycles, 249);
  EXPECT_EQ(m.failures(), 0u) << (m.first_failures().empty() ? "" : m.first_failures().front());
  EXPECT_LT(own_closest, 0.5);
  EXPECT_LT(other_closest, 0.5);
  // Nearly always within 0.3 m of the truth (a wrong mirror puts a player metres off).
  EXPECT_GT(own_localized, cycles * 4 * 3 / 4);
  EXPECT_GT(other_localized, cycles * 4 * 3 / 4);
  // Unique roles nearly always. Not 90 %: on the 2002 field the own kick-off sends the ball into
  // the second team's half, where it sticks by their goal and is dropped at (-2.25, 1.25) after
  // 19 s; their players have not all seen it there yet, rate their utilities on different
  // balls, and two of them hold the same role for most of the last 4 s (84 % unique).
  EXPECT_GT(other_roles_unique, cycles * 4 / 5);
  EXPECT_LT(own_keeper_off, 1.8);
  EXPECT_LT(other_keeper_off, 1.8);

  writer.cycle(m, wall += 0.01);
  writer.finish(m, wall);
  const auto log = csf::match::read_match_log(log_file);
  ASSERT_EQ(log.cycles.size(), 250u);
  for (const auto& c : log.cycles) {
    const auto& records = c.at("opponent_players");
    ASSERT_EQ(records.size(), 4u) << c.at("cycle");
    for (int i = 0; i < 4; ++i) {
      const auto& p = records[static_cast<std::size_t>(i)];
      EXPECT_EQ(p.at("number"), i + 1);
      // World frame: the truth is the opponent's true pose, logged beside it.
      EXPECT_EQ(p.at("truth"), c.at("opponents")[static_cast<std::size_t>(i)]);
      for (const char* key :
           {"pose", "localized", "ball", "role", "utility", "module", "activation"}) {
        EXPECT_TRUE(p.contains(key)) << key;
      }
    }
    EXPECT_EQ(records[0].at("role"), "goalkeeper");
  }
  const auto report = csf::match::compute_report(log);
  ASSERT_TRUE(report.opponent.has_value());
  for (const char* role : {"active", "strategic", "support"}) {
    ASSERT_TRUE(report.opponent->roles.contains(role)) << role;
    EXPECT_GT(report.opponent->roles.at(role).kept_mean_s, 0.0) << role;
  }
  for (const char* role : {"goalkeeper", "active", "strategic", "support"}) {
    ASSERT_TRUE(report.opponent->skills.contains(role)) << role;
    double sum = 0.0;
    for (const auto& [module, percent] : report.opponent->skills.at(role)) sum += percent;
    EXPECT_NEAR(sum, 100.0, 1e-6) << role;
  }
  // Mirrored back into the world's frame (a wrong frame would put it metres off).
  EXPECT_GT(report.opponent->mean_error_m, 0.0);
  EXPECT_LT(report.opponent->mean_error_m, 0.3);
  const auto json = csf::match::to_json(report);
  ASSERT_TRUE(json.contains("opponent"));
  for (const char* key : {"roles", "skills", "localization"}) {
    EXPECT_TRUE(json.at("opponent").contains(key)) << key;
  }
  fs::remove(log_file);
}

INSTANTIATE_TEST_SUITE_P(Match, FreiburgAgainstFreiburg,
                         ::testing::Values(std::pair{"2001", "LineLocalization"},
                                           std::pair{"2002", "MonteCarloLocalization"}),
                         [](const auto& p) { return std::string("field_") + p.param.first; });

TEST(MatchOptions, BadOptionsAreRefusedNamingThem) {
  MatchOptions o = short_match(10.0);
  o.opponent = "martians";
  try {
    Match m(o);
    FAIL() << "built";
  } catch (const csf::Error& e) {
    EXPECT_NE(std::string(e.what()).find("martians"), std::string::npos);
  }
  o = short_match(10.0);
  o.networks = "/nonexistent";
  EXPECT_THROW(Match{o}, csf::Error);
  o = short_match(10.0);
  o.rusher_perception = "telepathy";
  try {
    Match m(o);
    FAIL() << "built";
  } catch (const csf::Error& e) {
    EXPECT_NE(std::string(e.what()).find("telepathy"), std::string::npos) << e.what();
  }
  o = short_match(10.0);
  o.rusher_camera_fov_deg = 0.0;
  EXPECT_THROW(Match{o}, csf::Error);
  o = short_match(10.0);
  o.fields = "/nonexistent";  // RoleUtilities cannot read its field files
  EXPECT_THROW(Match{o}, csf::Error);
}

TEST(MatchOptions, TheKeepersHeadingTacticsAreOffAgainstTheRushersUnlessSet) {
  MatchOptions o;
  EXPECT_FALSE(o.heading_tactics());  // the rushers push the ball more than they kick it
  o.opponent = "freiburg";
  EXPECT_TRUE(o.heading_tactics());
  o.opponent = "rushers";
  o.opponent_heading_tactics = true;
  EXPECT_TRUE(o.heading_tactics());
  o.opponent = "freiburg";
  o.opponent_heading_tactics = false;
  EXPECT_FALSE(o.heading_tactics());
}

TEST(MatchOptions, BumpShootDefenseIsOffAgainstTheRushersUnlessSet) {
  MatchOptions o;
  EXPECT_FALSE(o.bump_defense_on());  // it costs more goals than it saves against them
  o.opponent = "freiburg";
  EXPECT_TRUE(o.bump_defense_on());
  o.opponent = "rushers";
  o.bump_defense = true;
  EXPECT_TRUE(o.bump_defense_on());
}

TEST(MatchConfig, ReadsTheFileAndReportsUnknownKeysWithTheirPlace) {
  const fs::path file = temp_file("csf_match.toml");
  std::ofstream(file) << "seed = 9\nseconds = 30\nopponent = \"none\"\nfield = \"2002\"\n"
                         "plan_iterations = 400\nopponent_heading_tactics = false\n"
                         "rusher_perception = \"omniscient\"\nfields = \"my_fields\"\n"
                         "rusher_camera_fov_deg = 360\nrusher_camera_range = 4\n"
                         "rusher_charge = true\n";
  MatchOptions o;
  EXPECT_FALSE(o.rusher_charge);  // the default: rushers that keep clear of CS Freiburg's robots
  EXPECT_TRUE(csf::match::read_match_config(file, o).empty());
  EXPECT_TRUE(o.rusher_charge);
  EXPECT_EQ(o.rusher_perception, "omniscient");
  EXPECT_DOUBLE_EQ(o.rusher_camera_fov_deg, 360.0);
  EXPECT_DOUBLE_EQ(o.rusher_camera_range, 4.0);
  EXPECT_EQ(o.fields, file.parent_path() / "my_fields");  // relative to the file
  EXPECT_EQ(o.plan_iterations, 400);
  EXPECT_EQ(o.opponent_heading_tactics, std::optional<bool>(false));
  EXPECT_EQ(o.seed, 9u);
  EXPECT_DOUBLE_EQ(o.half_seconds, 30.0);
  EXPECT_EQ(o.opponent, "none");
  EXPECT_EQ(o.field, "2002");
  std::ofstream(file) << "opponent = \"freiburg\"\n";
  EXPECT_TRUE(csf::match::read_match_config(file, o).empty());
  EXPECT_EQ(o.opponent, "freiburg");
  std::ofstream(file) << "seed = 9\nsecnds = 30\nopponent = \"martians\"\nplan_iterations = -1\n";
  MatchOptions p;
  const auto problems = csf::match::read_match_config(file, p);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0].where.line, 2);
  EXPECT_NE(problems[0].message.find("seconds"), std::string::npos) << problems[0].message;
  EXPECT_EQ(problems[1].where.line, 3);
  EXPECT_EQ(p.seed, 1u);  // nothing applied
  fs::remove(file);
}

}  // namespace
