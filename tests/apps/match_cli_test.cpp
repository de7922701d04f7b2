// csf match, csf report and csf log dump as a user runs them.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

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

TEST(MatchCli, BadOptionsAndFilesAreClearErrors) {
  auto r = run("match --opponent martians");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("martians"), std::string::npos) << r.out;
  r = run("report /nonexistent/match.log");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("cannot read"), std::string::npos) << r.out;
  r = run("match --config /nonexistent/match.toml");
  EXPECT_EQ(r.status, 2);
}

}  // namespace
