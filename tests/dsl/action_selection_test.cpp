// The player-side decision API: binding inputs to the world model, deciding, keeping the last
// selection when nothing is selected, and swapping networks at a cycle boundary.
#include <csf/dsl/action_selection.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <unistd.h>

namespace {

using csf::dsl::ActionSelection;
using csf::dsl::ValueSource;

// A scripted world model: values by name, changed by the test.
struct World {
  std::map<std::string, double> values;
  csf::dsl::Resolver resolver() {
    return [this](const std::string& name) -> std::optional<ValueSource> {
      if (!values.count(name)) return std::nullopt;
      return ValueSource([this, name] { return values.at(name); });
    };
  }
};

const char* kStriker = R"(network striker {
  params { theta = 0.3; }
  proposition have_ball;
  proposition scored;
  proposition ball_close = ramp_down(ball.distance, 0.3 m, 1.5 m);
  goal score { condition: scored; }
  module GetBall { skill: GetBall; pre: ball_close and not have_ball; effect: have_ball 0.9; params { speed = 0.6 m/s; } }
  module Shoot { skill: ShootGoal; pre: have_ball; effect: scored 0.8; }
}
)";

std::shared_ptr<const csf::dsl::Network> compile(const std::string& text) {
  auto result = csf::dsl::compile_text(text, "striker.ebn", std::filesystem::temp_directory_path());
  EXPECT_TRUE(result.ok());
  return result.network;
}

TEST(ActionSelection, RefreshesFromTheWorldModelAndReportsSkillAndParameters) {
  World world{{{"have_ball", 0.0}, {"scored", 0.0}, {"ball.distance", 0.4}}};
  ActionSelection selection(compile(kStriker), world.resolver(), world.resolver());
  const auto& chosen = selection.decide();
  ASSERT_TRUE(chosen.fresh);
  ASSERT_EQ(chosen.modules.size(), 1u);
  EXPECT_EQ(chosen.modules[0].module, "GetBall");
  EXPECT_EQ(chosen.modules[0].skill, "GetBall");
  ASSERT_EQ(chosen.modules[0].parameters->size(), 1u);
  EXPECT_DOUBLE_EQ(std::get<double>(chosen.modules[0].parameters->at(0).value), 0.6);
  // ball_close = ramp_down(0.4, 0.3, 1.5)
  const auto close = selection.network().find_proposition("ball_close");
  EXPECT_NEAR(selection.truth()[close], 1.0 - (0.4 - 0.3) / 1.2, 1e-12);

  world.values["have_ball"] = 1.0;
  EXPECT_EQ(selection.decide().modules.at(0).skill, "ShootGoal");
}

TEST(ActionSelection, RefusesAWorldModelThatLacksAnInput) {
  World world{{{"have_ball", 0.0}}};
  try {
    ActionSelection selection(compile(kStriker), world.resolver(), world.resolver());
    FAIL();
  } catch (const csf::Error& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("reads what the world model does not provide: proposition 'scored', "
                                             "feature 'ball.distance'"));
  }
}

TEST(ActionSelection, KeepsTheLastSelectionWhenNothingIsSelected) {
  World world{{{"have_ball", 0.0}, {"scored", 0.0}, {"ball.distance", 0.4}}};
  ActionSelection selection(compile(kStriker), world.resolver(), world.resolver());
  ASSERT_EQ(selection.decide().modules.at(0).module, "GetBall");
  world.values["ball.distance"] = 5.0;  // nothing executable any more
  const auto& kept = selection.decide();
  EXPECT_FALSE(kept.fresh);
  ASSERT_EQ(kept.modules.size(), 1u);
  EXPECT_EQ(kept.modules[0].module, "GetBall");
}

TEST(ActionSelection, SwapsANewNetworkInAtTheNextDecisionAndKeepsTheOldOnAFailedReload) {
  const auto dir = std::filesystem::temp_directory_path() / ("csf_swap_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "striker.ebn";
  World world{{{"have_ball", 0.0}, {"scored", 0.0}, {"ball.distance", 0.4}}};
  ActionSelection selection(compile(kStriker), world.resolver(), world.resolver());
  selection.decide();

  std::ofstream(file) << "network broken {\n  goal g { condition: nothing_like_this; }\n}\n";
  const auto failed = selection.reload(file);
  EXPECT_FALSE(failed.ok());
  ASSERT_FALSE(failed.diagnostics.items().empty());
  EXPECT_EQ(failed.diagnostics.items()[0].code, "E002");
  EXPECT_EQ(selection.decide().modules.at(0).module, "GetBall");  // still the old network
  EXPECT_EQ(selection.swaps(), 0u);

  std::string renamed = kStriker;
  renamed.replace(renamed.find("skill: GetBall"), 14, "skill: Approach");
  std::ofstream(file, std::ios::trunc) << renamed;
  const auto ok = selection.reload(file);
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(selection.network().modules[0].skill, "GetBall");  // not before the cycle boundary
  EXPECT_EQ(selection.decide().modules.at(0).skill, "Approach");
  EXPECT_EQ(selection.swaps(), 1u);
  std::filesystem::remove_all(dir);
}

}  // namespace
