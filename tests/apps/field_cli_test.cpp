// csf field render as a user runs it: a picture per role with the preferred pose where the
// printed line says, and the failure paths (missing or garbled scene, broken definition, unknown
// role, unwritable output) with their exit codes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "apps/run_command.hpp"
#include "csf/sim/render.hpp"

namespace {

using cli_test::run;
namespace fs = std::filesystem;

const std::string kFields = std::string(CSF_SOURCE_DIR) + "/fields";
const std::string kScene = kFields + "/scenes/fig9_11.toml";

class FieldCli : public testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() / ("csf_field_cli_" + std::to_string(::getpid()) + "_" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  fs::path dir_;
};

TEST_F(FieldCli, DrawsEachRoleWithThePreferredPoseWhereItSaysItIs) {
  for (const std::string role : {"active", "strategic", "support"}) {
    const auto r = run(
        "field render --scene " + kScene + " --role " + role + " -o " + path(role + ".png"), false);
    ASSERT_EQ(r.status, 0) << r.out;
    double x = 0, y = 0;
    const auto at = r.out.find("x = ");
    ASSERT_NE(at, std::string::npos) << r.out;
    ASSERT_EQ(std::sscanf(r.out.c_str() + at, "x = %lf m, y = %lf m", &x, &y), 2) << r.out;
    EXPECT_EQ(r.out.rfind(role + " pose of own-", 0), 0u) << r.out;

    const auto picture = csf::sim::read_png(path(role + ".png"));
    ASSERT_TRUE(picture.has_value());
    EXPECT_EQ(picture->width, 880);
    EXPECT_EQ(picture->height, 480);
    // The red marker of the preferred pose (x, y are printed to 1 cm, the dot is 9 cm).
    const auto px = csf::sim::to_pixel(csf::sim::Field::rules_2001(), {x, y});
    const auto c = picture->at(static_cast<int>(px.x()), static_cast<int>(px.y()));
    ASSERT_TRUE(c.has_value());
    EXPECT_GT(c->r, 0.8) << role;
    EXPECT_LT(c->g, 0.3) << role;
    EXPECT_LT(c->b, 0.3) << role;
  }
}

TEST_F(FieldCli, MissingSceneIsAnIoError) {
  const auto r =
      run("field render --scene " + path("none.toml") + " --role active -o " + path("a.png"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(path("none.toml") + ": cannot read"), std::string::npos) << r.out;
}

TEST_F(FieldCli, GarbledSceneIsAnInputErrorWithItsPlace) {
  write("bad.toml", "[ball]\nposition = [1.0, 2.0\n");
  auto r = run("field render --scene " + path("bad.toml") + " --role active -o " + path("a.png"));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find(path("bad.toml") + ":"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("TOML syntax error"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(path("a.png")));
}

TEST_F(FieldCli, BrokenDefinitionNamesFileAndKey) {
  fs::create_directories(dir_ / "defs");
  write("defs/support.toml",
        "role = \"support\"\n[term.clear]\nkind = \"repel_players\"\ndistance = -1.0\n");
  const auto r = run("field render --scene " + kScene + " --role support --definitions " +
                     path("defs") + " -o " + path("s.png"));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find(path("defs/support.toml") +
                       ":4:12: error: 'term.clear.distance' = -1 is out of range"),
            std::string::npos)
      << r.out;
}

TEST_F(FieldCli, UnknownRoleAndUnwritableOutputAreUsageOrIoErrors) {
  auto r = run("field render --scene " + kScene + " --role goalie -o " + path("g.png"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("unknown role 'goalie'"), std::string::npos) << r.out;
  r = run("field render --scene " + kScene + " --role active -o " + path("no/such/dir/a.png"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("cannot write picture"), std::string::npos) << r.out;
}

}  // namespace
