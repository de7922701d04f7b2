// The referee against the rules it promises (csf/sim/referee.hpp): kick-off placement, goals and
// the restart, halves and full time, the 10-second rule and its configuration checks; the dropped
// ball and the 2002 ball out are in referee_ball_test.cpp. Simulated time only: every test steps
// the World and calls observe().
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include <csf/error.hpp>
#include <csf/sim/referee.hpp>
#include <csf/sim/world.hpp>

#include "sim/referee_test_support.hpp"
#include "sim/sim_test_support.hpp"

namespace {

using namespace referee_test;

// --- Kick-off ----------------------------------------------------------------------------------

// Everything the rules ask of a kick-off, checked on the world as the referee left it.
void expect_kick_off_placement(const World& world, Team kicking,
                               const std::vector<int>& goalkeepers) {
  const Field& field = world.config().field;
  const auto ball = world.ball();
  EXPECT_NEAR(ball.x, 0.0, 1e-6);
  EXPECT_NEAR(ball.y, 0.0, 1e-6);
  EXPECT_EQ(ball.vx, 0.0);
  EXPECT_EQ(ball.vy, 0.0);
  EXPECT_EQ(ball.held_by, -1);
  for (int i = 0; i < world.robot_count(); ++i) {
    SCOPED_TRACE("robot " + std::to_string(i));
    const auto& rc = world.robot_config(i);
    const auto rs = world.robot(i);
    const auto c = body(world, i);
    const double side = rc.team == Team::own ? -1.0 : 1.0;
    for (const auto& p : c) EXPECT_GT(side * p.x(), 0.0) << "body corner in the other half";
    EXPECT_EQ(rs.velocity.vx, 0.0);
    EXPECT_EQ(rs.velocity.omega, 0.0);
    // Facing the opponent's goal.
    EXPECT_NEAR(std::cos(rs.pose.theta), -side, 1e-6);
    if (rc.team != kicking) {
      EXPECT_GT(distance_to_rect(c, {0.0, 0.0}), field.centre_circle_radius)
          << "non-kicking robot inside the centre circle";
    }
    const bool keeper = std::find(goalkeepers.begin(), goalkeepers.end(), i) != goalkeepers.end();
    const End own_end = rc.team == Team::own ? End::own : End::opponent;
    EXPECT_EQ(field.penalty_area(own_end).contains(rs.pose.position()), keeper);
    for (int j = i + 1; j < world.robot_count(); ++j) {
      EXPECT_LT(penetration(c, body(world, j)), -0.05) << "robots " << i << " and " << j;
    }
    EXPECT_GT(distance_to_rect(c, {ball.x, ball.y}), world.config().ball.radius);
  }
}

class RefereeKickOff : public ::testing::TestWithParam<Team> {};

TEST_P(RefereeKickOff, PlacesSixRobotsPerTeamInTheirHalvesWithTheBallOnTheCentreSpot) {
  World world(match_world(6, 6));
  world.place_ball(1.0, -1.0, 0.5, 0.3);  // moving, off the spot
  const std::vector<int> keepers = {0, 6};
  Referee referee(world, {.goalkeepers = keepers});
  referee.kick_off(GetParam());
  expect_kick_off_placement(world, GetParam(), keepers);
  EXPECT_EQ(referee.half(), 1);
  EXPECT_TRUE(referee.in_play());
  ASSERT_EQ(referee.events().size(), 1u);
  EXPECT_EQ(referee.events()[0].kind, EventKind::kick_off);
  EXPECT_EQ(referee.events()[0].team, GetParam());
  // The kicking team's first field player stands right behind the ball.
  const int kicker = GetParam() == Team::own ? 1 : 7;
  EXPECT_LT(world.robot(kicker).pose.position().norm(), 0.5);
}

INSTANTIATE_TEST_SUITE_P(RefereeTeams, RefereeKickOff, ::testing::Values(Team::own, Team::opponent),
                         [](const auto& p) {
                           return std::string(p.param == Team::own ? "Own" : "Opponent");
                         });

TEST(RefereeKickOffPlacement, ResolvesRobotsStandingOnEachOthersSpots) {
  // First learn the spots, then start a world in which every robot stands on the spot of the
  // robot with the same number in the other team: no robot can go to its spot before another
  // has left it.
  std::vector<csf::model::Pose2D> spots;
  {
    World world(match_world(4, 4));
    Referee referee(world);
    referee.kick_off(Team::own);
    for (int i = 0; i < world.robot_count(); ++i) spots.push_back(world.robot(i).pose);
  }
  WorldConfig config = match_world(4, 4);
  for (int i = 0; i < 8; ++i) config.robots[static_cast<std::size_t>(i)].pose = spots[(i + 4) % 8];
  config.ball_position = {-2.4, 0.0};  // between spots, clear of the robots
  World world(config);
  Referee referee(world);
  referee.kick_off(Team::own);
  expect_kick_off_placement(world, Team::own, {});
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(world.robot(i).pose.x, spots[static_cast<std::size_t>(i)].x, 1e-5);
    EXPECT_NEAR(world.robot(i).pose.y, spots[static_cast<std::size_t>(i)].y, 1e-5);
  }
}

