// csf report --plots: the pictures of a hand-written log (synthetic_log.hpp) are PNGs of the
// documented sizes and show the traces, roles and module shares in their colours where the
// renderer's mapping and the chart layouts say; bad directories and logs are clear errors.
// csf report's figures of a second CS Freiburg team (`opponent_players`, ReportOpponent): its
// Table I, Table II and localization error from a log whose every figure is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include <csf/error.hpp>
#include <csf/match/plot_layout.hpp>
#include <csf/match/report.hpp>
#include <csf/match/report_plots.hpp>
#include <csf/sim/render.hpp>

#include "match/synthetic_log.hpp"

namespace {

namespace fs = std::filesystem;
using csf::sim::Colour;

class ReportPlots : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("csf_report_plots_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  csf::match::MatchLogData log(int cycles = 30, int second_half_from = 1000,
                               bool with_opponent = false) const {
    const fs::path file = dir_ / "match.log";
    synthetic_log::write(file, cycles, second_half_from, with_opponent);
    return csf::match::read_match_log(file);
  }
  fs::path dir_;
};

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool is_png(const fs::path& file) {
  return read_all(file).starts_with("\x89PNG\r\n\x1a\n");
}

::testing::AssertionResult same_colour(const std::optional<Colour>& got, const Colour& want,
                                       double tolerance = 2.5 / 255) {
  if (!got) return ::testing::AssertionFailure() << "no such pixel";
  if (std::abs(got->r - want.r) <= tolerance && std::abs(got->g - want.g) <= tolerance &&
      std::abs(got->b - want.b) <= tolerance) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "got (" << got->r << ", " << got->g << ", " << got->b << "), want (" << want.r << ", "
         << want.g << ", " << want.b << ")";
}

std::optional<Colour> at(const csf::sim::Picture& p, double x, double y) {
  return p.at(static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y)));
}

// The pixel of a trace picture containing world point (x, y).
std::optional<Colour> at_world(const csf::sim::Picture& p, double x, double y) {
  const Eigen::Vector2d q = csf::sim::to_pixel(csf::sim::Field::rules_2001(), {x, y});
  return at(p, q.x(), q.y());
}

TEST_F(ReportPlots, WritesTracesRolesAndSkillsAsPngsOfTheDocumentedSizes) {
  const auto files = csf::match::write_plots(log(), dir_ / "plots");
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0], dir_ / "plots" / "traces_h1_0000s.png");
  EXPECT_EQ(files[1], dir_ / "plots" / "roles.png");
  EXPECT_EQ(files[2], dir_ / "plots" / "skills.png");
  for (const auto& f : files) EXPECT_TRUE(is_png(f)) << f;

  const auto traces = csf::sim::read_png(files[0]);
  ASSERT_TRUE(traces.has_value());
  const auto size = csf::sim::picture_size(csf::sim::Field::rules_2001());
  EXPECT_EQ(traces->width, size.width);
  EXPECT_EQ(traces->height, size.height);

  const auto roles = csf::sim::read_png(files[1]);
  ASSERT_TRUE(roles.has_value());
  const auto tl = csf::match::timeline_layout(0.0, 3.0, {2, 3});
  EXPECT_EQ(roles->width, tl.width);
  EXPECT_EQ(roles->height, tl.height);

  const auto skills = csf::sim::read_png(files[2]);
  ASSERT_TRUE(skills.has_value());
  const auto sl = csf::match::skill_chart_layout(csf::match::compute_report(log()).skills);
  EXPECT_EQ(skills->width, sl.width);
  EXPECT_EQ(skills->height, sl.height);
}

TEST_F(ReportPlots, TracesShowPlayersAndBothBallsInTheirColours) {
  const auto files = csf::match::write_plots(log(), dir_ / "plots");
  const auto p = csf::sim::read_png(files.at(0));
  ASSERT_TRUE(p.has_value());
  // The scene's robots are the own players by shirt number: 1 (keeper), 2, 3.
  csf::sim::Scene scene;
  scene.robots.resize(3);
  const Colour player2 = csf::sim::trace_colour(scene, 1);
  for (double x : {-2.8, -2.5, -2.2}) {
    EXPECT_TRUE(same_colour(at_world(*p, x, 1.0), player2)) << "player 2 at x = " << x;
  }
  for (double x : {0.5, 1.5, 2.5}) {
    EXPECT_TRUE(same_colour(at_world(*p, x, -1.5), csf::sim::colours::ball)) << "ball, x = " << x;
    EXPECT_TRUE(same_colour(at_world(*p, x, -2.0), csf::match::plot_colours::global_ball))
        << "global ball, x = " << x;
    // Between two estimates and off their centre line: the band, not only a dot per cycle.
    EXPECT_TRUE(
        same_colour(at_world(*p, x + 0.05, -2.0 + 0.03), csf::match::plot_colours::global_ball))
        << "global ball band, x = " << x + 0.05;
  }
  // Off every path: neither ball colour.
  EXPECT_FALSE(same_colour(at_world(*p, 1.5, -1.75), csf::sim::colours::ball, 0.1));
  EXPECT_FALSE(same_colour(at_world(*p, 1.5, -1.75), csf::match::plot_colours::global_ball, 0.1));
}

