// csf match, csf report and csf log dump as a user runs them.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/run_command.hpp"

namespace {

namespace fs = std::filesystem;
using cli_test::run;

TEST(MatchCli, PlaysAShortMatchWritesTheLogAndReportsIt) {
  const fs::path log = fs::temp_directory_path() / "csf_match_cli.log";
  auto r = run(fmt::format("match --seconds 5 --halves 1 --seed 2 --quiet --plugins {} --log {}",
                           CSF_BUILD_PLUGIN_DIR, log.string()));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("score "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 component failures"), std::string::npos) << r.out;

  r = run(fmt::format("report {} --format json", log.string()), false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("score").contains("own"));
  EXPECT_NEAR(j.at("duration_s").get<double>(), 5.0, 1e-9);
  EXPECT_GT(j.at("realtime_factor").get<double>(), 0.0);

  r = run(fmt::format("report {}", log.string()));
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("Table I"), std::string::npos) << r.out;

  r = run(fmt::format("log dump {}", log.string()), false);
  ASSERT_EQ(r.status, 0);
  std::size_t lines = 0;
  for (std::size_t p = 0; (p = r.out.find('\n', p)) != std::string::npos; ++p) ++lines;
  EXPECT_EQ(lines, 1u + 50u + 1u);  // header, 50 cycles, summary
  fs::remove(log);
}

TEST(MatchCli, PlaysCsFreiburgAgainstASecondCsFreiburgTeam) {
  auto r = run("match --help");
  EXPECT_NE(r.out.find("freiburg"), std::string::npos) << r.out;
  const fs::path log = fs::temp_directory_path() / "csf_match_cli_freiburg.log";
  r = run(
      fmt::format("match --opponent freiburg --seconds 3 --halves 1 --quiet --plugins {} --log {}",
                  CSF_BUILD_PLUGIN_DIR, log.string()));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("(CS Freiburg : freiburg)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 component failures"), std::string::npos) << r.out;
  r = run(fmt::format("log dump {}", log.string()), false);
  ASSERT_EQ(r.status, 0);
  const auto header = nlohmann::json::parse(r.out.substr(0, r.out.find('\n')));
  EXPECT_EQ(header.at("opponent"), "freiburg");
  const std::size_t second = r.out.find('\n') + 1;
  const auto cycle = nlohmann::json::parse(r.out.substr(second, r.out.find('\n', second) - second));
  ASSERT_EQ(cycle.at("opponents").size(), 4u);
  EXPECT_GT(cycle.at("opponents")[0][0].get<double>(), 3.5);  // its keeper at its goal, +x
  fs::remove(log);
}

// The cycles of a dumped log without the wall-clock stamps, which always differ.
std::vector<nlohmann::json> cycles_without_wall_time(const fs::path& log) {
  const auto r = run(fmt::format("log dump {}", log.string()), false);
  EXPECT_EQ(r.status, 0) << r.out;
  std::vector<nlohmann::json> out;
  std::size_t begin = 0;
  for (std::size_t end; (end = r.out.find('\n', begin)) != std::string::npos; begin = end + 1) {
    auto j = nlohmann::json::parse(r.out.substr(begin, end - begin));
    j.erase("wall_s");
    out.push_back(std::move(j));
  }
  return out;
}

TEST(MatchCli, WithPlanIterationsTheSameSeedPlaysTheSameMatch) {
  // Bounded by iterations, not by 5 ms of wall time, the planners' paths depend only on the
  // seed: two runs write the same log, cycle for cycle, whatever else the machine is doing.
  std::vector<std::vector<nlohmann::json>> runs;
  for (const char* name : {"csf_match_repeat_a.log", "csf_match_repeat_b.log"}) {
    const fs::path log = fs::temp_directory_path() / name;
    const auto r =
        run(fmt::format("match --seconds 30 --halves 1 --seed 3 --plan-iterations 300 --quiet "
                        "--plugins {} --log {}",
                        CSF_BUILD_PLUGIN_DIR, log.string()));
    ASSERT_EQ(r.status, 0) << r.out;
    runs.push_back(cycles_without_wall_time(log));
    fs::remove(log);
  }
  ASSERT_EQ(runs[0].size(), 1u + 300u + 1u);
  ASSERT_EQ(runs[1].size(), runs[0].size());
  for (std::size_t i = 0; i < runs[0].size(); ++i) {
    ASSERT_EQ(runs[0][i], runs[1][i]) << "line " << i + 1;
  }
}

