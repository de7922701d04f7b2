// csf fuse as a user runs it: a good recording, a malformed line in the middle, a missing input
// and a bad config key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/run_command.hpp"

namespace {

using cli_test::run;
namespace fs = std::filesystem;

const char* const kGood =
    R"({"t": 0.0, "robot": 1, "pose": [0, 0, 0], "ball": [1.0, 0.5], "players": [[2, 2]]})"
    "\n"
    R"({"t": 0.0, "robot": 2, "pose": [-1, 1, 0], "ball": [1.02, 0.48], "players": []})"
    "\n"
    R"({"t": 0.0, "robot": 3, "pose": [1, -1, 0], "ball": [-3.0, -2.0]})"
    "\n"
    R"({"t": 0.1, "robot": 1, "pose": [0, 0, 0], "ball": [1.0, 0.5], "players": [[2, 2, 0, 0, 0]]})"
    "\n"
    R"({"t": 0.1, "robot": 2, "pose": [-1, 1, 0], "ball": null})"
    "\n";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class FuseCli : public testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() / ("csf_fuse_cli_" + std::to_string(::getpid()) + "_" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }
  std::vector<nlohmann::json> lines(const std::string& name) const {
    std::vector<nlohmann::json> out;
    std::istringstream in(slurp(path(name)));
    for (std::string l; std::getline(in, l);) out.push_back(nlohmann::json::parse(l));
    return out;
  }
  fs::path dir_;
};

TEST_F(FuseCli, GoodFile) {
  const auto r =
      run("fuse --input " + write("obs.jsonl", kGood) + " --output " + path("out.jsonl"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("5 records read, 0 lines skipped, 2 output lines, 1 of 4 ball sightings "
                       "rejected (25.0%)"),
            std::string::npos)
      << r.out;
  const auto out = lines("out.jsonl");
  ASSERT_EQ(out.size(), 2u);
  EXPECT_DOUBLE_EQ(out[1]["t"].get<double>(), 0.1);
  EXPECT_TRUE(out[0]["ball"].is_object());
  EXPECT_EQ(out[0]["rejected"], nlohmann::json::parse(R"([{"robot": 3, "kind": "ball"}])"));
  EXPECT_EQ(out[0]["players"].size(), 4u);
  // Same input, same bytes; --quiet keeps stderr empty; '-' is stdout.
  const auto q = run("fuse --quiet --input " + path("obs.jsonl") + " --output -");
  ASSERT_EQ(q.status, 0) << q.out;
  EXPECT_EQ(q.out, slurp(path("out.jsonl")));
}

TEST_F(FuseCli, MalformedLineIsReportedAndSkipped) {
  std::string text = kGood;
  text.insert(text.find("\n") + 1, "{\"t\": 0.0, \"robot\": 2, \"pose\": [1, 2]}\n");
  const auto r = run("fuse --input " + write("obs.jsonl", text) + " --output " + path("out.jsonl"));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("error: " + path("obs.jsonl") +
                       ": line 2: 'pose' must be an array of 3 numbers (line skipped)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("5 records read, 1 lines skipped, 2 output lines"), std::string::npos)
      << r.out;
  EXPECT_EQ(lines("out.jsonl").size(), 2u);
}

TEST_F(FuseCli, MissingInputIsExit2) {
  const auto r = run("fuse --input " + path("none.jsonl") + " --output " + path("out.jsonl"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("error: " + path("none.jsonl") + ": cannot open for reading"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(run("fuse --output " + path("out.jsonl")).status, 2);
}

TEST_F(FuseCli, BadConfigKeyIsExit1WithPlace) {
  const auto cfg = write("fuse.toml",
                         "[ball_filter]\ngate_distance = 0.4\n\n[ball_filter.grid]\n"
                         "  cellsize = 0.1\n");
  const auto r = run("fuse --input " + write("obs.jsonl", kGood) + " --config " + cfg +
                     " --output " + path("out.jsonl"));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("error: " + cfg + ":5:3: unknown key 'ball_filter.grid.cellsize'"),
            std::string::npos)
      << r.out;
  const auto bad = write("bad.toml", "[player_tracker]\ntrack_timeout = 0\n");
  const auto v = run("fuse --input " + path("obs.jsonl") + " --config " + bad + " --output " +
                     path("out.jsonl"));
  EXPECT_EQ(v.status, 1) << v.out;
  EXPECT_NE(v.out.find("error: player_tracker.track_timeout = 0 must be"), std::string::npos)
      << v.out;
}

}  // namespace
