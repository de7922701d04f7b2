// csf lint, csf ebn eval as a user runs them: exit statuses, formats, plugin checks (E007).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "apps/run_command.hpp"

namespace {

using cli_test::run;
namespace fs = std::filesystem;

class LintCli : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("csf_lint_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

const char* kGood = R"(network n {
  proposition have_ball;
  proposition scored;
  goal score { condition: scored; }
  module Drive { skill: GoToPose; pre: not have_ball; effect: have_ball 0.5; params { k_rho = 1.2; max_speed = 0.5 m/s; } }
  module Shoot { skill: GoToPose; pre: have_ball; effect: scored 0.5; }
}
)";

TEST_F(LintCli, ExitStatusZeroOneAndTwo) {
  const auto good = write("good.ebn", kGood);
  auto r = run("lint " + good);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("1 file checked: 0 errors, 0 warnings"), std::string::npos) << r.out;

  const auto bad = write("bad.ebn", "network n {\n  goal g { condition: nope; }\n}\n");
  r = run("lint " + bad);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find(bad + ":2:23: error[E002]: unknown proposition 'nope'"), std::string::npos)
      << r.out;

  r = run("lint " + (dir_ / "missing.ebn").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(run("lint").status, 2);  // no file: usage
  EXPECT_EQ(run("lint --format xml " + good).status, 2);
}

TEST_F(LintCli, WarningsPassUnlessWerror) {
  const auto warn =
      write("warn.ebn",
            "network n {\n  proposition p;\n  proposition unused;\n  goal g { condition: p; }\n"
            "  module M { skill: S; effect: p 0.5; }\n}\n");
  EXPECT_EQ(run("lint " + warn).status, 0);
  const auto r = run("lint --werror " + warn);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("error[W101]"), std::string::npos) << r.out;
}

TEST_F(LintCli, JsonFormatIsAnArrayOfDiagnostics) {
  const auto bad = write("bad.ebn", "network n {\n  proposition p\n}\n");
  const auto r = run("lint --format json " + bad, false);
  EXPECT_EQ(r.status, 1);
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["file"], bad);
  EXPECT_EQ(j[0]["line"], 2);
  EXPECT_EQ(j[0]["column"], 16);
  EXPECT_EQ(j[0]["code"], "E001");
  EXPECT_EQ(j[0]["severity"], "error");
  EXPECT_TRUE(j[0].contains("end_line"));
  EXPECT_TRUE(j[0].contains("end_column"));
}

TEST_F(LintCli, TheShippedNetworksLintCleanAgainstTheShippedSkills) {
  // Every module's skill exists as a plugin and accepts the module's params (issue 7).
  const auto r =
      run(fmt::format("lint {0}/networks/field_player.ebn {0}/networks/goalkeeper.ebn "
                      "--plugins {1}",
                      CSF_SOURCE_DIR, CSF_BUILD_PLUGIN_DIR));
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("2 files checked: 0 errors, 0 warnings"), std::string::npos) << r.out;
}

TEST_F(LintCli, PluginsTakesOneDirectoryAndTheFilesAfterItAreLinted) {
  // "--plugins DIR a b": DIR is the plugin directory, a and b are both linted (a greedy option
  // took a for a plugin library and refused it).
  const auto a = write("a.ebn", kGood);
  const auto b = write("b.ebn", kGood);
  const auto r = run(fmt::format("lint --plugins {} {} {}", CSF_BUILD_PLUGIN_DIR, a, b));
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("2 files checked: 0 errors, 0 warnings"), std::string::npos) << r.out;
  // Repeated, it takes one directory each time.
  const auto twice =
      run(fmt::format("lint --plugins {0} --plugins {0} {1} {2}", CSF_BUILD_PLUGIN_DIR, a, b));
  EXPECT_EQ(twice.status, 0) << twice.out;
  EXPECT_NE(twice.out.find("2 files checked"), std::string::npos) << twice.out;
}

