// Several matches as one report (csf report LOG LOG ...): sums, and Tables I and II pooled over
// every holding and every cycle of every match, not averaged over the matches' own means.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <csf/error.hpp>
#include <csf/match/report.hpp>
#include <filesystem>
#include <vector>

#include "match/synthetic_log.hpp"

namespace {

namespace fs = std::filesystem;
using csf::match::compute_report;
using csf::match::read_match_log;
using csf::match::Report;

class ReportSeries : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("csf_report_series_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  // The synthetic match (synthetic_log.hpp), cut after `cycles`, as its report.
  Report match(const std::string& name, int cycles, bool with_opponent = false) {
    const fs::path file = dir_ / name;
    synthetic_log::write(file, cycles, 1000, with_opponent);
    return compute_report(read_match_log(file));
  }
  fs::path dir_;
};

TEST_F(ReportSeries, ScoresViolationsAndTimesAreSummed) {
  // 30 cycles: 1:0 (the goal in cycle 15), 3 s simulated in 0.3 s; 10 cycles: 0:0, 1 s in 0.1 s.
  const Report a = match("a.log", 30), b = match("b.log", 10);
  const Report total = csf::match::combine_reports({a, b});
  EXPECT_EQ(total.own, 1);
  EXPECT_EQ(total.opp, 0);
  EXPECT_NEAR(total.duration_s, 4.0, 1e-9);
  EXPECT_NEAR(total.wall_s, 0.4, 1e-9);
  EXPECT_NEAR(total.realtime_factor, 10.0, 1e-9);
  EXPECT_EQ(total.ball_observations, a.ball_observations + b.ball_observations);
  EXPECT_EQ(total.against, "rushers");
  EXPECT_FALSE(total.opponent.has_value());
  ASSERT_TRUE(a.seed.has_value());
  EXPECT_EQ(*a.seed, 1);
}

TEST_F(ReportSeries, TablesArePooledOverEveryHoldingAndCycle) {
  // Own team: player 2 is active for 20 cycles in the long match, 10 in the short one: one
  // holding each, 1.5 s pooled. Table II: GoToBall ran 15 + 10 of the 30 active cycles,
  // DribbleBall 5.
  // Second team: active held 10 and 18 cycles in the long match (1.4 s), 10 in the short (1.0 s):
  // pooled (10 + 18 + 10) / 3 cycles = 1.2667 s, not the mean of the means, 1.2 s.
  const Report a = match("a.log", 30, true), b = match("b.log", 10, true);
  ASSERT_TRUE(a.opponent && b.opponent);
  EXPECT_NEAR(a.opponent->roles.at("active").kept_mean_s, 1.4, 1e-9);
  EXPECT_NEAR(b.opponent->roles.at("active").kept_mean_s, 1.0, 1e-9);
  const Report total = csf::match::combine_reports({a, b});
  EXPECT_NEAR(total.roles.at("active").kept_mean_s, 1.5, 1e-9);
  EXPECT_NEAR(total.skills.at("active").at("GoToBall"), 100.0 * 25 / 30, 1e-9);
  EXPECT_NEAR(total.skills.at("active").at("DribbleBall"), 100.0 * 5 / 30, 1e-9);
  ASSERT_TRUE(total.opponent.has_value());
  EXPECT_NEAR(total.opponent->roles.at("active").kept_mean_s, 3.8 / 3.0, 1e-9);
  EXPECT_EQ(total.opponent->roles.at("active").changes,
            a.opponent->roles.at("active").changes + b.opponent->roles.at("active").changes);
  // Not unique: the strategic role is held twice in cycles 10 and 11 of the long match only.
  EXPECT_NEAR(total.opponent->roles.at("strategic").not_unique_per_change_s,
              2 * 0.1 / total.opponent->roles.at("strategic").changes, 1e-9);
  // One match is a series of one.
  const Report alone = csf::match::combine_reports({a});
  EXPECT_EQ(csf::match::to_json(alone), csf::match::to_json(a));
}

TEST_F(ReportSeries, DifferentOpponentsAndPeriodsAreToldApart) {
  Report a = match("a.log", 30), b = match("b.log", 10);
  b.against = "freiburg";
  EXPECT_EQ(csf::match::combine_reports({a, b}).against, "various opponents");
  b.period_s = 0.05;
  try {
    csf::match::combine_reports({a, b});
    FAIL() << "different periods were pooled";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
    EXPECT_NE(std::string(e.what()).find("different cycle periods"), std::string::npos);
  }
  EXPECT_THROW(csf::match::combine_reports({}), csf::Error);
}

TEST_F(ReportSeries, TheJsonListsEveryMatchAndWhatWasLeftOut) {
  const Report a = match("a.log", 30), b = match("b.log", 10);
  const Report total = csf::match::combine_reports({a, b});
  const auto j = csf::match::series_json({{dir_ / "a.log", a}, {dir_ / "b.log", b}}, total,
                                         {{dir_ / "c.log", "cannot read the match log"}});
  ASSERT_EQ(j.at("matches").size(), 2u);
  EXPECT_EQ(j["matches"][0].at("log").get<std::string>(), (dir_ / "a.log").string());
  EXPECT_EQ(j["matches"][0].at("score").at("own").get<int>(), 1);
  EXPECT_EQ(j["matches"][1].at("seed").get<int>(), 1);
  EXPECT_EQ(j.at("score").at("own").get<int>(), 1);  // the totals under the single report's keys
  ASSERT_EQ(j.at("left_out").size(), 1u);
  EXPECT_EQ(j["left_out"][0].at("log").get<std::string>(), (dir_ / "c.log").string());
  const std::string text = csf::match::series_text({{dir_ / "a.log", a}, {dir_ / "b.log", b}},
                                                   total, {{dir_ / "c.log", "cannot read"}});
  EXPECT_NE(text.find("a.log (seed 1): 1:0"), std::string::npos) << text;
  EXPECT_NE(text.find("c.log: left out: cannot read"), std::string::npos) << text;
  EXPECT_NE(text.find("2 matches (1 logs left out), pooled"), std::string::npos) << text;
  EXPECT_NE(text.find("Table I"), std::string::npos) << text;
}

// An A/B test on the same seeds: the paired differences in goal difference, their mean and its
// standard error; matches whose seed is in one series only are named, not paired.
TEST(PairedComparison, PairsBySeedAndGivesTheMeanChangeWithItsStandardError) {
  const auto match = [](std::int64_t seed, int own, int opp, int violations) {
    Report r;
    r.seed = seed;
    r.own = own;
    r.opp = opp;
    r.own_penalty_violations = violations;
    return csf::match::SeriesMatch{fmt::format("seed-{}.log", seed), r};
  };
  // Changes per seed: (3−1)−(1−1) = +2, (2−2)−(0−1) = +1, (0−3)−(1−1) = −3: mean 0, sample
  // sd √((4 + 1 + 9) / 2) = √7, standard error √7 / √3.
  const std::vector<csf::match::SeriesMatch> a{match(1, 3, 1, 2), match(2, 2, 2, 0),
                                               match(3, 0, 3, 1), match(9, 5, 0, 0)};
  const std::vector<csf::match::SeriesMatch> b{match(3, 1, 1, 4), match(1, 1, 1, 1),
                                               match(2, 0, 1, 0), match(4, 0, 0, 0)};
  const auto c = csf::match::compare_series(a, b);
  EXPECT_EQ(c.paired, 3);
  EXPECT_NEAR(c.goal_difference, (2.0 + 0.0 - 3.0) / 3.0, 1e-12);
  EXPECT_NEAR(c.baseline_goal_difference, (0.0 - 1.0 + 0.0) / 3.0, 1e-12);
  EXPECT_NEAR(c.delta, 0.0, 1e-12);
  EXPECT_NEAR(c.standard_error, std::sqrt(7.0) / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(c.violations, 3);
  EXPECT_EQ(c.baseline_violations, 5);
  ASSERT_EQ(c.unpaired.size(), 2u);  // seed 9 here, seed 4 there
  EXPECT_EQ(c.unpaired[0], fs::path("seed-9.log"));
  EXPECT_EQ(c.unpaired[1], fs::path("seed-4.log"));
  const std::string text = csf::match::to_text(c, "B");
  EXPECT_NE(text.find("3 matches paired by seed, 2 logs without a partner"), std::string::npos)
      << text;
  EXPECT_NE(text.find("change +0.00 ± 1.53"), std::string::npos) << text;
  // One pair: no standard error; no common seed: nothing to compare, said so.
  EXPECT_DOUBLE_EQ(csf::match::compare_series({a[0]}, {b[1]}).standard_error, 0.0);
  const auto none = csf::match::compare_series({a[3]}, {b[3]});
  EXPECT_EQ(none.paired, 0);
  EXPECT_NE(csf::match::to_text(none, "B").find("no seed is in both series"), std::string::npos);
}

}  // namespace
