// RoleUtilities with `watch` through the test kit: an edited field file takes effect from the
// next cycle; a broken edit is reported once and the old fields keep running; fixing it reloads.
// The files are a temporary copy of fields/definitions; modification times are set explicitly
// (no sleeping, and file systems with coarse stamps still see every edit).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <csf/strategy/representations.hpp>
#include <csf/testing/log_capture.hpp>

#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using csf::model::Role;
using csf::strategy::Fallback;
using csf::strategy::RoleUtilityEstimate;
using csf::testing::ComponentHarness;
using csf::testing::LogCapture;
using namespace csf::strategy::test;

csf::model::TrackedObject at(double x, double y, csf::model::ObjectIdentity who,
                             std::uint8_t player) {
  csf::model::TrackedObject t;
  t.identity = who;
  t.player = player;
  t.state << x, y, 0.0, 0.0, 0.0;
  return t;
}

// Player 2 with the ball ahead and to its left: the strategic pose faces the ball, which is
// far from the bearing to the opponent goal.
csf::model::WorldModel world() {
  csf::model::WorldModel w;
  w.localized = true;
  w.self = at(-0.5, 1.0, csf::model::ObjectIdentity::self, 2);
  w.ball = csf::model::BallEstimate{at(1.0, 2.0, csf::model::ObjectIdentity::ball, 0)};
  w.teammates.push_back({at(-4.2, 0, csf::model::ObjectIdentity::teammate, 1)});
  w.opponents.push_back({at(2.0, 0.0, csf::model::ObjectIdentity::opponent, 0)});
  return w;
}

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class WatchedFields : public testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("csf_role_utilities_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* role : {"active", "strategic", "support"}) {
      const std::string name = std::string(role) + ".toml";
      fs::copy_file(fs::path(CSF_FIELDS_DEFINITIONS_DIR) / name, dir_ / name);
    }
    shipped_ = read(dir_ / "strategic.toml");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Rewrites strategic.toml and moves its time stamp forward by a second per edit.
  void write_strategic(const std::string& text) {
    const fs::path file = dir_ / "strategic.toml";
    std::ofstream(file) << text;
    fs::last_write_time(file, fs::file_time_type::clock::now() + std::chrono::seconds(++edits_));
  }
  // The shipped strategic field, facing `facing` instead of the ball.
  std::string strategic_facing(const std::string& facing) const {
    std::string text = shipped_;
    const std::string key = "facing = \"ball\"";
    text.replace(text.find(key), key.size(), "facing = \"" + facing + "\"");
    return text;
  }

  ComponentHarness harness(bool watch) {
    return ComponentHarness(plugin().registry(), "RoleUtilities",
                            {{"fields", dir_.string()}, {"watch", watch}});
  }
  // One cycle; the strategic preferred pose.
  csf::model::Pose2D strategic(ComponentHarness& h) {
    h.put(world());
    h.put(csf::model::TeamInbox{});
    h.put(Fallback{});
    h.tick();
    EXPECT_TRUE(h.get<RoleUtilityEstimate>().valid);
    return h.get<RoleUtilityEstimate>().preferred_pose[idx(Role::strategic)];
  }

  fs::path dir_;
  std::string shipped_;
  int edits_ = 0;
};

// The bearing from a pose to the ball and to the opponent goal's centre.
double to_ball(const csf::model::Pose2D& p) {
  return std::atan2(2.0 - p.y, 1.0 - p.x);
}
double to_goal(const csf::model::Pose2D& p) {
  return std::atan2(0.0 - p.y, 4.5 - p.x);
}

TEST_F(WatchedFields, AnEditedFieldFileTakesEffectFromTheNextCycle) {
  ComponentHarness h = harness(true);
  const auto before = strategic(h);
  EXPECT_NEAR(before.theta, to_ball(before), 1e-9);
  ASSERT_GT(std::abs(to_ball(before) - to_goal(before)), 0.3);  // the edit must show
  write_strategic(strategic_facing("opponent_goal"));
  const auto after = strategic(h);
  EXPECT_NEAR(after.theta, to_goal(after), 1e-9);
}

TEST_F(WatchedFields, ABrokenEditIsReportedOnceAndTheOldFieldsKeepRunningUntilFixed) {
  ComponentHarness h = harness(true);
  const auto before = strategic(h);
  LogCapture log;
  write_strategic(strategic_facing("sideways"));  // not a facing: invalid
  for (int k = 0; k < 3; ++k) {
    const auto p = strategic(h);
    EXPECT_NEAR(p.theta, to_ball(p), 1e-9) << "the old field runs";
    EXPECT_NEAR(p.x, before.x, 1e-9);
    EXPECT_NEAR(p.y, before.y, 1e-9);
  }
  EXPECT_EQ(log.count("cannot be read; the running fields stay"), 1u) << log.text();
  EXPECT_NE(log.text().find("strategic.toml"), std::string::npos) << log.text();
  EXPECT_NE(log.text().find("sideways"), std::string::npos) << log.text();
  // Another bad version (no longer TOML) is reported again, once.
  write_strategic("role = \"strategic\"\n[area\n");
  strategic(h);
  strategic(h);
  EXPECT_EQ(log.count("cannot be read; the running fields stay"), 2u) << log.text();
  // Fixed: read again, and the edit in it applies.
  write_strategic(strategic_facing("opponent_goal"));
  const auto fixed = strategic(h);
  EXPECT_NEAR(fixed.theta, to_goal(fixed), 1e-9);
  EXPECT_EQ(log.count("RoleUtilities: reloaded"), 1u) << log.text();
}

TEST_F(WatchedFields, AMissingFileIsReportedAndTheOldFieldsKeepRunning) {
  ComponentHarness h = harness(true);
  const auto before = strategic(h);
  LogCapture log;
  fs::remove(dir_ / "support.toml");
  const auto p = strategic(h);
  EXPECT_NEAR(p.x, before.x, 1e-9);
  EXPECT_NEAR(p.theta, before.theta, 1e-9);
  EXPECT_NE(log.text().find("support.toml"), std::string::npos) << log.text();
}

TEST_F(WatchedFields, WithoutWatchAnEditChangesNothing) {
  ComponentHarness h = harness(false);
  const auto before = strategic(h);
  write_strategic(strategic_facing("opponent_goal"));
  const auto after = strategic(h);
  EXPECT_NEAR(after.theta, before.theta, 1e-12);
  EXPECT_NEAR(after.theta, to_ball(after), 1e-9);
}

TEST_F(WatchedFields, ABrokenFileIsStillRefusedAtStartWithWatch) {
  write_strategic(strategic_facing("sideways"));
  try {
    ComponentHarness h = harness(true);
    FAIL() << "configured";
  } catch (const csf::Error& e) {
    EXPECT_NE(std::string(e.what()).find("strategic.toml"), std::string::npos) << e.what();
  }
}

}  // namespace
