// A player: instantiation, order, enforcement of requires/provides at run time, isolation of a
// component that throws, and the skill stage.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <csf/model/motion.hpp>
#include <csf/player.hpp>

#include "kernel/test_components.hpp"

namespace {

using csf::ComponentConfig;
using csf::Player;
using csf::PlayerSetup;
using kernel_test::journal;
using testing::ElementsAre;
using testing::HasSubstr;

class PlayerTest : public testing::Test {
 protected:
  void SetUp() override {
    kernel_test::register_all(registry_);
    journal().clear();
  }
  static std::vector<ComponentConfig> components(std::initializer_list<const char*> names) {
    std::vector<ComponentConfig> list;
    for (const char* n : names) list.push_back({n, {}});
    return list;
  }
  csf::Error construction_error(const PlayerSetup& setup) {
    try {
      Player p(registry_, setup);
    } catch (const csf::Error& e) {
      return e;
    }
    ADD_FAILURE() << "player was built";
    return csf::Error(csf::ErrorCode::io, "");
  }
  csf::CycleReport cycle(Player& p) {
    return p.run_cycle(csf::TimePoint(std::chrono::milliseconds(100) * p.cycles_run()),
                       std::chrono::milliseconds(100));
  }
  csf::ComponentRegistry registry_;
};

TEST_F(PlayerTest, RunsComponentsInDependencyOrder) {
  Player p(registry_,
           {"p1", components({"BetaToGamma", "NeedsGamma", "AlphaToBeta", "MakeAlpha"}), {}, {}});
  EXPECT_THAT(p.schedule(), ElementsAre("MakeAlpha", "AlphaToBeta", "BetaToGamma", "NeedsGamma"));
  EXPECT_TRUE(cycle(p).ok());
  EXPECT_THAT(journal(), ElementsAre("MakeAlpha", "AlphaToBeta", "BetaToGamma", "NeedsGamma:11"));
  EXPECT_EQ(p.blackboard().get<kernel_test::Gamma>().value, 11);
}

TEST_F(PlayerTest, ConstructionErrorsNameThePlayer) {
  auto e = construction_error({"keeper", components({"AlphaToBeta"}), {}, {}});
  EXPECT_EQ(e.code(), csf::ErrorCode::schedule_missing_provider);
  EXPECT_EQ(std::string(e.what()),
            "player 'keeper': component 'AlphaToBeta' requires 'test.Alpha', which no component "
            "provides");
  e = construction_error({"keeper", components({"MakeAlpha", "AlsoMakeAlpha"}), {}, {}});
  EXPECT_EQ(e.code(), csf::ErrorCode::schedule_duplicate_provider);
  e = construction_error(
      {"keeper", components({"AlphaToBeta", "BetaToGamma", "GammaToAlpha"}), {}, {}});
  EXPECT_EQ(e.code(), csf::ErrorCode::schedule_cycle);
  e = construction_error({"keeper", components({"MakeAlfa"}), {}, {}});
  EXPECT_EQ(std::string(e.what()),
            "player 'keeper': unknown component 'MakeAlfa'; did you mean 'MakeAlpha'?");
  e = construction_error({"keeper", components({"RecordingSkill"}), {}, {}});
  EXPECT_THAT(e.what(), HasSubstr("'RecordingSkill' is a skill; list it under skills"));
  e = construction_error({"keeper", {}, components({"MakeAlpha"}), {}});
  EXPECT_THAT(e.what(), HasSubstr("'MakeAlpha' is a sensor component, not a skill"));
  e = construction_error({"keeper", components({"NeedsGamma"}), {}, {"test.Gama"}});
  EXPECT_THAT(e.what(), HasSubstr("unknown input representation 'test.Gama'"));
}

TEST_F(PlayerTest, BadParametersAreRefusedNamingComponentAndParameter) {
  PlayerSetup setup{"p", components({"MakeAlpha"}), {{"RecordingSkill", {{"speed", 7.0, {}}}}}, {}};
  const auto e = construction_error(setup);
  EXPECT_EQ(e.code(), csf::ErrorCode::parameter_range);
  EXPECT_THAT(
      e.what(),
      HasSubstr("RecordingSkill: parameter 'speed' = 7 is out of range; allowed: [0, 2] m/s"));
}

TEST_F(PlayerTest, HostInputsSatisfyRequirements) {
  Player p(registry_, {"p", components({"NeedsGamma"}), {}, {"test.Gamma"}});
  p.blackboard().put(kernel_test::Gamma{5});
  EXPECT_TRUE(cycle(p).ok());
  cycle(p);  // nothing written in between: the value is last cycle's
  p.blackboard().put(kernel_test::Gamma{6});
  cycle(p);
  EXPECT_THAT(journal(), ElementsAre("NeedsGamma:5", "NeedsGamma:5:stale", "NeedsGamma:6"));
}

TEST_F(PlayerTest, AThrowingComponentIsReportedAndThePlayerKeepsRunning) {
  Player p(registry_,
           {"p", components({"MakeAlpha", "Throws", "BetaToGamma", "NeedsGamma"}), {}, {}});
  for (int i = 0; i < 3; ++i) {
    const auto report = cycle(p);
    ASSERT_EQ(report.failures.size(), 1u);
    EXPECT_EQ(report.failures[0].component, "Throws");
    EXPECT_EQ(report.failures[0].message, "wheel encoder disconnected");
  }
  // Every cycle ran every component; the readers downstream saw that Beta was not updated.
  EXPECT_THAT(journal(), ElementsAre("MakeAlpha", "Throws", "BetaToGamma", "NeedsGamma:1",
                                     "MakeAlpha", "Throws", "BetaToGamma", "NeedsGamma:1",
                                     "MakeAlpha", "Throws", "BetaToGamma", "NeedsGamma:1"));
  EXPECT_EQ(p.blackboard().get<kernel_test::Alpha>().value, 3);
}

TEST_F(PlayerTest, ReadingOrWritingUndeclaredRepresentationsIsEnforced) {
  {
    Player p(registry_, {"p", components({"MakeAlpha", "ReadsUndeclared", "BetaToGamma"}), {}, {}});
    const auto report = cycle(p);
    ASSERT_EQ(report.failures.size(), 1u);
    EXPECT_EQ(report.failures[0].message,
              "component 'ReadsUndeclared' reads 'test.Gamma', which it does not declare in "
              "requires or provides");
  }
  {
    Player p(registry_, {"p", components({"MakeAlpha", "WritesUndeclared"}), {}, {}});
    const auto report = cycle(p);
    ASSERT_EQ(report.failures.size(), 1u);
    EXPECT_EQ(
        report.failures[0].message,
        "component 'WritesUndeclared' writes 'test.Alpha', which it does not declare in provides");
    EXPECT_EQ(p.blackboard().get<kernel_test::Alpha>().value, 1);  // untouched by the intruder
  }
}

TEST_F(PlayerTest, SkillStageRunsOnlyTheSelectedSkillAndSwitchesWithStopAndStart) {
  Player p(registry_, {"p",
                       components({"MakeAlpha"}),
                       components({"RecordingSkill", "OtherSkill"}),
                       {"csf.model.SkillSelection"}});
  EXPECT_THAT(p.schedule(), ElementsAre("MakeAlpha", "<skills>"));
  auto& selection = p.blackboard().get<csf::model::SkillSelection>();

  selection.skill = "RecordingSkill";
  EXPECT_EQ(cycle(p).skill, "RecordingSkill");
  EXPECT_DOUBLE_EQ(p.blackboard().get<csf::model::MotionCommand>().v, 0.5);
  cycle(p);
  selection.skill = "OtherSkill";
  EXPECT_EQ(cycle(p).skill, "OtherSkill");
  EXPECT_EQ(p.active_skill(), "OtherSkill");
  selection.skill = "";
  EXPECT_EQ(cycle(p).skill, "");
  EXPECT_THAT(journal(),
              ElementsAre("MakeAlpha", "RecordingSkill.start", "RecordingSkill.tick", "MakeAlpha",
                          "RecordingSkill.tick", "MakeAlpha", "RecordingSkill.stop",
                          "OtherSkill.start", "OtherSkill.tick", "MakeAlpha", "OtherSkill.stop"));
  // No skill: the motion command is the default, a stop.
  EXPECT_DOUBLE_EQ(p.blackboard().get<csf::model::MotionCommand>().omega, 0.0);
}

TEST_F(PlayerTest, OneSkillTypeRunsAsSeveralNamedInstancesWithTheirOwnParameters) {
  // As action selection sets it up: one instance per network module.
  Player p(registry_, {"p",
                       components({"MakeAlpha"}),
                       {{"RecordingSkill", {{"speed", 0.2, {}}}, "Slow"},
                        {"RecordingSkill", {{"speed", 1.5, {}}}, "Fast"}},
                       {"csf.model.SkillSelection"}});
  EXPECT_THAT(p.skill_names(), ElementsAre("Slow", "Fast"));
  auto& selection = p.blackboard().get<csf::model::SkillSelection>();
  selection.skill = "Fast";
  EXPECT_EQ(cycle(p).skill, "Fast");
  EXPECT_DOUBLE_EQ(p.blackboard().get<csf::model::MotionCommand>().v, 1.5);
  selection.skill = "Slow";
  EXPECT_EQ(cycle(p).skill, "Slow");
  EXPECT_EQ(p.active_skill(), "Slow");
  EXPECT_DOUBLE_EQ(p.blackboard().get<csf::model::MotionCommand>().v, 0.2);
  selection.skill = "RecordingSkill";  // the type is not an instance name here
  EXPECT_FALSE(cycle(p).ok());
}

TEST_F(PlayerTest, TwoSkillInstancesOfOneNameAreRefused) {
  const auto e = construction_error({"p",
                                     components({"MakeAlpha"}),
                                     {{"RecordingSkill", {}, "Go"}, {"OtherSkill", {}, "Go"}},
                                     {"csf.model.SkillSelection"}});
  EXPECT_THAT(e.what(), HasSubstr("two skills are named 'Go'"));
}

TEST_F(PlayerTest, AThrowingSkillIsStoppedTheRobotStopsAndTheNextCycleRestartsIt) {
  Player p(registry_, {"p",
                       components({"MakeAlpha"}),
                       {{"RecordingSkill", {{"fail", true, {}}}}},
                       {"csf.model.SkillSelection"}});
  p.blackboard().get<csf::model::MotionCommand>().v = 2.0;  // a stale command from before
  p.blackboard().get<csf::model::SkillSelection>().skill = "RecordingSkill";
  const auto report = cycle(p);
  ASSERT_EQ(report.failures.size(), 1u);
  EXPECT_EQ(report.failures[0].component, "RecordingSkill");
  EXPECT_EQ(report.failures[0].message, "kicker jammed");
  EXPECT_DOUBLE_EQ(p.blackboard().get<csf::model::MotionCommand>().v, 0.0);
  EXPECT_EQ(p.active_skill(), "");
  cycle(p);
  EXPECT_THAT(journal(), ElementsAre("MakeAlpha", "RecordingSkill.start", "RecordingSkill.tick",
                                     "RecordingSkill.stop", "MakeAlpha", "RecordingSkill.start",
                                     "RecordingSkill.tick", "RecordingSkill.stop"));
}

TEST_F(PlayerTest, SelectingAnUnknownSkillIsReported) {
  Player p(
      registry_,
      {"p", components({"MakeAlpha"}), components({"OtherSkill"}), {"csf.model.SkillSelection"}});
  p.blackboard().get<csf::model::SkillSelection>().skill = "Dance";
  const auto report = cycle(p);
  ASSERT_EQ(report.failures.size(), 1u);
  EXPECT_EQ(report.failures[0].message,
            "selected skill 'Dance' is not one of this player's skills");
}

TEST_F(PlayerTest, AFailedComponentsWritesDoNotCountAsUpdated) {
  // Throws writes nothing here, but a half-written output must not look fresh either: after a
  // failure its provided representations are not "updated" for readers.
  Player p(registry_, {"p", components({"MakeAlpha", "WatchBeta", "Throws"}), {}, {}});
  p.blackboard().put(kernel_test::Beta{7});  // written between cycles: would count as this cycle's
  cycle(p);
  EXPECT_THAT(journal(), ElementsAre("MakeAlpha", "Throws", "WatchBeta:7:stale"));
}

TEST_F(PlayerTest, SkillOutputsStartFromDefaultsEveryCycle) {
  Player p(registry_, {"p",
                       components({"MakeAlpha"}),
                       components({"RecordingSkill", "OtherSkill"}),
                       {"csf.model.SkillSelection"}});
  auto& selection = p.blackboard().get<csf::model::SkillSelection>();
  selection.skill = "OtherSkill";  // sets omega only
  cycle(p);
  EXPECT_DOUBLE_EQ(p.blackboard().get<csf::model::MotionCommand>().omega, 1.0);
  selection.skill = "RecordingSkill";  // sets v only: omega must not linger
  cycle(p);
  EXPECT_DOUBLE_EQ(p.blackboard().get<csf::model::MotionCommand>().v, 0.5);
  EXPECT_DOUBLE_EQ(p.blackboard().get<csf::model::MotionCommand>().omega, 0.0);
}

TEST_F(PlayerTest, KernelRepresentationsCanBeInputsBeforeAnyComponentNamesThem) {
  Player p(registry_, {"p", components({"MakeAlpha"}), {}, {"csf.model.TeamInbox"}});
  EXPECT_TRUE(cycle(p).ok());
}

TEST_F(PlayerTest, InProcessRegistrationRefusesContradictoryDeclarations) {
  csf::ComponentRegistry r;
  try {
    r.add_builtin<kernel_test::SkillKindButNoSkill>("mock");
    FAIL();
  } catch (const csf::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "mock: component 'SkillKindButNoSkill' declares kind skill but does not derive from "
              "csf::Skill");
  }
  try {
    r.add_builtin<kernel_test::DefaultOutOfRange>("mock");
    FAIL();
  } catch (const csf::Error& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("invalid default value: DefaultOutOfRange: parameter 'gain' = 5"));
  }
}

TEST_F(PlayerTest, SkillsNeedASelectionProvider) {
  const auto e =
      construction_error({"p", components({"MakeAlpha"}), components({"OtherSkill"}), {}});
  EXPECT_EQ(std::string(e.what()),
            "player 'p': component '<skills>' requires 'csf.model.SkillSelection', which no "
            "component provides");
}

}  // namespace