TEST(RefereeKickOffPlacement, ScalesToALargerField) {
  World world(match_world(5, 5, sim_test::open_world().field));
  Referee referee(world, {.goalkeepers = {4, 9}});
  referee.kick_off(Team::opponent);
  expect_kick_off_placement(world, Team::opponent, {4, 9});
}

TEST(RefereeKickOffPlacement, RejectsMoreRobotsThanThereAreSpots) {
  WorldConfig config = match_world(0, 6);
  config.robots.push_back(sim_test::robot_at("own-extra", -1.0, 0.0, 0.0));
  World world(config);
  world.add_robot([] {
    auto rc = sim_test::robot_at("opp-7", 2.0, -1.0, 0.0);
    rc.team = Team::opponent;
    return rc;
  }());
  Referee referee(world);
  try {
    referee.kick_off(Team::own);
    FAIL() << "expected config_invalid";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
    EXPECT_NE(std::string(e.what()).find("opponent team has more than 6 robots"), std::string::npos)
        << e.what();
  }
}

TEST(RefereeKickOffPlacement, NothingIsJudgedBeforeTheFirstKickOff) {
  World world(match_world(1, 1));
  Referee referee(world, {.half_duration_s = 0.5});
  world.place_ball(3.8, 0.0, 3.0, 0.0);  // into the goal
  play(world, referee, 2.0);
  EXPECT_TRUE(referee.events().empty());
  EXPECT_EQ(referee.half(), 0);
  EXPECT_FALSE(referee.in_play());
  EXPECT_EQ(referee.score(), Score{});
}

TEST(RefereeKickOffPlacement, StartInPlaceLeavesEverythingWhereItIs) {
  World world(match_world(2, 2));
  world.place_ball(1.0, -1.0, 0.5, 0.0);
  std::vector<csf::model::Pose2D> before;
  for (int i = 0; i < world.robot_count(); ++i) before.push_back(world.robot(i).pose);
  Referee referee(world, {.half_duration_s = 1.0, .half_time_break_s = 0.0});
  referee.start_in_place(Team::opponent);
  EXPECT_EQ(referee.half(), 1);
  EXPECT_TRUE(referee.in_play());
  ASSERT_EQ(referee.events().size(), 1u);
  EXPECT_EQ(referee.events()[0].kind, EventKind::kick_off);
  EXPECT_EQ(referee.events()[0].team, Team::opponent);
  EXPECT_EQ(world.ball().x, 1.0f);
  EXPECT_EQ(world.ball().vx, 0.5f);
  for (int i = 0; i < world.robot_count(); ++i) {
    EXPECT_EQ(world.robot(i).pose.x, before[static_cast<std::size_t>(i)].x);
    EXPECT_EQ(world.robot(i).pose.y, before[static_cast<std::size_t>(i)].y);
  }
  EXPECT_THROW(referee.start_in_place(Team::own), csf::Error);
  // The second half is the other team's kick-off, placed by the referee.
  play(world, referee, 1.0);
  ASSERT_EQ(referee.events().size(), 3u);
  EXPECT_EQ(referee.events()[2].kind, EventKind::kick_off);
  EXPECT_EQ(referee.events()[2].team, Team::own);
  expect_kick_off_placement(world, Team::own, {});
}

