// csf sim as a user runs it: truth and sensor files (goal sightings included), same seed same
// bytes, pictures, and the failure paths (bad scenario, missing file, unknown robot, unwritable
// output).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "apps/run_command.hpp"

namespace {

using cli_test::run;
namespace fs = std::filesystem;

const std::string kKickoff = std::string(CSF_SOURCE_DIR) + "/sim/scenarios/kickoff_4v4.toml";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class SimCli : public testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() / ("csf_sim_cli_" + std::to_string(::getpid()) + "_" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(SimCli, SameSeedSameBytes) {
  auto a = run("sim --scenario " + kKickoff + " --seed 4 --seconds 3 --truth " + path("a.jsonl") +
               " --sensors " + path("sa.jsonl"));
  ASSERT_EQ(a.status, 0) << a.out;
  EXPECT_NE(a.out.find("30 cycles"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("real time"), std::string::npos) << a.out;
  auto b = run("sim --scenario " + kKickoff + " --seed 4 --seconds 3 --truth " + path("b.jsonl") +
               " --sensors " + path("sb.jsonl") + " --quiet");
  ASSERT_EQ(b.status, 0) << b.out;
  EXPECT_TRUE(b.out.empty()) << b.out;
  const std::string truth = slurp(path("a.jsonl"));
  EXPECT_EQ(std::count(truth.begin(), truth.end(), '\n'), 31);
  EXPECT_EQ(truth, slurp(path("b.jsonl")));
  EXPECT_EQ(slurp(path("sa.jsonl")), slurp(path("sb.jsonl")));
  EXPECT_EQ(
      truth.rfind(
          R"({"t":0.000,"ball":[0.000000,0.000000,0.000000,0.000000],"robots":[{"id":"own-keeper","team":0,)",
          0),
      0u);
}

// The kick-off's own-2 stands still at (−2.5, 1.2) facing +x, opp-2 at (1.5, 1.0) facing −x: each
// has the other team's goal (goal-line centre (±4.5, 0)) in view, the own goal behind it. With the
// default figures (σ = 2°, 5% misses) the sightings lie within a few σ of the true bearing.
TEST_F(SimCli, SensorLinesHoldGoalSightingsWithPlausibleBearings) {
  auto r = run("sim --scenario " + kKickoff + " --seed 2 --seconds 1 --quiet --sensors " +
               path("s.jsonl"));
  ASSERT_EQ(r.status, 0) << r.out;
  struct Expected {
    std::string colour;
    double bearing;
    int seen = 0;
  };
  std::map<std::string, Expected> expected = {
      {"own-2", {"blue", std::atan2(-1.2, 7.0)}},
      {"opp-2", {"yellow", std::atan2(1.0, 6.0)}},
  };
  constexpr double kSigma = 0.035;
  std::istringstream lines(slurp(path("s.jsonl")));
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    ++n;
    const auto j = nlohmann::json::parse(line);
    ASSERT_TRUE(j["goals"].is_array()) << line;
    EXPECT_LE(j["goals"].size(), 2u) << line;
    const auto it = expected.find(j["robot"].get<std::string>());
    if (it == expected.end()) continue;
    for (const auto& g : j["goals"]) {
      EXPECT_EQ(g["colour"], it->second.colour) << line;
      EXPECT_NEAR(g["bearing"].get<double>(), it->second.bearing, 5 * kSigma) << line;
      EXPECT_NEAR(g["bearing_variance"].get<double>(), kSigma * kSigma, 1e-9) << line;
      ++it->second.seen;
    }
  }
  EXPECT_EQ(n, 10 * 8);  // ten cycles, eight robots
  // Ten looks each, 5% missed: fewer than 6 sightings has a probability below 1e-4.
  for (const auto& [robot, e] : expected) EXPECT_GE(e.seen, 6) << robot;
}

TEST_F(SimCli, TruthToStdout) {
  auto r = run("sim --scenario " + kKickoff + " --seconds 0.5 --truth - --quiet", false);
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 6);
}

TEST_F(SimCli, RendersStatesAndTrace) {
  auto r = run("sim --scenario " + kKickoff + " --seconds 2 --render " + path("pictures") +
               " --render-sensors own-3");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* name :
       {"start.png", "end.png", "trace.png", "start.svg", "end.svg", "trace.svg"}) {
    const fs::path p = dir_ / "pictures" / name;
    ASSERT_TRUE(fs::exists(p)) << p;
    EXPECT_GT(fs::file_size(p), 1000u) << p;
  }
  EXPECT_EQ(slurp(dir_ / "pictures" / "start.png").substr(1, 3), "PNG");
}

TEST_F(SimCli, BadScenarioIsReportedAtItsLineAndNothingRuns) {
  std::ofstream(path("bad.toml")) << "[[robot]]\nname = \"x\"\npose = [9.0, 0.0, 0.0]\nspeed = 3\n";
  auto r = run("sim --scenario " + path("bad.toml") + " --truth " + path("t.jsonl"));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find(path("bad.toml") + ":4:1: error: unknown key 'robot.speed'"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("nothing was run"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(path("t.jsonl")));
}

TEST_F(SimCli, UsageAndIoErrors) {
  EXPECT_EQ(run("sim --scenario " + path("missing.toml")).status, 2);
  EXPECT_EQ(run("sim").status, 2);  // --scenario is required
  EXPECT_EQ(run("sim --scenario " + kKickoff + " --seconds -1").status, 2);
  auto r = run("sim --scenario " + kKickoff + " --seconds 1 --render " + path("p") +
               " --render-sensors nobody");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("no robot 'nobody'"), std::string::npos) << r.out;
  r = run("sim --scenario " + kKickoff + " --seconds 1 --truth /nonexistent/dir/t.jsonl");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("/nonexistent/dir/t.jsonl: cannot open for writing"), std::string::npos)
      << r.out;
}

}  // namespace