TEST_F(ReportPlots, RoleTimelineColoursEachCycleByTheRoleHeldAndMarksTheGoal) {
  const auto files = csf::match::write_plots(log(), dir_ / "plots");
  const auto p = csf::sim::read_png(files.at(1));
  ASSERT_TRUE(p.has_value());
  const auto l = csf::match::timeline_layout(0.0, 3.0, {2, 3});
  // Player 2 (row 0): active until 2 s, then support. Player 3 (row 1): strategic.
  EXPECT_TRUE(same_colour(at(*p, l.x_at(0.5), l.row_middle(0)), csf::match::role_colour("active")));
  EXPECT_TRUE(same_colour(at(*p, l.x_at(1.9), l.row_middle(0)), csf::match::role_colour("active")));
  EXPECT_TRUE(
      same_colour(at(*p, l.x_at(2.1), l.row_middle(0)), csf::match::role_colour("support")));
  EXPECT_TRUE(
      same_colour(at(*p, l.x_at(2.9), l.row_middle(0)), csf::match::role_colour("support")));
  EXPECT_TRUE(
      same_colour(at(*p, l.x_at(0.7), l.row_middle(1)), csf::match::role_colour("strategic")));
  // The goal at 1.5 s: in the event strip and across the rows, in the own team's goal colour.
  const double goal_x = l.x_at(1.5);
  EXPECT_TRUE(same_colour(at(*p, goal_x, (l.events_top + l.events_bottom) / 2),
                          csf::match::plot_colours::own_goal));
  EXPECT_TRUE(same_colour(at(*p, goal_x, l.row_middle(1)), csf::match::plot_colours::own_goal));
  // Left of the rows (the labels' column) there is no role colour.
  EXPECT_FALSE(same_colour(at(*p, l.plot_left - 2, l.row_middle(0)),
                           csf::match::role_colour("active"), 0.1));
}

TEST_F(ReportPlots, SkillBarsAreAsLongAsTheModulesShare) {
  const auto data = log();
  const auto files = csf::match::write_plots(data, dir_ / "plots");
  const auto p = csf::sim::read_png(files.at(2));
  ASSERT_TRUE(p.has_value());
  const auto l = csf::match::skill_chart_layout(csf::match::compute_report(data).skills);
  const auto bar = [&](const std::string& role, const std::string& module) {
    const auto it = std::find_if(l.bars.begin(), l.bars.end(), [&](const auto& b) {
      return b.role == role && b.module == module;
    });
    EXPECT_NE(it, l.bars.end()) << role << " " << module;
    return it == l.bars.end() ? csf::match::SkillBar{} : *it;
  };
  const auto go = bar("active", "GoToBall");
  const auto dribble = bar("active", "DribbleBall");
  EXPECT_NEAR(go.percent, 75.0, 1e-9);
  EXPECT_NEAR(dribble.percent, 25.0, 1e-9);
  EXPECT_LT(go.top, dribble.top);  // the larger share first
  EXPECT_NEAR(go.right - go.left, 75.0 * l.bar_scale, 1e-9);
  const auto active = csf::match::role_colour("active");
  const double mid = (go.top + go.bottom) / 2;
  EXPECT_TRUE(same_colour(at(*p, go.left + 3, mid), active));
  EXPECT_TRUE(same_colour(at(*p, go.right - 3, mid), active));
  EXPECT_FALSE(same_colour(at(*p, go.right + 3, mid), active, 0.1));  // the grey track
  // The 25 % bar ends a third of the way to where the 75 % one does.
  const double dmid = (dribble.top + dribble.bottom) / 2;
  EXPECT_TRUE(same_colour(at(*p, dribble.right - 3, dmid), active));
  EXPECT_FALSE(same_colour(at(*p, dribble.right + 3, dmid), active, 0.1));
  const auto goalie = bar("goalkeeper", "Goalie");
  EXPECT_TRUE(same_colour(at(*p, goalie.right - 3, (goalie.top + goalie.bottom) / 2),
                          csf::match::role_colour("goalkeeper")));
}