// --- Goals -------------------------------------------------------------------------------------

struct Shot {
  const char* name;
  double x, y, vx;  // the ball placed with this velocity (vy = 0)
  Team scorer;      // the team the goal counts for
};

void PrintTo(const Shot& shot, std::ostream* os) {
  *os << shot.name << " from (" << shot.x << ", " << shot.y << ") at vx = " << shot.vx;
}

class RefereeGoal : public ::testing::TestWithParam<Shot> {};

TEST_P(RefereeGoal, CountsOnceForTheRightTeamAndTheConcedingTeamKicksOff) {
  const Shot shot = GetParam();
  World world(match_world(2, 2));
  Referee referee(world, {.restart_pause_s = 1.0});
  referee.kick_off(Team::own);
  referee.take_new_events();
  world.place_ball(shot.x, shot.y, shot.vx, 0.0);
  // Roll until the referee sees the goal.
  for (int i = 0; i < 50 && referee.in_play(); ++i) {
    world.step_cycle();
    referee.observe();
  }
  ASSERT_FALSE(referee.in_play()) << "no goal seen";
  const Field& field = world.config().field;
  EXPECT_GT(std::abs(world.ball().x), field.half_length() + world.config().ball.radius);
  const auto goals = referee.take_new_events();
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_EQ(goals[0].kind, EventKind::goal);
  EXPECT_EQ(goals[0].team, shot.scorer);
  const Score expected = shot.scorer == Team::own ? Score{1, 0} : Score{0, 1};
  EXPECT_EQ(referee.score(), expected);
  const double goal_time = goals[0].t_s;

  // The ball lies in the goal during the pause: still one goal. Then the kick-off.
  play(world, referee, 1.0);
  const auto restart = referee.take_new_events();
  ASSERT_EQ(restart.size(), 1u);
  EXPECT_EQ(restart[0].kind, EventKind::kick_off);
  EXPECT_EQ(restart[0].team, shot.scorer == Team::own ? Team::opponent : Team::own);
  EXPECT_NEAR(restart[0].t_s - goal_time, 1.0, 1e-9);
  EXPECT_TRUE(referee.in_play());
  const Team conceding = shot.scorer == Team::own ? Team::opponent : Team::own;
  expect_kick_off_placement(world, conceding, {});
  play(world, referee, 3.0);
  EXPECT_EQ(referee.score(), expected);
  EXPECT_EQ(of_kind(referee, EventKind::goal).size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(RefereeShots, RefereeGoal,
                         ::testing::Values(Shot{"IntoTheOpponentGoal", 2.5, -0.5, 2.0, Team::own},
                                           Shot{"IntoTheOwnGoal", -2.5, -0.5, -2.0, Team::opponent},
                                           Shot{"StrongKickNearThePost", 3.0, 0.8, 4.0, Team::own}),
                         [](const auto& p) { return std::string(p.param.name); });

class RefereeNoGoal : public ::testing::TestWithParam<Shot> {};

TEST_P(RefereeNoGoal, BallHittingTheWallOrThePostIsNoGoal) {
  const Shot shot = GetParam();
  World world(match_world(1, 1));
  Referee referee(world);
  referee.kick_off(Team::own);
  world.place_ball(shot.x, shot.y, shot.vx, 0.0);
  double nearest = 1e9;  // how close the ball came to the goal line, and it did rebound
  for (int i = 0; i < 60; ++i) {
    for (int k = 0; k < 10; ++k) {  // one control cycle, watching every physics step
      world.step_once();
      nearest = std::min(nearest, world.config().field.half_length() - std::abs(world.ball().x));
    }
    referee.observe();
  }
  EXPECT_LT(nearest, world.config().ball.radius + 0.02) << "the ball did not reach the end";
  EXPECT_LT(std::abs(world.ball().x), world.config().field.half_length());
  EXPECT_TRUE(of_kind(referee, EventKind::goal).empty());
  EXPECT_EQ(referee.score(), Score{});
  EXPECT_TRUE(referee.in_play());
}

INSTANTIATE_TEST_SUITE_P(RefereeWalls, RefereeNoGoal,
                         ::testing::Values(Shot{"EndWallBesideTheGoal", 3.0, 1.6, 2.0, Team::own},
                                           Shot{"OnThePost", 3.0, 1.1, 2.0, Team::own},
                                           Shot{"OnTheOtherPost", -3.0, -1.1, -2.0, Team::own}),
                         [](const auto& p) { return std::string(p.param.name); });

// --- Halves ------------------------------------------------------------------------------------

TEST(RefereeHalves, HalfTimeSwapsTheKickOffAndFullTimeFinishes) {
  World world(match_world(2, 2));
  Referee referee(world, {.half_duration_s = 1.0, .half_time_break_s = 0.5});
  referee.kick_off(Team::opponent);
  play(world, referee, 4.0);
  const auto& events = referee.events();
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].kind, EventKind::kick_off);
  EXPECT_EQ(events[0].team, Team::opponent);
  EXPECT_NEAR(events[0].t_s, 0.0, 1e-9);
  EXPECT_EQ(events[1].kind, EventKind::half_time);
  EXPECT_NEAR(events[1].t_s, 1.0, 1e-9);
  EXPECT_EQ(events[2].kind, EventKind::kick_off);
  EXPECT_EQ(events[2].team, Team::own);
  EXPECT_NEAR(events[2].t_s, 1.5, 1e-9);
  EXPECT_EQ(events[3].kind, EventKind::full_time);
  EXPECT_NEAR(events[3].t_s, 2.5, 1e-9);
  EXPECT_TRUE(referee.finished());
  EXPECT_FALSE(referee.in_play());
  EXPECT_EQ(referee.half(), 2);
  // After full time nothing more happens, and there is no more kick-off.
  world.place_ball(3.8, 0.0, 3.0, 0.0);
  play(world, referee, 2.0);
  EXPECT_EQ(referee.events().size(), 4u);
  EXPECT_THROW(referee.kick_off(Team::own), csf::Error);
}

