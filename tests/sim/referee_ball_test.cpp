// The referee's rules for a ball that is not in play (csf/sim/referee.hpp): the dropped ball
// (stuck between robots, pinned at a wall, idle) and, on the 2002 field, the ball out. Simulated
// time only: every test steps the World and calls observe().
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <csf/sim/referee.hpp>
#include <csf/sim/world.hpp>

#include "sim/referee_test_support.hpp"
#include "sim/sim_test_support.hpp"

namespace {

using namespace referee_test;

// --- Dropped ball ------------------------------------------------------------------------------

TEST(RefereeDroppedBall, BallSqueezedBetweenOpponentsIsDroppedOnAFreeNeutralSpot) {
  World world(match_world(1, 1));
  Referee referee(world, {.stuck_time_s = 2.0});
  referee.kick_off(Team::own);
  // The own robot faces +x, the opponent −x; the ball between their plates; both push.
  const double r = world.config().ball.radius, gap = 0.45 / 2 + r + 0.02;
  world.place_robot(1, {1.5 + gap, 0.0, std::numbers::pi});
  world.place_ball(1.5, 0.0);
  world.place_robot(0, {1.5 - gap, 0.0, 0.0});
  world.set_command(0, {.v = 0.3});
  world.set_command(1, {.v = 0.3});
  play(world, referee, 1.5);
  EXPECT_GT(referee.time_stuck(), 1.0);
  EXPECT_LT(std::hypot(world.ball().vx, world.ball().vy), 0.1);
  EXPECT_TRUE(of_kind(referee, EventKind::dropped_ball).empty());
  play(world, referee, 1.5);
  const auto drops = of_kind(referee, EventKind::dropped_ball);
  ASSERT_EQ(drops.size(), 1u);
  EXPECT_GT(drops[0].t_s, 2.0);
  EXPECT_LT(drops[0].t_s, 3.0);
  const auto ball = world.ball();
  EXPECT_EQ(referee.time_stuck(), 0.0);
  // On a neutral spot: the centre or (±L/4, ±W/4); no robot within the clearance.
  const Field& field = world.config().field;
  const bool neutral = (std::abs(ball.x) < 1e-5 && std::abs(ball.y) < 1e-5) ||
                       (std::abs(std::abs(ball.x) - field.length / 4) < 1e-5 &&
                        std::abs(std::abs(ball.y) - field.width / 4) < 1e-5);
  EXPECT_TRUE(neutral) << ball.x << ", " << ball.y;
  for (int i = 0; i < world.robot_count(); ++i) {
    EXPECT_GT(distance_to_rect(body(world, i), {ball.x, ball.y}), r + 0.5);
  }
  // The robots push on; the ball is gone from between them: no second drop.
  play(world, referee, 4.0);
  EXPECT_EQ(of_kind(referee, EventKind::dropped_ball).size(), 1u);
}

TEST(RefereeDroppedBall, BallEnclosedByOneTeamIsStuckOnlyIfConfigured) {
  for (const bool both : {true, false}) {
    SCOPED_TRACE(both ? "both teams needed" : "any two robots");
    World world(match_world(2, 1));
    Referee referee(world, {.stuck_time_s = 1.0, .stuck_needs_both_teams = both});
    referee.kick_off(Team::opponent);
    // Two own robots standing still, the ball at rest touching both.
    const double r = world.config().ball.radius, gap = 0.45 / 2 + r + 0.02;
    world.place_robot(1, {-1.0, -1.0 + gap, -std::numbers::pi / 2});
    world.place_ball(-1.0, -1.0);
    world.place_robot(0, {-1.0, -1.0 - gap, std::numbers::pi / 2});
    play(world, referee, 2.0);
    EXPECT_EQ(of_kind(referee, EventKind::dropped_ball).size(), both ? 0u : 1u);
  }
}

TEST(RefereeDroppedBall, BallPinnedAgainstTheWallByOneRobotIsStuckUnlessSwitchedOff) {
  for (const bool walls : {true, false}) {
    SCOPED_TRACE(walls ? "walls count" : "walls do not count");
    World world(match_world(1, 1));
    Referee referee(world, {.stuck_time_s = 1.0, .stuck_counts_walls = walls});
    referee.kick_off(Team::opponent);
    // The ball at rest against the +y wall (inner face at y = 2.5), a robot touching it.
    const double r = world.config().ball.radius;
    world.place_ball(1.0, 2.5 - r - 0.01);
    world.place_robot(0, {1.0, 2.5 - 2 * r - 0.01 - 0.45 / 2 - 0.02, std::numbers::pi / 2});
    play(world, referee, 2.0);
    EXPECT_EQ(of_kind(referee, EventKind::dropped_ball).size(), walls ? 1u : 0u);
  }
}

TEST(RefereeDroppedBall, ABallAtRestForIdleTimeIsDroppedEvenUntouched) {
  World world(match_world(1, 1));
  Referee referee(world, {.idle_time_s = 3.0});
  referee.kick_off(Team::own);
  world.place_ball(2.0, -1.0, 0.0, 0.0);  // still, touched by nobody
  play(world, referee, 2.5);
  EXPECT_TRUE(of_kind(referee, EventKind::dropped_ball).empty());
  play(world, referee, 1.0);
  const auto drops = of_kind(referee, EventKind::dropped_ball);
  ASSERT_EQ(drops.size(), 1u);
  EXPECT_GT(drops[0].t_s, 3.0);
  EXPECT_LT(drops[0].t_s, 3.3);
  // Switched off: never.
  World quiet(match_world(1, 1));
  Referee patient(quiet, {.idle_time_s = 0.0});
  patient.kick_off(Team::own);
  quiet.place_ball(2.0, -1.0, 0.0, 0.0);
  play(quiet, patient, 30.0);
  EXPECT_TRUE(of_kind(patient, EventKind::dropped_ball).empty());
}

TEST(RefereeDroppedBall, ABallTouchedByNobodyIsNotStuck) {
  World world(match_world(1, 1));
  Referee referee(world, {.stuck_time_s = 0.5});
  referee.kick_off(Team::own);
  world.place_ball(0.5, -1.0, 0.0, 0.0);  // still, but touched by nobody
  play(world, referee, 2.0);
  EXPECT_EQ(referee.time_stuck(), 0.0);
  EXPECT_TRUE(of_kind(referee, EventKind::dropped_ball).empty());
}

// --- 2002: the ball out of the field --------------------------------------------------------

TEST(RefereeBallOut, BallOverTheSideLineIsPutBackInPlay) {
  World world(match_world(1, 1, Field::rules_2002()));
  Referee referee(world);
  referee.kick_off(Team::own);
  // Through the middle of a gap between two poles of the +y side line.
  const Field& field = world.config().field;
  const auto poles = field.poles();
  double gap_x = 0.0;
  for (std::size_t i = 0; i + 1 < poles.size(); ++i) {
    if (poles[i].centre.y() > 0 && poles[i + 1].centre.y() > 0 && poles[i].centre.x() > 2.5 &&
        poles[i].centre.x() < 3.5) {
      gap_x = (poles[i].centre.x() + poles[i + 1].centre.x()) / 2;
      break;
    }
  }
  ASSERT_NE(gap_x, 0.0);
  world.place_ball(gap_x, 1.5, 0.0, 2.0);
  bool seen_outside = false;
  for (int i = 0; i < 30 && of_kind(referee, EventKind::ball_out).empty(); ++i) {
    world.step_cycle();
    seen_outside = seen_outside || world.ball().y > field.half_width();
    referee.observe();
  }
  EXPECT_TRUE(seen_outside);
  const auto outs = of_kind(referee, EventKind::ball_out);
  ASSERT_EQ(outs.size(), 1u);
  const auto ball = world.ball();
  EXPECT_NEAR(ball.y, field.half_width() - 0.5, 1e-5);
  EXPECT_NEAR(ball.x, gap_x, 1e-5);
  EXPECT_EQ(ball.vx, 0.0);
  EXPECT_EQ(ball.vy, 0.0);
  EXPECT_TRUE(referee.in_play());
  play(world, referee, 2.0);
  EXPECT_EQ(of_kind(referee, EventKind::ball_out).size(), 1u);
}

TEST(RefereeBallOut, BallOverTheGoalLineBesideTheGoalIsPutBackNotAGoal) {
  World world(match_world(1, 1, Field::rules_2002()));
  Referee referee(world);
  referee.kick_off(Team::own);
  const Field& field = world.config().field;
  // Between the end-line poles beside the +x goal: find a gap with y in (1.5, 2.3).
  const auto poles = field.poles();
  double gap_y = 0.0;
  for (std::size_t i = 0; i + 1 < poles.size(); ++i) {
    const auto a = poles[i].centre, b = poles[i + 1].centre;
    if (a.x() > field.half_length() && b.x() > field.half_length() && a.y() > 1.5 && b.y() > 1.5 &&
        a.y() < 2.4 && b.y() < 2.4) {
      gap_y = (a.y() + b.y()) / 2;
      break;
    }
  }
  ASSERT_NE(gap_y, 0.0);
  world.place_ball(3.5, gap_y, 2.0, 0.0);
  play(world, referee, 2.0);
  EXPECT_TRUE(of_kind(referee, EventKind::goal).empty());
  ASSERT_EQ(of_kind(referee, EventKind::ball_out).size(), 1u);
  const Rect inside = {-field.half_length() + 0.5, -field.half_width() + 0.5,
                       field.half_length() - 0.5, field.half_width() - 0.5};
  EXPECT_TRUE(inside.contains({world.ball().x, world.ball().y}, 1e-5));
}

TEST(RefereeBallOut, WithWallsTheBallNeverLeaves) {
  World world(match_world(1, 1));
  Referee referee(world);
  referee.kick_off(Team::own);
  world.place_ball(2.0, 1.5, 0.0, 3.0);
  play(world, referee, 3.0);
  EXPECT_TRUE(of_kind(referee, EventKind::ball_out).empty());
}

}  // namespace