TEST(MatchCli, ByDefaultTheSameSeedPlaysTheSameMatch) {
  // Without --plan-iterations a match is bounded by 1000 iterations per path query, not by
  // wall time: a seeded match is repeatable by default (the log header says so).
  std::vector<std::vector<nlohmann::json>> runs;
  for (const char* name : {"csf_match_default_a.log", "csf_match_default_b.log"}) {
    const fs::path log = fs::temp_directory_path() / name;
    const auto r =
        run(fmt::format("match --seconds 20 --halves 1 --seed 5 --quiet --plugins {} --log {}",
                        CSF_BUILD_PLUGIN_DIR, log.string()));
    ASSERT_EQ(r.status, 0) << r.out;
    runs.push_back(cycles_without_wall_time(log));
    fs::remove(log);
  }
  ASSERT_FALSE(runs[0].empty());
  EXPECT_EQ(runs[0].front().at("plan_iterations"), 1000);
  ASSERT_EQ(runs[1].size(), runs[0].size());
  for (std::size_t i = 0; i < runs[0].size(); ++i) {
    ASSERT_EQ(runs[0][i], runs[1][i]) << "line " << i + 1;
  }
}

TEST(MatchCli, BadOptionsAndFilesAreClearErrors) {
  auto r = run("match --opponent martians");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("martians"), std::string::npos) << r.out;
  r = run("report /nonexistent/match.log");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("cannot read"), std::string::npos) << r.out;
  r = run("match --config /nonexistent/match.toml");
  EXPECT_EQ(r.status, 2);
  r = run("match --plan-iterations -3");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("--plan-iterations"), std::string::npos) << r.out;
}

// csf match --seeds: each seed in its own process, the same match as `csf match --seed N` alone,
// then the series report; a match that fails is named and left out, the others still count.
TEST(MatchCli, PlaysASeriesOfSeedsInParallelAndReportsItPooled) {
  const fs::path dir = fs::temp_directory_path() / "csf_match_cli_series";
  fs::remove_all(dir);
  const std::string common = fmt::format(
      "--seconds 2 --halves 1 --plan-iterations 200 --plugins {}", CSF_BUILD_PLUGIN_DIR);
  auto r = run(fmt::format("match --seeds 1-2 --jobs 2 --log-dir {} {}", dir.string(), common));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("seed 1 played"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("seed-2.log (seed 2): "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 matches, pooled"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Table I"), std::string::npos) << r.out;
  // Seed 2 of the series is the match `csf match --seed 2` plays alone with the same options.
  const fs::path alone = dir / "alone.log";
  r = run(fmt::format("match --seed 2 --quiet --log {} {}", alone.string(), common));
  ASSERT_EQ(r.status, 0) << r.out;
  const auto report = [](const fs::path& log) {
    auto j =
        nlohmann::json::parse(run(fmt::format("report {} --format json", log.string()), false).out);
    return nlohmann::json{
        {"score", j.at("score")}, {"roles", j.at("roles")}, {"skills", j.at("skills")}};
  };
  EXPECT_EQ(report(dir / "seed-2.log"), report(alone));

  // A match that cannot write its log fails; the other is still played and reported.
  fs::remove_all(dir);
  fs::create_directories(dir / "seed-3.log");  // a directory where the log should go
  r = run(fmt::format("match --seeds 3,4 --log-dir {} {}", dir.string(), common));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("seed 3: the match failed (exit"), std::string::npos) << r.out;
  EXPECT_NE((r.out.find((dir / "seed-3.out").string())), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("seed-4.log (seed 4): "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 matches (1 logs left out), pooled"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(MatchCli, ASeriesRefusesBadSeedListsAndOptionsForOneMatch) {
  for (const char* list : {"5-1", "x", "1,,2", "3-", "", "1,", ",2", "1-3,2"}) {
    const auto r = run(fmt::format("match --seeds '{}'", list));
    EXPECT_EQ(r.status, 2) << list << ": " << r.out;
    EXPECT_NE(r.out.find("--seeds"), std::string::npos) << list << ": " << r.out;
  }
  auto r = run("match --seeds 1-2 --log /tmp/x.log");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--log-dir"), std::string::npos) << r.out;
  r = run("match --seeds 1-2 --seed 3");
  EXPECT_NE(r.status, 0) << r.out;
  r = run("match --jobs 2");
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("--seeds"), std::string::npos) << r.out;
}

}  // namespace
