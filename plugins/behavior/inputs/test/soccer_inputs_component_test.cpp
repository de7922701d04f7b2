// The SoccerInputs component through the test kit: what it requires, its parameters, and that
// it uses only this cycle's odometry.
#include <gtest/gtest.h>

#include <csf/error.hpp>
#include <csf/model/behavior.hpp>
#include <csf/model/game_state.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/role.hpp>
#include <csf/model/sensors.hpp>
#include <csf/model/team_message.hpp>
#include <csf/skills/test/scripted_world.hpp>
#include <csf/testing/harness.hpp>

namespace {

using csf::testing::ComponentHarness;

const csf::testing::PluginUnderTest& plugin() {
  static const csf::testing::PluginUnderTest p(CSF_BEHAVIOR_INPUTS_PLUGIN);
  return p;
}

void feed(ComponentHarness& h, bool with_odometry) {
  h.put(csf::skills::test::world_of({0, 0, 0}, 2, {}, {}, Eigen::Vector2d(1.0, 0.0)));
  h.put(csf::model::RoleState{});
  h.put(csf::model::TeamInbox{});
  h.put(csf::model::AppliedCommand{{0.5, 0.0, 0.0}});
  if (with_odometry) h.put(csf::model::Odometry{});  // standing still under a 0.5 m/s command
}

TEST(SoccerInputsComponent, WritesTheInputsEveryCycle) {
  ComponentHarness h(plugin().registry(), "SoccerInputs", {{"bump_defense", false}});
  feed(h, true);
  h.tick();
  ASSERT_TRUE(h.provided<csf::model::BehaviorInputs>());
  const auto& in = h.get<csf::model::BehaviorInputs>();
  EXPECT_EQ(in.get("ball_seen"), 1.0);
  EXPECT_EQ(in.get("bump_defense_enabled"), 0.0);
  EXPECT_EQ(in.get("opponent_heading_tactics"), 1.0);
  EXPECT_NEAR(in.get("ball.distance").value(), 1.0, 1e-12);
}

TEST(SoccerInputsComponent, ReadsTheRefereesKickOff) {
  ComponentHarness h(plugin().registry(), "SoccerInputs", {{"kick_off_time", 3.0}});
  feed(h, true);
  h.put(csf::model::GameState{.phase = csf::model::GameState::Phase::playing,
                              .kick_off = h.clock().now(),
                              .own_kick_off = true});
  h.put(csf::skills::test::world_of({-0.45, 0, 0}, 2, {}, {}, Eigen::Vector2d(0.0, 0.0)));
  h.tick();
  EXPECT_EQ(h.get<csf::model::BehaviorInputs>().get("own_kick_off"), 1.0);
  EXPECT_EQ(h.get<csf::model::BehaviorInputs>().get("game.since_kick_off"), 0.0);
}

TEST(SoccerInputsComponent, StallsOnlyOnThisCyclesOdometry) {
  ComponentHarness fresh(plugin().registry(), "SoccerInputs");
  ComponentHarness stale(plugin().registry(), "SoccerInputs");
  for (int k = 0; k < 6; ++k) {
    feed(fresh, true);
    fresh.tick();
    feed(stale, k == 0);  // odometry once, then never again
    stale.tick();
  }
  EXPECT_NEAR(fresh.get<csf::model::BehaviorInputs>().get("self.stall_time").value(), 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(stale.get<csf::model::BehaviorInputs>().get("self.stall_time").value(), 0.0);
}

TEST(SoccerInputsComponent, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "SoccerInputs", {{"stall_progress", 1.5}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "SoccerInputs", {{"field", "1999"}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "SoccerInputs", {{"kick_off_time", 0.0}}),
               csf::Error);
}

}  // namespace
