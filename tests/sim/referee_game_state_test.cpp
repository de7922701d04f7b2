// What the referee tells each team (Referee::game_state, csf/model/game_state.hpp): stopped
// before the first kick-off, playing from a kick-off whistle, stopped again after a goal, the
// restart's kick-off for the conceding team, and after full time the last kick-off remembered.
#include <gtest/gtest.h>

#include <chrono>

#include <csf/model/game_state.hpp>
#include <csf/sim/referee.hpp>
#include <csf/sim/world.hpp>
#include <csf/time.hpp>

#include "sim/referee_test_support.hpp"

namespace {

using namespace referee_test;
using csf::model::GameState;

TEST(RefereeGameState, KickOffGoalAndRestartAsEachTeamIsTold) {
  World world(match_world(2, 2));
  Referee referee(world, {.restart_pause_s = 1.0});
  EXPECT_EQ(referee.game_state(Team::own).phase, GameState::Phase::stopped);
  EXPECT_FALSE(referee.game_state(Team::own).kick_off);
  referee.kick_off(Team::own);
  // Play from the kick-off at 0, the own team's.
  for (const Team team : {Team::own, Team::opponent}) {
    const GameState told = referee.game_state(team);
    EXPECT_EQ(told.phase, GameState::Phase::playing);
    EXPECT_EQ(told.kick_off, csf::TimePoint{});
    EXPECT_EQ(told.own_kick_off, team == Team::own);
  }
  world.place_ball(2.5, -0.5, 2.0, 0.0);  // rolls into the opponent goal
  for (int i = 0; i < 50 && referee.in_play(); ++i) {
    world.step_cycle();
    referee.observe();
  }
  ASSERT_FALSE(referee.in_play()) << "no goal seen";
  EXPECT_EQ(referee.game_state(Team::own).phase, GameState::Phase::stopped);
  EXPECT_EQ(referee.game_state(Team::opponent).phase, GameState::Phase::stopped);
  // After the pause the conceding team kicks off.
  play(world, referee, 1.0);
  const auto restart = of_kind(referee, EventKind::kick_off);
  ASSERT_EQ(restart.size(), 2u);
  for (const Team team : {Team::own, Team::opponent}) {
    const GameState told = referee.game_state(team);
    EXPECT_EQ(told.phase, GameState::Phase::playing);
    EXPECT_EQ(told.kick_off, csf::TimePoint(csf::from_seconds(restart[1].t_s)));
    EXPECT_EQ(told.own_kick_off, team == Team::opponent);
  }
}

TEST(RefereeGameState, AfterFullTimeItIsStoppedWithTheLastKickOffRemembered) {
  World world(match_world(2, 2));
  Referee referee(world, {.half_duration_s = 1.0, .half_time_break_s = 0.5});
  referee.kick_off(Team::opponent);
  play(world, referee, 4.0);
  ASSERT_TRUE(referee.finished());
  // The second half's kick-off, at 1.5 s, was the own team's.
  const GameState told = referee.game_state(Team::own);
  EXPECT_EQ(told.phase, GameState::Phase::stopped);
  EXPECT_EQ(told.kick_off, csf::TimePoint(std::chrono::milliseconds(1500)));
  EXPECT_TRUE(told.own_kick_off);
  EXPECT_FALSE(referee.game_state(Team::opponent).own_kick_off);
}

}  // namespace
