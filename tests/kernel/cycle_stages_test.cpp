// csf::cycle_stages(): the stage of each component derived from its kind and data flow, for a
// CS Freiburg-like player and for user components the kernel has never heard of; and the
// player's timings carry it.
#include <gtest/gtest.h>

#include <csf/cycle_stages.hpp>
#include <csf/model/motion.hpp>
#include <csf/player.hpp>

#include "kernel/test_components.hpp"

namespace {

using csf::ComponentKind;
using csf::ComponentSpec;
using csf::CycleStage;

struct Scan {
  int v = 0;
};
struct Pose {
  int v = 0;
};
struct Roles {
  int v = 0;
};
struct Propositions {
  int v = 0;
};
struct MoreInputs {
  int v = 0;
};
struct Outbox {
  int v = 0;
};

}  // namespace

CSF_REPRESENTATION(Scan, "stages_test.Scan");
CSF_REPRESENTATION(Pose, "stages_test.Pose");
CSF_REPRESENTATION(Roles, "stages_test.Roles");
CSF_REPRESENTATION(Propositions, "stages_test.Propositions");
CSF_REPRESENTATION(MoreInputs, "stages_test.MoreInputs");
CSF_REPRESENTATION(Outbox, "stages_test.Outbox");

namespace {

std::vector<CycleStage> stages_of(const std::vector<ComponentSpec>& specs) {
  std::vector<const ComponentSpec*> pointers;
  for (const auto& s : specs) pointers.push_back(&s);
  return csf::cycle_stages(pointers);
}

TEST(CycleStages, KindsAndTheDecisionsInputsGiveTheFiveStages) {
  const std::vector<ComponentSpec> specs{
      ComponentSpec("Laser", ComponentKind::sensor).provides<Scan>(),
      ComponentSpec("Localize", ComponentKind::filter).requires_<Scan>().provides<Pose>(),
      ComponentSpec("Negotiate", ComponentKind::strategy).requires_<Pose>().provides<Roles>(),
      // Read by the decider only: part of action selection.
      ComponentSpec("Inputs", ComponentKind::strategy)
          .requires_<Pose>()
          .requires_<Roles>()
          .provides<Propositions>(),
      ComponentSpec("Decide", ComponentKind::strategy)
          .requires_<Propositions>()
          .provides<csf::model::SkillSelection>(),
      ComponentSpec("Kick", ComponentKind::skill).requires_<Pose>().requires_<Roles>(),
  };
  EXPECT_EQ(stages_of(specs),
            (std::vector<CycleStage>{CycleStage::sensors, CycleStage::filters, CycleStage::strategy,
                                     CycleStage::action_selection, CycleStage::action_selection,
                                     CycleStage::skill}));
}

TEST(CycleStages, OnlyTheDecidersDirectInputsJoinNotWhatOthersAlsoReadOrOnlyTheHostReads) {
  const std::vector<ComponentSpec> specs{
      // Feeds Inputs only, which feeds the decider only: Inputs joins, Extra does not (as the
      // keeper's RoleNegotiation, feeding only SoccerInputs, stays strategy).
      ComponentSpec("Extra", ComponentKind::other).requires_<Pose>().provides<MoreInputs>(),
      ComponentSpec("Inputs", ComponentKind::strategy)
          .requires_<MoreInputs>()
          .provides<Propositions>(),
      ComponentSpec("Decide", ComponentKind::other)
          .requires_<Propositions>()
          .provides<csf::model::SkillSelection>(),
      // Roles are read by the decider and by a skill: strategy.
      ComponentSpec("Negotiate", ComponentKind::strategy).provides<Roles>(),
      ComponentSpec("Chooser", ComponentKind::strategy).requires_<Roles>().provides<Outbox>(),
      ComponentSpec("Kick", ComponentKind::skill).requires_<Roles>(),
      // Nobody in the player reads an outbox (the host sends it): strategy, not a decision input.
      ComponentSpec("Report", ComponentKind::strategy).requires_<Pose>().provides<Outbox>(),
      // A filter feeding only the decider is still a filter: the kind says so.
      ComponentSpec("Pose", ComponentKind::filter).provides<Pose>(),
  };
  EXPECT_EQ(stages_of(specs),
            (std::vector<CycleStage>{CycleStage::strategy, CycleStage::action_selection,
                                     CycleStage::action_selection, CycleStage::strategy,
                                     CycleStage::strategy, CycleStage::skill, CycleStage::strategy,
                                     CycleStage::filters}));
}

TEST(CycleStages, WithoutADeciderNothingIsActionSelection) {
  const std::vector<ComponentSpec> specs{
      ComponentSpec("Inputs", ComponentKind::strategy).provides<Propositions>(),
      ComponentSpec("Reader", ComponentKind::other).requires_<Propositions>(),
  };
  EXPECT_EQ(stages_of(specs),
            (std::vector<CycleStage>{CycleStage::strategy, CycleStage::strategy}));
  EXPECT_TRUE(csf::cycle_stages({}).empty());
  EXPECT_STREQ(csf::to_string(CycleStage::action_selection), "action_selection");
  EXPECT_STREQ(csf::to_string(CycleStage::sensors), "sensors");
}

TEST(CycleStages, ThePlayersTimingsCarryTheStage) {
  csf::ComponentRegistry registry;
  registry.add_builtin<kernel_test::MakeAlpha>();
  registry.add_builtin<kernel_test::AlphaToBeta>();
  registry.add_builtin<kernel_test::BetaToGamma>();
  csf::PlayerSetup setup;
  setup.name = "p";
  setup.components = {{"BetaToGamma", {}}, {"AlphaToBeta", {}}, {"MakeAlpha", {}}};
  csf::Player player(registry, setup);
  player.run_cycle(csf::TimePoint{}, std::chrono::milliseconds(100));
  const auto timings = player.timings();
  ASSERT_EQ(timings.size(), 3u);
  EXPECT_EQ(timings[0].component, "MakeAlpha");  // schedule order
  EXPECT_EQ(timings[0].stage, CycleStage::sensors);
  EXPECT_EQ(timings[1].stage, CycleStage::filters);
  EXPECT_EQ(timings[2].stage, CycleStage::strategy);
}

}  // namespace
