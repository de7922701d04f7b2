// Scene files: the shipped ones parse; a scene gives each player the situation it sees; bad
// scenes get messages with file, line:col and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "csf/error.hpp"
#include "csf/fields/scene.hpp"

namespace {

using csf::fields::parse_scene_string;
using csf::model::Role;

const std::string kScene = R"(description = "two against one"
[ball]
position = [1.0, -0.5]
[[robot]]
name = "a"
team = "own"
pose = [-1.0, 0.0, 90.0]
[[robot]]
name = "b"
team = "own"
pose = [0.5, 0.5, 0.0]
[[robot]]
name = "keeper"
team = "own"
kind = "goalkeeper"
pose = [-4.2, 0.0, 0.0]
[[robot]]
name = "x"
team = "opponent"
pose = [2.0, 0.0, 180.0]
[roles]
active = "b"
support = "a"
)";

std::string only_problem(const std::string& text) {
  const auto parsed = parse_scene_string(text, "s.toml");
  EXPECT_EQ(parsed.problems.size(), 1u);
  return parsed.problems.empty() ? "" : csf::format_problem(parsed.problems.front());
}

TEST(Scene, GivesEachPlayerItsSituation) {
  const auto parsed = parse_scene_string(kScene, "s.toml");
  ASSERT_TRUE(parsed.ok()) << csf::format_problem(parsed.problems.front());
  const auto& scene = *parsed.scene;
  EXPECT_EQ(scene.description, "two against one");
  ASSERT_EQ(scene.robots.size(), 4u);
  EXPECT_NEAR(scene.robots[0].pose.theta, std::numbers::pi / 2, 1e-12);
  EXPECT_EQ(scene.player_for(Role::support), 0u);
  EXPECT_FALSE(scene.player_for(Role::strategic).has_value());

  const auto support = scene.situation_of(0);
  EXPECT_DOUBLE_EQ(support.self.x, -1.0);
  ASSERT_EQ(support.teammates.size(), 2u);
  ASSERT_NE(support.active_player(), nullptr);
  EXPECT_DOUBLE_EQ(support.active_player()->pose.x, 0.5);
  EXPECT_TRUE(support.teammates[1].goalkeeper);
  ASSERT_EQ(support.opponents.size(), 1u);
  EXPECT_DOUBLE_EQ(support.ball.y(), -0.5);
  // The active player's own view: no active teammate.
  EXPECT_EQ(scene.situation_of(1).active_player(), nullptr);
}

TEST(Scene, RenderPlayerOverridesTheRoles) {
  const auto parsed = parse_scene_string(kScene + "[render]\nplayer = \"a\"\n", "s.toml");
  ASSERT_TRUE(parsed.ok());
  EXPECT_EQ(parsed.scene->player_for(Role::active), 0u);
}

TEST(Scene, UnknownRobotInRolesSuggestsANameAndKeepersTakeNoRole) {
  auto m = only_problem(kScene + "strategic = \"kepper\"\n");
  EXPECT_NE(m.find("s.toml:24:13: error: 'roles.strategic' = \"kepper\": no robot of that name; "
                   "did you mean 'keeper'?"),
            std::string::npos)
      << m;
  m = only_problem(kScene + "strategic = \"keeper\"\n");
  EXPECT_NE(m.find("is not a field player of the own team"), std::string::npos) << m;
  m = only_problem(kScene + "strategic = \"a\"\n");
  EXPECT_NE(m.find("\"a\" already holds the "), std::string::npos) << m;
}

TEST(Scene, MissingBallAndBadPoseAreNamed) {
  std::string text = kScene;
  const std::string ball = "[ball]\nposition = [1.0, -0.5]\n";
  text.replace(text.find(ball), ball.size(), "");
  auto m = only_problem(text);
  EXPECT_NE(m.find("missing table '[ball]'"), std::string::npos) << m;
  text = kScene;
  text.replace(text.find("[0.5, 0.5, 0.0]"), 15, "[0.5, 0.5]");
  m = only_problem(text);
  EXPECT_NE(m.find("s.toml:11:8: error: 'robot[1].pose' must be an array of 3 finite numbers"),
            std::string::npos)
      << m;
}

TEST(Scene, ShippedScenesParse) {
  int scenes = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(CSF_FIELDS_DATA_DIR) + "/scenes")) {
    if (entry.path().extension() != ".toml") continue;
    const auto parsed = csf::fields::parse_scene_file(entry.path());
    ASSERT_TRUE(parsed.ok()) << csf::format_problem(parsed.problems.front());
    for (const auto role : {Role::active, Role::strategic, Role::support})
      EXPECT_TRUE(parsed.scene->player_for(role).has_value()) << entry.path();
    ++scenes;
  }
  EXPECT_GE(scenes, 4);
  EXPECT_THROW(csf::fields::parse_scene_file("/nonexistent/scene.toml"), csf::Error);
}

}  // namespace
