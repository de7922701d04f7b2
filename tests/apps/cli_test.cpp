// The csf command, run as a process the way a user runs it: exit codes and output.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include <csf/abi.hpp>

#include <string>
#include "apps/run_command.hpp"

namespace {

using cli_test::Result;
using cli_test::run;

std::string test_plugin(const std::string& name) {
  return fmt::format("{}/{}/lib{}.so", CSF_TEST_PLUGIN_DIR, name, name);
}

TEST(Cli, VersionPrintsVersionAbiAndCompilerTag) {
  const auto r = run("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("csf 0."), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(fmt::format("kernel ABI {}\n", CSF_ABI_VERSION)), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("compiler tag "), std::string::npos) << r.out;
}

TEST(Cli, HelpAndUsageErrors) {
  EXPECT_EQ(run("--help").status, 0);
  EXPECT_NE(run("plugins --help").out.find("--format"), std::string::npos);
  EXPECT_EQ(run("--no-such-flag").status, 2);
  EXPECT_EQ(run("plugins --format yaml").status, 2);
  EXPECT_EQ(run("config").status, 2);
}

TEST(Cli, PluginsListsTheBuildTreesPluginsByDefault) {
  const auto r = run("plugins");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("plugin hello_skill 0.1.0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("GoToPose [skill]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("param k_rho: double = 0.8; allowed [0.01, 10] 1/s"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("requires: csf.model.WorldModel"), std::string::npos) << r.out;
}

TEST(Cli, PluginsJsonHasEveryField) {
  const auto r = run(
      fmt::format("plugins --no-default-path --path {} --format json", test_plugin("good_plugin")),
      false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["plugins"].size(), 1u);
  const auto& plugin = j["plugins"][0];
  EXPECT_EQ(plugin["name"], "good_plugin");
  EXPECT_EQ(plugin["version"], "1.2.3");
  EXPECT_EQ(plugin["abi_version"], CSF_ABI_VERSION);
  ASSERT_EQ(plugin["components"].size(), 2u);
  const auto& source = plugin["components"][0];
  EXPECT_EQ(source["name"], "PoseSource");
  EXPECT_EQ(source["kind"], "sensor");
  EXPECT_EQ(source["file"], test_plugin("good_plugin"));
  EXPECT_EQ(source["provides"][0], "csf.model.Pose2D");
  const auto& step = source["parameters"][0];
  EXPECT_EQ(step["name"], "step");
  EXPECT_EQ(step["type"], "double");
  EXPECT_EQ(step["unit"], "m");
  EXPECT_EQ(step["default"], 0.1);
  EXPECT_EQ(step["min"], 0.0);
  EXPECT_EQ(step["max"], 1.0);
  EXPECT_EQ(plugin["components"][1]["parameters"][0]["choices"], (nlohmann::json{"slow", "fast"}));
  EXPECT_TRUE(j["errors"].empty());
}

TEST(Cli, PluginsReportsEveryRefusedFileAndExitsOne) {
  const auto r =
      run(fmt::format("plugins --no-default-path --path {} --path {} --path {} --format json",
                      test_plugin("good_plugin"), test_plugin("bad_abi"), test_plugin("no_entry")),
          false);
  EXPECT_EQ(r.status, 1);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["plugins"].size(), 1u);
  ASSERT_EQ(j["errors"].size(), 2u);
  EXPECT_EQ(j["errors"][0]["code"], "plugin_abi_mismatch");
  EXPECT_EQ(j["errors"][0]["file"], test_plugin("bad_abi"));
  EXPECT_EQ(j["errors"][1]["code"], "plugin_no_entry_point");

  const auto text =
      run(fmt::format("plugins --no-default-path --path {}", test_plugin("bad_magic")));
  EXPECT_EQ(text.status, 1);
  EXPECT_NE(text.out.find("error: " + test_plugin("bad_magic") + ": wrong magic number"),
            std::string::npos)
      << text.out;
}

TEST(Cli, PluginsFindsPluginsThroughTheEnvironment) {
  const auto r = run(fmt::format("plugins --no-default-path --format json"));
  EXPECT_EQ(nlohmann::json::parse(r.out.substr(r.out.find('{')))["plugins"].size(), 0u);
  const std::string command =
      fmt::format("CSF_PLUGIN_PATH={}/good_plugin '{}' plugins --no-default-path 2>&1",
                  CSF_TEST_PLUGIN_DIR, CSF_EXECUTABLE);
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::array<char, 8192> buffer{};
  const std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe);
  ::pclose(pipe);
  EXPECT_NE(std::string(buffer.data(), n).find("plugin good_plugin 1.2.3"), std::string::npos);
}

TEST(Cli, ConfigCheckAcceptsTheExampleConfiguration) {
  const auto r = run(fmt::format("config check {}/examples/config/hello.toml", CSF_SOURCE_DIR));
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("ok (1 players"), std::string::npos) << r.out;
}

TEST(Cli, ConfigCheckReportsProblemsWithPositionsAndExitsOne) {
  const auto file =
      std::filesystem::temp_directory_path() / fmt::format("csf_cli_{}.toml", ::getpid());
  std::ofstream(file)
      << "[players.s]\nskills = [\"GoToPose\"]\ninputs = [\"csf.model.WorldModel\", "
         "\"csf.model.SkillSelection\"]\n[players.s.params.GoToPose]\nk_rho = 99.0\n";
  const auto r = run(fmt::format("config check {}", file.string()));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(
      r.out.find(file.string() + ":5:9: error: GoToPose: parameter 'k_rho' = 99 is out of range; "
                                 "allowed: [0.01, 10] 1/s"),
      std::string::npos)
      << r.out;
  const auto j = run(fmt::format("config check --format json {}", file.string()), false);
  EXPECT_EQ(j.status, 1);
  const auto problems = nlohmann::json::parse(j.out);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0]["line"], 5);
  EXPECT_EQ(problems[0]["column"], 9);
  EXPECT_EQ(problems[0]["severity"], "error");
  std::filesystem::remove(file);
}

TEST(Cli, ConfigCheckOfAMissingFileIsAnIoError) {
  const auto r = run("config check /nonexistent/x.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("/nonexistent/x.toml: cannot open configuration file"), std::string::npos)
      << r.out;
}

}  // namespace
