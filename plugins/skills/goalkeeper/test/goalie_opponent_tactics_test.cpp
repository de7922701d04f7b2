// Tactics (e) and (f) through the test kit: the keeper ends on the line the opponent's heading
// (e) or its run-up through the ball (f) draws across its own line — computed here from the
// poses alone — and, switched off for the game, or with nothing heading for the goal, it holds
// the block position instead.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <csf/goalkeeper/keeper_geometry.hpp>

#include "goalie_test_support.hpp"

namespace {

using namespace csf::goalkeeper;
using namespace csf::goalkeeper::test;
using Eigen::Vector2d;

constexpr const char* kHeading = "GoalieInterceptOpponentHeading";
constexpr const char* kRunUp = "GoalieOpponentBallHeading";

// Where the line through `p` along `d` meets x = line_x.
double on_keeper_line(const Vector2d& p, const Vector2d& d) {
  return p.y() + d.y() * (goal().line_x - p.x()) / d.x();
}

double settle(const std::string& skill, const std::optional<Ball>& ball,
              const std::vector<Opponent>& opponents, const ParameterList& parameters = {}) {
  const Outcome r =
      run(skill, on_line(0.0), still(ball, opponents), 40, parameters, {.max_speed = 1.5});
  EXPECT_TRUE(r.limits_kept) << skill;
  EXPECT_LT(r.widest_off_line, 0.02) << skill;
  return r.pose.y;
}

// An opponent at (−2.5, 0.8) with the ball between its flippers, heading for the far side of
// the goal: not where blocking would put the keeper.
const Opponent kOwner{-2.5, 0.8, std::atan2(-1.5, -2.0)};
Vector2d owners_ball() {
  return kOwner.position() + 0.33 * Vector2d(std::cos(kOwner.theta), std::sin(kOwner.theta));
}

TEST(GoalieInterceptOpponentHeading, StandsWhereTheOwnersHeadingCrossesItsLine) {
  const Vector2d ball = owners_ball();
  const double expected =
      on_keeper_line(kOwner.position(), {std::cos(kOwner.theta), std::sin(kOwner.theta)});
  const Opponent bystander{-1.0, -1.5, 0.0};  // farther from the ball: not the owner
  const double y = settle(kHeading, Ball{ball}, {bystander, kOwner});
  EXPECT_NEAR(y, expected, 0.02);
  EXPECT_GT(std::abs(expected - block_y(goal(), ball)), 0.2);  // the test can tell them apart
  RecordProperty("error_m", std::to_string(std::abs(y - expected)));
}

TEST(GoalieOpponentBallHeading, StandsWhereTheLineFromTheOpponentThroughTheBallCrossesItsLine) {
  const Opponent runner{-2.0, 1.5, 0.0};  // its own heading does not matter here
  const Vector2d ball(-2.8, 0.9);
  const double expected = on_keeper_line(ball, ball - runner.position());
  const double y = settle(kRunUp, Ball{ball}, {runner});
  EXPECT_NEAR(y, expected, 0.02);
  EXPECT_GT(std::abs(expected - block_y(goal(), ball)), 0.2);
  RecordProperty("error_m", std::to_string(std::abs(y - expected)));
}

TEST(GoalieOpponentTactics, SwitchedOffForTheGameTheyHoldTheBlockPosition) {
  const Vector2d ball = owners_ball();
  const double blocking = settle("GoalieBlock", Ball{ball}, {kOwner});
  EXPECT_NEAR(settle(kHeading, Ball{ball}, {kOwner}, {{"enabled", false}}), blocking, 1e-6);
  EXPECT_NEAR(settle(kRunUp, Ball{ball}, {kOwner}, {{"enabled", false}}), blocking, 1e-6);
  EXPECT_NEAR(blocking, block_y(goal(), ball), 0.02);
}

TEST(GoalieOpponentTactics, WithNothingHeadingForTheGoalTheyBlock) {
  const Vector2d ball(-2.5, 0.5);
  const double blocking = block_y(goal(), ball);
  // (e): the owner faces away from the goal; (f): the opponent stands between ball and goal.
  EXPECT_NEAR(settle(kHeading, Ball{ball}, {{-2.2, 0.5, 0.0}}), blocking, 0.02);
  EXPECT_NEAR(settle(kRunUp, Ball{ball}, {{-3.0, 0.5, 0.0}}), blocking, 0.02);
  // No opponent at all.
  EXPECT_NEAR(settle(kHeading, Ball{ball}, {}), blocking, 0.02);
  EXPECT_NEAR(settle(kRunUp, Ball{ball}, {}), blocking, 0.02);
}

TEST(GoalieOpponentTactics, ALineWideOfTheGoalTakesTheKeeperToTheNearPostOnly) {
  const Opponent wide{-2.0, 0.0, std::atan2(2.0, -1.0)};  // aiming far beside the goal
  EXPECT_NEAR(settle(kHeading, Ball{wide.position() + Vector2d(-0.15, 0.3)}, {wide}),
              goal().y_limit, 0.02);
}

}  // namespace
