// csf fuse as a user runs it: a good recording, a malformed line in the middle, a missing input
// and a bad config key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <csf/sim/field.hpp>
#include <csf/sim/render.hpp>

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

namespace {

TEST_F(FuseCli, GridPicturesShowTheGridAndTheSightings) {
  const auto obs = write("obs.jsonl", kGood);
  const auto r = run("fuse --input " + obs + " --output " + path("out.jsonl") +
                     " --grid-pictures " + path("grid") + " --grid-every 0");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("2 grid pictures written to " + path("grid")), std::string::npos) << r.out;
  const fs::path first = fs::path(path("grid")) / "grid_00000000.png";
  ASSERT_TRUE(fs::exists(first));
  ASSERT_TRUE(fs::exists(fs::path(path("grid")) / "grid_00000100.png"));
  const auto picture = csf::sim::read_png(first);
  ASSERT_TRUE(picture.has_value());
  const csf::sim::Field field = csf::sim::Field::rules_2001();
  const auto at = [&](double x, double y) {
    const Eigen::Vector2d q = csf::sim::to_pixel(field, {x, y});
    return picture->at(static_cast<int>(q.x()), static_cast<int>(q.y())).value();
  };
  // Robot 3's sighting far from the others was rejected: a red dot.
  const auto rejected = at(-3.0, -2.0);
  EXPECT_GT(rejected.r, 0.9);
  EXPECT_LT(rejected.g, 0.2);
  // Away from everything the grid is nearly empty after two agreeing sightings: carpet.
  const auto empty = at(3.5, -2.0);
  EXPECT_NEAR(empty.g, csf::sim::colours::carpet.g, 0.05);
  // Around the fused ball (1.0, 0.5) the grid's peak shows as yellow heat over the carpet; far
  // from every sighting there is none.
  const auto yellow_pixels = [&](double x, double y) {
    int n = 0;
    for (double dx = -0.35; dx <= 0.35; dx += 0.0125) {
      for (double dy = -0.35; dy <= 0.35; dy += 0.0125) {
        const auto c = at(x + dx, y + dy);
        if (c.r > 0.6 && c.g > 0.6 && c.b < 0.4) ++n;
      }
    }
    return n;
  };
  EXPECT_GT(yellow_pixels(1.0, 0.5), 20);
  EXPECT_EQ(yellow_pixels(3.0, -1.0), 0);

  // One picture a second: only the first step.
  const auto once = run("fuse -q --input " + obs + " --output " + path("out.jsonl") +
                        " --grid-pictures " + path("once"));
  ASSERT_EQ(once.status, 0) << once.out;
  EXPECT_EQ(std::distance(fs::directory_iterator(path("once")), fs::directory_iterator{}), 1);
}

TEST_F(FuseCli, GridPicturesIntoAFileIsExit2) {
  const auto obs = write("obs.jsonl", kGood);
  const auto r =
      run("fuse --input " + obs + " --output " + path("out.jsonl") + " --grid-pictures " + obs);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("cannot create directory"), std::string::npos) << r.out;
  EXPECT_EQ(run("fuse --input " + obs + " --output " + path("out.jsonl") + " --grid-pictures " +
                path("g") + " --field 2003")
                .status,
            2);
}

}  // namespace
