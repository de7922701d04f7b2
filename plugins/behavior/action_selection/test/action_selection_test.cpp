// ActionSelection through the test kit: the shipped field-player network decides from the
// inputs it is given, missing inputs and broken networks are reported, and --watch swaps in an
// edited file between cycles while a broken or incompatible edit leaves the old one running.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include <csf/dsl/action_selection.hpp>
#include <csf/dsl/compiler.hpp>
#include <csf/error.hpp>
#include <csf/features.hpp>
#include <csf/model/behavior.hpp>
#include <csf/model/motion.hpp>
#include <csf/testing/harness.hpp>
#include <csf/testing/log_capture.hpp>

namespace {

namespace fs = std::filesystem;
using csf::model::ActionState;
using csf::model::BehaviorInputs;
using csf::model::SkillSelection;
using csf::testing::ComponentHarness;

const csf::testing::PluginUnderTest& plugin() {
  static const csf::testing::PluginUnderTest p(CSF_ACTION_SELECTION_PLUGIN);
  return p;
}

const std::string kFieldPlayer = std::string(CSF_NETWORKS_DIR) + "/field_player.ebn";

// Every known input at a neutral value: nothing seen, far from everything.
BehaviorInputs neutral() {
  BehaviorInputs in;
  for (const auto& f : csf::FeatureRegistry::builtin_propositions().all()) in.set(f.name, 0.0);
  for (const auto& f : csf::FeatureRegistry::builtin().all()) in.set(f.name, 5.0);
  for (const char* angle : {"ball.angle", "goal.angle", "self.preferred_pose_angle"}) {
    in.set(angle, 0.0);
  }
  for (const char* time : {"self.stall_time", "self.penalty_area_time", "ball.age"}) {
    in.set(time, 0.0);
  }
  return in;
}

std::string selected(ComponentHarness& h, const BehaviorInputs& in) {
  h.put(in);
  h.tick();
  return h.get<SkillSelection>().skill;
}

TEST(ActionSelection, TheFieldPlayerSearchesAnUnseenBallAndGoesForASeenOne) {
  ComponentHarness h(plugin().registry(), "ActionSelection", {{"network", kFieldPlayer}});
  BehaviorInputs in = neutral();
  in.set("role_active", 1.0);
  EXPECT_EQ(selected(h, in), "SearchBall");
  EXPECT_EQ(h.get<ActionState>().skill, "SearchBall");
  EXPECT_GT(h.get<ActionState>().activation, 0.0);
  in.set("ball_seen", 1.0);
  in.set("ball.distance", 3.0);
  std::string module;
  for (int k = 0; k < 5; ++k) module = selected(h, in);
  EXPECT_EQ(module, "GoToBall");
}

TEST(ActionSelection, AMissingInputIsAnErrorNamingIt) {
  ComponentHarness h(plugin().registry(), "ActionSelection", {{"network", kFieldPlayer}});
  BehaviorInputs in = neutral();
  in.values.erase("ball_seen");
  h.put(in);
  try {
    h.tick();
    FAIL() << "no error";
  } catch (const csf::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'ball_seen'"), std::string::npos) << e.what();
  }
}

class WatchedNetwork : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("csf_action_selection_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    file_ = dir_ / "w.ebn";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes the network and moves its time stamp forward (file systems with coarse stamps).
  void write(const std::string& get_pre, const std::string& search_params = "") {
    std::ofstream(file_) << "network w {\n"
                         << "  proposition ball_seen;\n  proposition have_ball;\n"
                         << "  goal g { condition: have_ball; importance: 1.0; }\n"
                         << "  module Get { skill: GetBall; pre: " << get_pre
                         << "; effect: have_ball 0.9; }\n"
                         << "  module Search { skill: SearchBall; pre: not ball_seen;"
                         << " effect: ball_seen 0.9;" << search_params << " }\n"
                         << "}\n";
    fs::last_write_time(file_, fs::file_time_type::clock::now() + std::chrono::seconds(++edits_));
  }
  void write_text(const std::string& text) {
    std::ofstream(file_) << text;
    fs::last_write_time(file_, fs::file_time_type::clock::now() + std::chrono::seconds(++edits_));
  }

  fs::path dir_, file_;
  int edits_ = 0;
};

TEST_F(WatchedNetwork, AnEditedNetworkRunsFromTheNextCycle) {
  write("ball_seen");
  ComponentHarness h(plugin().registry(), "ActionSelection",
                     {{"network", file_.string()}, {"watch", true}});
  BehaviorInputs in = neutral();
  in.set("ball_seen", 1.0);
  EXPECT_EQ(selected(h, in), "Get");
  write("ball_seen and have_ball");  // Get is no longer executable; Search still feeds it
  in.set("ball_seen", 0.0);
  // The new network starts from zero activations: it may take a few decisions to select.
  std::string module;
  for (int k = 0; k < 5 && module.empty(); ++k) module = selected(h, in);
  EXPECT_EQ(module, "Search");
  EXPECT_EQ(h.get<ActionState>().networks, 2u);
}

TEST_F(WatchedNetwork, ABrokenEditIsReportedAndTheOldNetworkKeepsRunning) {
  write("ball_seen");
  ComponentHarness h(plugin().registry(), "ActionSelection",
                     {{"network", file_.string()}, {"watch", true}});
  BehaviorInputs in = neutral();
  in.set("ball_seen", 1.0);
  EXPECT_EQ(selected(h, in), "Get");
  csf::testing::LogCapture log;
  write_text("network w {\n  module Get { skill: GetBall; pre: ; }\n");
  EXPECT_EQ(selected(h, in), "Get");
  EXPECT_EQ(selected(h, in), "Get");
  EXPECT_EQ(h.get<ActionState>().networks, 1u);
  EXPECT_EQ(log.count("does not compile; the running network stays"), 1u) << log.text();
  // Changed module params need new skill instances: refused too.
  write("ball_seen", " params { turn_speed = 1.0 rad/s; }");
  EXPECT_EQ(selected(h, in), "Get");
  EXPECT_EQ(h.get<ActionState>().networks, 1u);
  EXPECT_EQ(log.count("changes the modules or their params"), 1u) << log.text();
}

TEST_F(WatchedNetwork, WithoutWatchAnEditChangesNothing) {
  write("ball_seen");
  ComponentHarness h(plugin().registry(), "ActionSelection", {{"network", file_.string()}});
  BehaviorInputs in = neutral();
  in.set("ball_seen", 1.0);
  EXPECT_EQ(selected(h, in), "Get");
  write("not ball_seen");
  EXPECT_EQ(selected(h, in), "Get");
}

TEST_F(WatchedNetwork, ANetworkThatDoesNotCompileIsRefusedAtStartWithItsDiagnostics) {
  write_text("network w {\n  module Get { skill: GetBall; pre: ; }\n");
  try {
    ComponentHarness h(plugin().registry(), "ActionSelection", {{"network", file_.string()}});
    FAIL() << "configured";
  } catch (const csf::Error& e) {
    EXPECT_NE(std::string(e.what()).find("w.ebn:2:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ComponentHarness(plugin().registry(), "ActionSelection"), csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "ActionSelection",
                                {{"network", (dir_ / "missing.ebn").string()}}),
               csf::Error);
}

TEST_F(WatchedNetwork, AnInputTheWorldModelDoesNotOfferIsRefusedAtStart) {
  write_text(
      "network w {\n  proposition dragons_ahead;\n  goal g { condition: dragons_ahead; }\n"
      "  module M { skill: SearchBall; pre: not dragons_ahead; effect: dragons_ahead 0.5; }\n}\n");
  try {
    ComponentHarness h(plugin().registry(), "ActionSelection", {{"network", file_.string()}});
    FAIL() << "configured";
  } catch (const csf::Error& e) {
    EXPECT_NE(std::string(e.what()).find("dragons_ahead"), std::string::npos) << e.what();
  }
}

TEST(SkillInstances, OnePerModuleNamedAfterItWithItsParams) {
  const auto result = csf::dsl::compile_file(kFieldPlayer);
  ASSERT_TRUE(result.ok());
  const auto instances = csf::dsl::skill_instances(*result.network);
  ASSERT_EQ(instances.size(), result.network->modules.size());
  bool found = false;
  for (const auto& c : instances) {
    if (c.name != "GoToBall") continue;
    found = true;
    EXPECT_EQ(c.type, "GoToBall");
    ASSERT_EQ(c.parameters.size(), 2u);
    EXPECT_EQ(c.parameters[0].name, "max_speed");
  }
  EXPECT_TRUE(found);
}

}  // namespace