TEST_F(LintCli, PluginsCheckSkillsAndTheirParameters) {
  const auto good = write("good.ebn", kGood);
  auto r = run(fmt::format("lint --plugins {} {}", CSF_BUILD_PLUGIN_DIR, good));
  EXPECT_EQ(r.status, 0) << r.out;
  const auto bad = write("skills.ebn", R"(network n {
  proposition p;
  goal g { condition: p; }
  module A { skill: GoToPoze; effect: p 0.5; }
  module B { skill: GoToPose; effect: p 0.5; params { k_roh = 1.0; max_speed = 90 deg; k_rho = 50.0; allow_reverse = 1; } }
}
)");
  r = run(fmt::format("lint --format json --plugins {} {}", CSF_BUILD_PLUGIN_DIR, bad), false);
  EXPECT_EQ(r.status, 1);
  const auto j = nlohmann::json::parse(r.out);
  std::vector<std::string> messages;
  for (const auto& d : j)
    messages.push_back(d["code"].get<std::string>() + " " + d["message"].get<std::string>());
  EXPECT_EQ(
      messages,
      (std::vector<std::string>{
          "E007 unknown skill 'GoToPoze'; did you mean 'GoToPose'?",
          "E007 skill 'GoToPose' has no parameter 'k_roh'; did you mean 'k_rho'?",
          "E007 parameter 'max_speed' of skill 'GoToPose' is a speed (m/s), not a number with a "
          "unit",
          "E004 GoToPose: parameter 'k_rho' = 50 is out of range; allowed: [0.01, 10] 1/s",
          "E007 parameter 'allow_reverse' of skill 'GoToPose' is a boolean, not a plain number"}));
  // Without --plugins the skills are not checked.
  EXPECT_EQ(run("lint " + bad).status, 0);
}

TEST_F(LintCli, EbnEvalPrintsTheDecisionAsJson) {
  const auto net = write("n.ebn", kGood);
  const auto state = write("state.json", R"({"propositions": {"have_ball": 1}, "features": {}})");
  auto r = run(fmt::format("ebn eval {} --state {}", net, state), false);
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["selected"], nlohmann::json::array({"Shoot"}));
  EXPECT_TRUE(j["iteration"].is_number_integer());
  EXPECT_TRUE(j["theta"].is_number());
  ASSERT_EQ(j["goals"].size(), 1u);
  EXPECT_EQ(j["goals"][0]["name"], "score");
  EXPECT_DOUBLE_EQ(j["goals"][0]["motivation"].get<double>(), 1.0);
  ASSERT_EQ(j["modules"].size(), 2u);
  for (const char* key : {"name", "activation", "per_goal", "executability", "h"}) {
    EXPECT_TRUE(j["modules"][0].contains(key)) << key;
  }
  EXPECT_FALSE(j.contains("trace"));
  r = run(fmt::format("ebn eval {} --state {} --trace --decisions 3", net, state), false);
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["decisions"].size(), 3u);
  EXPECT_GE(j["trace"].size(), 1u);
  EXPECT_TRUE(j["trace"][0].contains("modules"));
}

TEST_F(LintCli, EbnEvalRefusesBadStatesClearly) {
  const auto net = write("n.ebn", kGood);
  auto r = run(fmt::format("ebn eval {} --state {}", net,
                           write("s1.json", R"({"propositions": {"have_bal": 1}})")));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("the network has no proposition 'have_bal'; did you mean 'have_ball'?"),
            std::string::npos)
      << r.out;
  r = run(fmt::format("ebn eval {} --state {}", net, write("s2.json", "{ not json")));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("not valid JSON"), std::string::npos) << r.out;
  r = run(fmt::format("ebn eval {} --state {}", net,
                      write("s3.json", R"({"propositions": {"have_ball": 3}})")));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("outside [0, 1]"), std::string::npos) << r.out;
  r = run(fmt::format("ebn eval {} --state {}", net, (dir_ / "none.json").string()));
  EXPECT_EQ(r.status, 2);
  const auto derived = write(
      "d.ebn",
      "network n {\n  proposition near = ball.distance < 1 m;\n  goal g { condition: near; }\n"
      "  module M { skill: S; effect: near 0.5; }\n}\n");
  r = run(fmt::format("ebn eval {} --state {}", derived, write("s4.json", R"({"features": {}})")));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("the state lacks features the network reads: ball.distance"),
            std::string::npos)
      << r.out;
}

}  // namespace