TEST(RefereeHalves, DefaultsAreTwoHalvesOfTenMinutes) {
  const RefereeConfig config;
  EXPECT_EQ(config.halves, 2);
  EXPECT_EQ(config.half_duration_s, 600.0);
  EXPECT_EQ(config.penalty_area_limit_s, 10.0);
}

TEST(RefereeHalves, ThreeHalvesAlternateTheKickOff) {
  World world(match_world(1, 1));
  Referee referee(world, {.half_duration_s = 0.5, .halves = 3, .half_time_break_s = 0.0});
  referee.kick_off(Team::own);
  play(world, referee, 3.0);
  const auto kick_offs = of_kind(referee, EventKind::kick_off);
  ASSERT_EQ(kick_offs.size(), 3u);
  EXPECT_EQ(kick_offs[0].team, Team::own);
  EXPECT_EQ(kick_offs[1].team, Team::opponent);
  EXPECT_EQ(kick_offs[2].team, Team::own);
  EXPECT_EQ(of_kind(referee, EventKind::half_time).size(), 2u);
  EXPECT_TRUE(referee.finished());
  EXPECT_EQ(referee.half(), 3);
}

TEST(RefereeHalves, TheClockRunsThroughTheGoalPauseAndHalfTimeWins) {
  World world(match_world(1, 1));
  Referee referee(world,
                  {.half_duration_s = 2.0, .restart_pause_s = 5.0, .half_time_break_s = 0.5});
  referee.kick_off(Team::own);
  world.place_ball(3.8, 0.0, 2.0, 0.0);
  play(world, referee, 3.0);
  const auto& events = referee.events();
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[1].kind, EventKind::goal);
  EXPECT_LT(events[1].t_s, 1.0);
  EXPECT_EQ(events[2].kind, EventKind::half_time);
  EXPECT_NEAR(events[2].t_s, 2.0, 1e-9);
  // The second half is kicked off by the team that did not kick off the first.
  EXPECT_EQ(events[3].kind, EventKind::kick_off);
  EXPECT_EQ(events[3].team, Team::opponent);
  EXPECT_NEAR(events[3].t_s, 2.5, 1e-9);
  EXPECT_EQ(referee.half(), 2);
  EXPECT_EQ(referee.score(), (Score{1, 0}));
}