TEST_F(ReportPlots, OneTracePicturePerWindowAndHalf) {
  auto files = csf::match::write_plots(log(), dir_ / "a", {.trace_seconds = 1.0});
  ASSERT_EQ(files.size(), 5u);
  EXPECT_EQ(files[0].filename(), "traces_h1_0000s.png");
  EXPECT_EQ(files[1].filename(), "traces_h1_0001s.png");
  EXPECT_EQ(files[2].filename(), "traces_h1_0002s.png");
  // A last window under a quarter of the length joins the one before: 3.2 s make three
  // pictures (the last of 1.2 s), 3.3 s four.
  EXPECT_EQ(csf::match::write_plots(log(32), dir_ / "c", {.trace_seconds = 1.0}).size(), 5u);
  EXPECT_EQ(csf::match::write_plots(log(33), dir_ / "d", {.trace_seconds = 1.0}).size(), 6u);
  // Two halves, each from 0 s; with 0, one picture per half.
  files = csf::match::write_plots(log(30, 10), dir_ / "b", {.trace_seconds = 0.0});
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[0].filename(), "traces_h1_0000s.png");
  EXPECT_EQ(files[1].filename(), "traces_h2_0000s.png");
  // The second half's picture holds only its cycles: player 2 from x = −2.5 on, not before.
  const auto p = csf::sim::read_png(files[1]);
  ASSERT_TRUE(p.has_value());
  csf::sim::Scene scene;
  scene.robots.resize(3);
  const Colour player2 = csf::sim::trace_colour(scene, 1);
  EXPECT_TRUE(same_colour(at_world(*p, -2.1, 1.0), player2));
  EXPECT_FALSE(same_colour(at_world(*p, -2.8, 1.0), player2, 0.1));
}

TEST_F(ReportPlots, SameLogSameBytes) {
  const auto a = csf::match::write_plots(log(), dir_ / "a");
  const auto b = csf::match::write_plots(log(), dir_ / "b");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(read_all(a[i]), read_all(b[i])) << a[i];
}

