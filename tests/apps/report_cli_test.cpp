// csf report LOG --plots DIR as a user runs it, on a hand-written log (no match is played).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "apps/run_command.hpp"
#include "match/synthetic_log.hpp"

namespace {

namespace fs = std::filesystem;
using cli_test::run;

class ReportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("csf_report_cli_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    synthetic_log::write(dir_ / "match.log");
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  fs::path dir_;
};

TEST_F(ReportCli, PlotsAreWrittenAndListed) {
  const fs::path plots = dir_ / "new" / "plots";
  auto r = run(fmt::format("report {} --plots {}", (dir_ / "match.log").string(), plots.string()));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("Table I"), std::string::npos) << r.out;
  for (const char* name : {"traces_h1_0000s.png", "roles.png", "skills.png"}) {
    EXPECT_TRUE(fs::is_regular_file(plots / name)) << name;
    EXPECT_NE(r.out.find((plots / name).string()), std::string::npos) << r.out;
  }
  // JSON: one document, the files under "plots"; windows of a second give three traces.
  r = run(fmt::format("report {} --format json --plots {} --trace-seconds 1",
                      (dir_ / "match.log").string(), (dir_ / "j").string()),
          false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("plots").size(), 5u) << r.out;
  EXPECT_EQ(j["plots"][2].get<std::string>(), (dir_ / "j" / "traces_h1_0002s.png").string());
}

TEST_F(ReportCli, PlotErrorsAreClear) {
  std::ofstream(dir_ / "file") << "x\n";
  auto r = run(fmt::format("report {} --plots {}", (dir_ / "match.log").string(),
                           (dir_ / "file" / "plots").string()));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("cannot create the plot directory"), std::string::npos) << r.out;

  synthetic_log::write(dir_ / "empty.log", 0);
  r = run(
      fmt::format("report {} --plots {}", (dir_ / "empty.log").string(), (dir_ / "p").string()));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("no cycles"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "p"));

  // A cycle without its players: the report says so (exit 1) rather than crashing.
  {
    std::ofstream out(dir_ / "broken.log");
    out << synthetic_log::header().dump() << '\n';
    auto c = synthetic_log::cycle(0);
    c.erase("players");
    out << c.dump() << '\n';
  }
  r = run(fmt::format("report {}", (dir_ / "broken.log").string()));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("broken.log"), std::string::npos) << r.out;

  r = run(fmt::format("report {} --plots {} --trace-seconds -3", (dir_ / "match.log").string(),
                      (dir_ / "p").string()));
  EXPECT_NE(r.status, 0) << r.out;
}

// A log of a match against a second CS Freiburg team: its figures under "opponent", the own
// team's keys as without it; a cycle lacking the second team's records is a clear error.
TEST_F(ReportCli, TheSecondCsFreiburgTeamIsReportedUnderOpponent) {
  synthetic_log::write(dir_ / "freiburg.log", 30, 1000, true);
  auto r = run(fmt::format("report {} --format json", (dir_ / "freiburg.log").string()), false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto with = nlohmann::json::parse(r.out);
  ASSERT_TRUE(with.contains("opponent")) << r.out;
  EXPECT_NEAR(with.at("opponent").at("roles").at("active").at("kept_mean_s").get<double>(), 1.4,
              1e-9);
  EXPECT_NEAR(with.at("opponent").at("skills").at("strategic").at("GoToPos").get<double>(), 62.5,
              1e-9);
  r = run(fmt::format("report {} --format json", (dir_ / "match.log").string()), false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto without = nlohmann::json::parse(r.out);
  EXPECT_FALSE(without.contains("opponent"));
  EXPECT_EQ(with.at("roles"), without.at("roles"));
  EXPECT_EQ(with.at("skills"), without.at("skills"));

  r = run(fmt::format("report {}", (dir_ / "freiburg.log").string()));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("The opponent, a second CS Freiburg team"), std::string::npos) << r.out;

  {
    std::ofstream out(dir_ / "broken.log");
    out << synthetic_log::header().dump() << '\n';
    out << synthetic_log::cycle(0, 1000, true).dump() << '\n';
    out << synthetic_log::cycle(1).dump() << '\n';  // the second team's records missing
  }
  r = run(fmt::format("report {}", (dir_ / "broken.log").string()));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("opponent_players"), std::string::npos) << r.out;
}