// --- The 10-second rule -----------------------------------------------------------------------

// One own field player (robot 0), one opponent (robot 1); robot 0 is put at `pose` right after
// the kick-off.
struct AreaCase {
  World world{match_world(1, 1)};
  Referee referee;
  explicit AreaCase(RefereeConfig config, csf::model::Pose2D pose = {-4.0, 1.0, 0.0})
      : referee(world, std::move(config)) {
    referee.kick_off(Team::opponent);
    world.place_robot(0, pose);
  }
};

TEST(RefereePenaltyArea, RobotStayingTooLongInItsOwnAreaIsRecordedOnce) {
  AreaCase c({});
  play(c.world, c.referee, 5.0);
  EXPECT_NEAR(c.referee.time_in_penalty_area(0), 5.0, 1e-9);
  EXPECT_EQ(c.referee.time_in_penalty_area(1), 0.0);
  play(c.world, c.referee, 5.0);
  EXPECT_TRUE(of_kind(c.referee, EventKind::penalty_area_violation).empty()) << "10 s is allowed";
  play(c.world, c.referee, 10.0);
  const auto violations = of_kind(c.referee, EventKind::penalty_area_violation);
  ASSERT_EQ(violations.size(), 1u) << "one event per stay";
  EXPECT_EQ(violations[0].robot, 0);
  EXPECT_EQ(violations[0].team, Team::own);
  EXPECT_NEAR(violations[0].t_s, 10.1, 1e-9);  // the first observation past the limit
  EXPECT_NE(violations[0].text.find("its own penalty area"), std::string::npos);
  // Recorded only: the robot is where it was.
  EXPECT_NEAR(c.world.robot(0).pose.x, -4.0, 1e-5);
  EXPECT_NEAR(c.referee.time_in_penalty_area(0), 20.0, 1e-9);
}

TEST(RefereePenaltyArea, RemoveConsequencePlacesTheRobotOutside) {
  AreaCase c({.consequence = RefereeConfig::PenaltyAreaConsequence::remove_from_area});
  play(c.world, c.referee, 10.5);
  const auto violations = of_kind(c.referee, EventKind::penalty_area_violation);
  ASSERT_EQ(violations.size(), 1u);
  EXPECT_NE(violations[0].text.find("placed outside"), std::string::npos) << violations[0].text;
  const Rect area = c.world.config().field.penalty_area(End::own);
  EXPECT_FALSE(body_overlaps(body(c.world, 0), area));
  EXPECT_LT(c.world.robot(0).pose.x, 0.0);
  EXPECT_EQ(c.referee.time_in_penalty_area(0), 0.0);
  play(c.world, c.referee, 12.0);
  EXPECT_EQ(of_kind(c.referee, EventKind::penalty_area_violation).size(), 1u);
}