void expect_error(csf::ErrorCode code, const std::string& needle, const auto& call) {
  try {
    call();
    ADD_FAILURE() << "no error";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST_F(ReportPlots, AnUnwritableDirectoryIsAnIoError) {
  const fs::path file = dir_ / "regular_file";
  std::ofstream(file) << "not a directory\n";
  const auto data = log();
  expect_error(csf::ErrorCode::io, "cannot create the plot directory",
               [&] { csf::match::write_plots(data, file / "plots"); });
  expect_error(csf::ErrorCode::io, "cannot create the plot directory",
               [&] { csf::match::write_plots(data, file); });
}

TEST_F(ReportPlots, ALogWithoutCyclesIsAClearErrorAndWritesNothing) {
  const auto data = log(0);
  expect_error(csf::ErrorCode::config_invalid, "no cycles",
               [&] { csf::match::write_plots(data, dir_ / "plots"); });
  EXPECT_FALSE(fs::exists(dir_ / "plots"));
}

TEST_F(ReportPlots, AMalformedCycleNamesTheCycle) {
  auto data = log();
  data.cycles[3]["players"][1].erase("truth");
  expect_error(csf::ErrorCode::config_invalid, "cycle 3",
               [&] { csf::match::write_plots(data, dir_ / "plots"); });
  data = log();
  data.cycles[4]["ball"] = "here";
  expect_error(csf::ErrorCode::config_invalid, "cycle 4",
               [&] { csf::match::write_plots(data, dir_ / "plots"); });
  EXPECT_FALSE(fs::exists(dir_ / "plots"));
}

TEST_F(ReportPlots, AWindowBelowOneSecondIsRejected) {
  const auto data = log();
  expect_error(csf::ErrorCode::config_invalid, "at least 1",
               [&] { csf::match::write_plots(data, dir_ / "plots", {.trace_seconds = 0.5}); });
  expect_error(csf::ErrorCode::config_invalid, "at least 1",
               [&] { csf::match::write_plots(data, dir_ / "plots", {.trace_seconds = -1.0}); });
}

// The second CS Freiburg team's figures (synthetic_log::opponent_players: every one known).
using ReportOpponent = ReportPlots;

TEST_F(ReportOpponent, ReportsTheSecondTeamsTablesAndLocalization) {
  const auto report = csf::match::compute_report(log(30, 1000, true));
  ASSERT_TRUE(report.opponent.has_value());
  const auto& o = *report.opponent;
  ASSERT_EQ(o.roles.size(), 3u);
  EXPECT_NEAR(o.roles.at("active").kept_mean_s, 1.4, 1e-9);
  EXPECT_NEAR(o.roles.at("strategic").kept_mean_s, 1.6, 1e-9);
  EXPECT_NEAR(o.roles.at("support").kept_mean_s, 3.0, 1e-9);
  EXPECT_EQ(o.roles.at("active").changes, 2);
  EXPECT_EQ(o.roles.at("strategic").changes, 2);
  EXPECT_EQ(o.roles.at("support").changes, 0);
  EXPECT_NEAR(o.roles.at("active").not_unique_per_change_s, 0.0, 1e-9);
  EXPECT_NEAR(o.roles.at("strategic").not_unique_per_change_s, 0.1, 1e-9);
  EXPECT_NEAR(o.roles.at("support").not_unique_per_change_s, 0.0, 1e-9);
  EXPECT_NEAR(o.skills.at("goalkeeper").at("Goalie"), 100.0, 1e-9);
  EXPECT_NEAR(o.skills.at("active").at("GoToBall"), 100.0, 1e-9);
  EXPECT_NEAR(o.skills.at("strategic").at("GoToPos"), 62.5, 1e-9);
  EXPECT_NEAR(o.skills.at("strategic").at("(none)"), 37.5, 1e-9);
  EXPECT_NEAR(o.skills.at("support").at("ObserveBall"), 100.0, 1e-9);
  EXPECT_EQ(o.skills.size(), 4u);
  // The unlocalized player's 5 m do not count; the support player's 0.5 m and 0.1 rad do.
  EXPECT_NEAR(o.mean_error_m, 30 * 0.5 / 110.0, 1e-9);
  EXPECT_NEAR(o.mean_error_deg, 30 * 0.1 / 110.0 * 180.0 / std::numbers::pi, 1e-6);

  const auto json = csf::match::to_json(report);
  ASSERT_TRUE(json.contains("opponent"));
  const auto& oj = json.at("opponent");
  EXPECT_NEAR(oj.at("roles").at("strategic").at("kept_mean_s").get<double>(), 1.6, 1e-9);
  EXPECT_NEAR(oj.at("roles").at("strategic").at("not_unique_per_change_s").get<double>(), 0.1,
              1e-9);
  EXPECT_EQ(oj.at("roles").at("active").at("changes"), 2);
  EXPECT_NEAR(oj.at("skills").at("strategic").at("GoToPos").get<double>(), 62.5, 1e-9);
  EXPECT_NEAR(oj.at("localization").at("mean_error_m").get<double>(), 15.0 / 110.0, 1e-9);
  EXPECT_TRUE(oj.at("localization").contains("mean_error_deg"));
  const std::string text = csf::match::to_text(report);
  const auto section = text.find("second CS Freiburg team");
  ASSERT_NE(section, std::string::npos) << text;
  EXPECT_NE(text.find("strategic: GoToPos", section), std::string::npos) << text;
  EXPECT_NE(text.find("localization error: 0.136 m", section), std::string::npos) << text;
}

TEST_F(ReportOpponent, TheOwnFiguresAndKeysStayAsWithoutTheSecondTeam) {
  const auto with = csf::match::compute_report(log(30, 1000, true));
  const auto without = csf::match::compute_report(log());
  EXPECT_FALSE(without.opponent.has_value());
  auto with_json = csf::match::to_json(with);
  auto without_json = csf::match::to_json(without);
  EXPECT_FALSE(without_json.contains("opponent"));
  EXPECT_EQ(csf::match::to_text(without).find("second CS Freiburg team"), std::string::npos);
  // Only the opponent's name (from the header) and its figures differ.
  EXPECT_EQ(with_json.at("against"), "freiburg");
  EXPECT_EQ(without_json.at("against"), "rushers");
  with_json.erase("opponent");
  with_json.erase("against");
  without_json.erase("against");
  EXPECT_EQ(with_json, without_json);
  // The pictures show the own team only, with or without the second team's records.
  const auto files = csf::match::write_plots(log(30, 1000, true), dir_ / "plots");
  EXPECT_EQ(files.size(), 3u);
}

TEST_F(ReportOpponent, EmptyOpponentRecordsGiveNoOpponentFigures) {
  auto data = log();
  for (auto& c : data.cycles) c["opponent_players"] = nlohmann::json::array();
  const auto report = csf::match::compute_report(data);
  EXPECT_FALSE(report.opponent.has_value());
  EXPECT_FALSE(csf::match::to_json(report).contains("opponent"));
}

TEST_F(ReportOpponent, ACycleLackingTheSecondTeamOrAFieldOfItIsAnError) {
  auto data = log(30, 1000, true);
  data.cycles[7].erase("opponent_players");
  EXPECT_THROW(csf::match::compute_report(data), nlohmann::json::exception);
  data = log(30, 1000, true);
  data.cycles[3]["opponent_players"][2].erase("role");
  EXPECT_THROW(csf::match::compute_report(data), nlohmann::json::exception);
  data = log(30, 1000, true);
  data.cycles[3]["opponent_players"][3]["truth"] = {1.0};  // too short a pose
  EXPECT_THROW(csf::match::compute_report(data), nlohmann::json::exception);
}

}  // namespace