// Several logs: one line per match, the series pooled; a log that cannot be read is named, left
// out of the totals, and the status says so; --plots is for one match.
TEST_F(ReportCli, SeveralLogsArePooledAndABadOneIsNamedAndLeftOut) {
  synthetic_log::write(dir_ / "short.log", 10);
  const std::string both = (dir_ / "match.log").string() + " " + (dir_ / "short.log").string();
  auto r = run(fmt::format("report {}", both));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("match.log (seed 1): 1:0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("short.log (seed 1): 0:0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 matches, pooled"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("score 1:0"), std::string::npos) << r.out;

  r = run(fmt::format("report {} --format json", both), false);
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("matches").size(), 2u);
  EXPECT_NEAR(j.at("duration_s").get<double>(), 4.0, 1e-9);
  EXPECT_NEAR(j.at("roles").at("active").at("kept_mean_s").get<double>(), 1.5, 1e-9);
  EXPECT_FALSE(j.contains("left_out"));

  const std::string missing = (dir_ / "missing.log").string();
  r = run(fmt::format("report {} {} --format json", both, missing), false);
  EXPECT_EQ(r.status, 1) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("matches").size(), 2u);
  ASSERT_EQ(j.at("left_out").size(), 1u);
  EXPECT_EQ(j["left_out"][0].at("log").get<std::string>(), missing);
  r = run(fmt::format("report {} {}", both, missing));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("cannot read the match log " + missing), std::string::npos) << r.out;

  r = run(fmt::format("report {} {}", missing, (dir_ / "also_missing.log").string()));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("none of the 2 logs could be reported"), std::string::npos) << r.out;

  r = run(fmt::format("report {} --plots {}", both, (dir_ / "p").string()));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--plots draws one match"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "p"));
}

// --baseline DIR: the LOGs against the logs of a directory, paired by the seed in the headers.
TEST_F(ReportCli, ASeriesIsComparedWithABaselineDirectoryBySeed) {
  // This series: seed 1 wins 1:0 (30 cycles), seed 2 draws (10 cycles). The baseline: seeds 1,
  // 2 and 3 all 0:0. Changes +1 and 0: +0.50 ± 0.50; seed 3 has no partner.
  const auto write = [&](const fs::path& file, std::int64_t seed, int cycles) {
    fs::create_directories(file.parent_path());
    std::ofstream out(file);
    auto h = synthetic_log::header();
    h["seed"] = seed;
    out << h.dump() << '\n';
    for (int i = 0; i < cycles; ++i) out << synthetic_log::cycle(i).dump() << '\n';
  };
  write(dir_ / "a" / "seed-1.log", 1, 30);
  write(dir_ / "a" / "seed-2.log", 2, 10);
  for (int seed = 1; seed <= 3; ++seed)
    write(dir_ / "b" / fmt::format("seed-{}.log", seed), seed, 10);
  std::ofstream(dir_ / "b" / "notes.txt") << "not a log\n";  // not *.log: not read
  const std::string logs =
      (dir_ / "a" / "seed-1.log").string() + " " + (dir_ / "a" / "seed-2.log").string();
  auto r = run(fmt::format("report {} --baseline {}", logs, (dir_ / "b").string()));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("2 matches paired by seed, 1 logs without a partner"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("change +0.50 ± 0.50"), std::string::npos) << r.out;

  r = run(fmt::format("report {} --baseline {} --format json", logs, (dir_ / "b").string()), false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("baseline").at("paired").get<int>(), 2);
  EXPECT_NEAR(j.at("baseline").at("delta_per_match").get<double>(), 0.5, 1e-12);
  EXPECT_EQ(j.at("baseline").at("unpaired")[0].get<std::string>(),
            (dir_ / "b" / "seed-3.log").string());
  // One LOG against a baseline is a comparison too.
  r = run(fmt::format("report {} --baseline {}", (dir_ / "a" / "seed-1.log").string(),
                      (dir_ / "b").string()));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("change +1.00 ± 0.00"), std::string::npos) << r.out;

  r = run(fmt::format("report {} --baseline {}", logs, (dir_ / "nothing").string()));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("not a directory"), std::string::npos) << r.out;
  fs::create_directories(dir_ / "empty");
  r = run(fmt::format("report {} --baseline {}", logs, (dir_ / "empty").string()));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("no *.log files"), std::string::npos) << r.out;
  r = run(fmt::format("report {} --baseline {} --plots {}", logs, (dir_ / "b").string(),
                      (dir_ / "p").string()));
  EXPECT_EQ(r.status, 2) << r.out;
}

}  // namespace