TEST(RefereePenaltyArea, RobotLeavingInTimeIsNotRecorded) {
  AreaCase c({}, {-3.9, 1.0, 0.0});
  play(c.world, c.referee, 8.0);
  EXPECT_NEAR(c.referee.time_in_penalty_area(0), 8.0, 1e-9);
  c.world.set_command(0, {.v = 0.8});
  play(c.world, c.referee, 1.5);
  c.world.set_command(0, {});
  EXPECT_EQ(c.referee.time_in_penalty_area(0), 0.0);
  EXPECT_FALSE(body_overlaps(body(c.world, 0), c.world.config().field.penalty_area(End::own)));
  play(c.world, c.referee, 10.0);
  EXPECT_TRUE(of_kind(c.referee, EventKind::penalty_area_violation).empty());
  // Re-entering starts a new stay from zero.
  c.world.place_robot(0, {-4.0, 1.0, 0.0});
  play(c.world, c.referee, 9.0);
  EXPECT_TRUE(of_kind(c.referee, EventKind::penalty_area_violation).empty());
}

TEST(RefereePenaltyArea, TouchingTheAreaWithAnyPartOfTheBodyCounts) {
  const double half_length = 0.45 / 2;
  AreaCase c({.penalty_area_limit_s = 1.0}, {-3.5 + half_length - 0.02, 0.0, 0.0});
  play(c.world, c.referee, 2.0);
  EXPECT_EQ(of_kind(c.referee, EventKind::penalty_area_violation).size(), 1u);
  AreaCase d({.penalty_area_limit_s = 1.0}, {-3.5 + half_length + 0.02, 0.0, 0.0});
  play(d.world, d.referee, 2.0);
  EXPECT_TRUE(of_kind(d.referee, EventKind::penalty_area_violation).empty());
}

TEST(RefereePenaltyArea, TheGoalkeeperIsExemptInItsOwnArea) {
  // The kick-off puts the goalkeepers into their areas; the same robots as field players break
  // the rule.
  for (const bool keepers : {true, false}) {
    SCOPED_TRACE(keepers ? "goalkeepers" : "field players");
    World world(match_world(2, 2));
    RefereeConfig config{.penalty_area_limit_s = 3.0};
    if (keepers) config.goalkeepers = {1, 3};
    Referee referee(world, config);
    referee.kick_off(Team::own);
    if (!keepers) {  // no goalkeeper spot: put robots 1 and 3 where the keepers would stand
      world.place_robot(1, {-4.0, 0.0, 0.0});
      world.place_robot(3, {4.0, 0.0, std::numbers::pi});
    }
    EXPECT_TRUE(
        world.config().field.penalty_area(End::own).contains(world.robot(1).pose.position()));
    play(world, referee, 5.0);
    const auto violations = of_kind(referee, EventKind::penalty_area_violation);
    if (keepers) {
      EXPECT_TRUE(violations.empty());
      EXPECT_EQ(referee.time_in_penalty_area(1), 0.0);
    } else {
      ASSERT_EQ(violations.size(), 2u);
      EXPECT_EQ(violations[0].robot, 1);
      EXPECT_EQ(violations[1].robot, 3);
      EXPECT_EQ(violations[1].team, Team::opponent);
    }
  }
}

TEST(RefereePenaltyArea, TheOtherTeamsAreaCountsUnlessOwnOnly) {
  for (const auto areas :
       {RefereeConfig::PenaltyAreas::both, RefereeConfig::PenaltyAreas::own_only}) {
    World world(match_world(1, 1));
    // Robot 1 (opponent) is a goalkeeper: exempt in its own area (+x), not in the own team's.
    Referee referee(world,
                    {.penalty_area_limit_s = 2.0, .penalty_areas = areas, .goalkeepers = {1}});
    referee.kick_off(Team::own);
    world.place_robot(0, {4.0, 1.0, 0.0});                 // own robot in the opponent's area
    world.place_robot(1, {-4.0, -1.0, std::numbers::pi});  // the opponent keeper in ours
    play(world, referee, 3.0);
    const auto violations = of_kind(referee, EventKind::penalty_area_violation);
    if (areas == RefereeConfig::PenaltyAreas::both) {
      ASSERT_EQ(violations.size(), 2u);
      EXPECT_EQ(violations[0].robot, 0);
      EXPECT_NE(violations[0].text.find("the other team's"), std::string::npos);
      EXPECT_EQ(violations[1].robot, 1);
    } else {
      EXPECT_TRUE(violations.empty());
    }
  }
}

TEST(RefereePenaltyArea, StoppedPlayDoesNotCount) {
  World world(match_world(1, 1));
  Referee referee(world, {.restart_pause_s = 3.0, .penalty_area_limit_s = 2.0});
  referee.kick_off(Team::own);
  world.place_robot(0, {-4.0, 1.0, 0.0});
  world.place_ball(3.8, 0.0, 2.0, 0.0);  // a goal at once: play stops
  play(world, referee, 2.9);
  EXPECT_EQ(of_kind(referee, EventKind::goal).size(), 1u);
  EXPECT_TRUE(of_kind(referee, EventKind::penalty_area_violation).empty());
}

// --- Configuration ---------------------------------------------------------------------------

struct BadConfig {
  const char* name;
  std::function<void(RefereeConfig&)> spoil;
  const char* message;
  // ctest prints the parameter of each case; its name, not its bytes.
  friend void PrintTo(const BadConfig& c, std::ostream* os) { *os << c.name; }
};

class RefereeConfigCheck : public ::testing::TestWithParam<BadConfig> {};

TEST_P(RefereeConfigCheck, RejectsNamingTheKeyValueAndRange) {
  World world(match_world(1, 1));
  RefereeConfig config;
  GetParam().spoil(config);
  try {
    Referee referee(world, config);
    FAIL() << "expected config_invalid";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
    EXPECT_EQ(std::string(e.what()), GetParam().message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    RefereeKeys, RefereeConfigCheck,
    ::testing::Values(
        BadConfig{"HalfDuration", [](auto& c) { c.half_duration_s = -1; },
                  "referee.half_duration_s = -1 must be a positive finite number of seconds"},
        BadConfig{"HalfDurationNaN", [](auto& c) { c.half_duration_s = std::nan(""); },
                  "referee.half_duration_s = nan must be a positive finite number of seconds"},
        BadConfig{"Halves", [](auto& c) { c.halves = 0; },
                  "referee.halves = 0 must lie in [1, 10]"},
        BadConfig{"RestartPause", [](auto& c) { c.restart_pause_s = -0.5; },
                  "referee.restart_pause_s = -0.5 must be a non-negative finite number of "
                  "seconds"},
        BadConfig{"HalfTimeBreak", [](auto& c) { c.half_time_break_s = -2; },
                  "referee.half_time_break_s = -2 must be a non-negative finite number of "
                  "seconds"},
        BadConfig{"PenaltyAreaLimit", [](auto& c) { c.penalty_area_limit_s = 0; },
                  "referee.penalty_area_limit_s = 0 must be a positive finite number of seconds"},
        BadConfig{"StuckTime", [](auto& c) { c.stuck_time_s = 0; },
                  "referee.stuck_time_s = 0 must be a positive finite number of seconds"},
        BadConfig{"StuckSpeed", [](auto& c) { c.stuck_speed = -0.1; },
                  "referee.stuck_speed = -0.1 must be a non-negative finite number of m/s"},
        BadConfig{"StuckContactMargin", [](auto& c) { c.stuck_contact_margin = 0.6; },
                  "referee.stuck_contact_margin = 0.6 must lie in [0, 0.5] m"},
        BadConfig{"DroppedBallClearance", [](auto& c) { c.dropped_ball_clearance = -1; },
                  "referee.dropped_ball_clearance = -1 must be a non-negative finite number of "
                  "metres"},
        BadConfig{"BallOutInset", [](auto& c) { c.ball_out_inset = 0.1; },
                  "referee.ball_out_inset = 0.1 must lie in (ball radius 0.11, half the field "
                  "width 2.5) m"},
        BadConfig{"UnknownGoalkeeper", [](auto& c) { c.goalkeepers = {2}; },
                  "referee.goalkeepers: robot 2 does not exist (the world has 2 robots)"},
        BadConfig{"TwoGoalkeepers",
                  [](auto& c) {
                    c.goalkeepers = {1, 0, 1};
                  },
                  "referee.goalkeepers: robot 1 is a second goalkeeper of the opponent team (at "
                  "most one per team)"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(RefereeConfigCheck, UnknownRobotForTheAreaTime) {
  World world(match_world(1, 1));
  Referee referee(world);
  EXPECT_THROW(referee.time_in_penalty_area(2), csf::Error);
  EXPECT_EQ(referee.time_in_penalty_area(1), 0.0);
}

// --- Events and determinism -------------------------------------------------------------------

TEST(RefereeEvents, TakeNewEventsReturnsEachEventOnce) {
  World world(match_world(1, 1));
  Referee referee(world, {.half_duration_s = 0.5, .half_time_break_s = 0.0});
  referee.kick_off(Team::own);
  const auto first = referee.take_new_events();
  ASSERT_EQ(first.size(), 1u);
  EXPECT_TRUE(referee.take_new_events().empty());
  play(world, referee, 0.5);
  const auto second = referee.take_new_events();
  ASSERT_EQ(second.size(), 2u);  // half time, kick-off of half 2 (no break)
  EXPECT_EQ(second[0].kind, EventKind::half_time);
  EXPECT_EQ(second[1].kind, EventKind::kick_off);
  EXPECT_EQ(referee.events().size(), 3u);
  EXPECT_STREQ(csf::sim::to_string(EventKind::penalty_area_violation), "penalty_area_violation");
}

// A little match with everything: pushing robots, goals, a robot parked in an area.
std::vector<RefereeEvent> scripted_match() {
  World world(match_world(3, 3));
  Referee referee(world, {.half_duration_s = 15.0,
                          .restart_pause_s = 0.5,
                          .penalty_area_limit_s = 3.0,
                          .consequence = RefereeConfig::PenaltyAreaConsequence::remove_from_area,
                          .goalkeepers = {0, 3},
                          .stuck_time_s = 1.0});
  referee.kick_off(Team::own);
  for (int cycle = 0; !referee.finished(); ++cycle) {
    for (int i = 0; i < world.robot_count(); ++i) {
      const double phase = 0.05 * cycle + i;
      world.set_command(i, {.v = 0.6 * std::sin(phase), .omega = 1.5 * std::cos(0.7 * phase)});
    }
    if (cycle % 60 == 30 && referee.in_play()) {
      try {  // a shot at the opponent goal, unless a robot stands on the spot
        world.place_ball(3.5, 0.3, 2.5, 0.0);
      } catch (const csf::Error&) {
      }
    }
    world.step_cycle();
    referee.observe();
  }
  return referee.events();
}

TEST(RefereeEvents, AMatchIsDeterministic) {
  const auto a = scripted_match();
  const auto b = scripted_match();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_GE(a.size(), 4u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t_s, b[i].t_s);
    EXPECT_EQ(a[i].kind, b[i].kind);
    EXPECT_EQ(a[i].text, b[i].text);
  }
  EXPECT_EQ(a.back().kind, EventKind::full_time);
}

}  // namespace
