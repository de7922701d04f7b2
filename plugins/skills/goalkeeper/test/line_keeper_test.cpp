// The line-keeping controller alone, in a closed kinematic loop: it moves along the line without
// turning, turns first from the kick-off pose, steers back onto the line when pushed off it,
// turns to a tactic's heading only at the target, brakes on unusable input, refuses bad
// configurations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <csf/error.hpp>
#include <csf/goalkeeper/line_keeper.hpp>

#include "goalie_test_support.hpp"

namespace {

using namespace csf::goalkeeper;
using csf::goalkeeper::test::goal;
using csf::goalkeeper::test::kHalfPi;
using csf::goalkeeper::test::kPeriod;
using csf::goalkeeper::test::on_line;
using csf::model::MotionCommand;
using csf::model::Pose2D;

LineKeeperConfig config() {
  LineKeeperConfig c;
  c.line_x = goal().line_x;
  c.line_heading = line_heading();
  c.y_limit = goal().y_limit;
  return c;
}

struct Trace {
  Pose2D pose;
  double widest_off_line = 0.0;
  double widest_heading_error = 0.0;
  int first_moving_cycle = -1;  // the first cycle with |v| > 0
  double heading_error_then = 0.0;
  bool reached = false;
};

Trace follow(LineKeeper& keeper, Pose2D pose, const KeeperTarget& target, int cycles) {
  Trace t;
  for (int k = 0; k < cycles; ++k) {
    const MotionCommand c = keeper.step(pose, target, kPeriod);
    const double heading_error = std::abs(csf::model::normalize_angle(pose.theta + kHalfPi));
    if (t.first_moving_cycle < 0 && std::abs(c.v) > 1e-9) {
      t.first_moving_cycle = k;
      t.heading_error_then = heading_error;
    }
    pose = csf::skills::test::drive(pose, c, kPeriod);
    t.widest_off_line = std::max(t.widest_off_line, std::abs(pose.x - goal().line_x));
    t.widest_heading_error = std::max(t.widest_heading_error, heading_error);
    t.reached = t.reached || keeper.at_target();
  }
  t.pose = pose;
  return t;
}

TEST(GoalieLineKeeper, MovesAlongTheLineWithoutTurning) {
  LineKeeper keeper(config());
  const Trace t = follow(keeper, on_line(0.6), {-0.6, std::nullopt}, 30);
  EXPECT_NEAR(t.pose.y, -0.6, 0.03);
  EXPECT_LT(t.widest_off_line, 0.005);
  EXPECT_LT(t.widest_heading_error, 0.01);
  EXPECT_TRUE(keeper.at_target());
}

TEST(GoalieLineKeeper, TurnedToATacticsHeadingItFollowsATargetMovedBySixCentimetres) {
  // Arrived and turned to a tactic's heading (the corner), the keeper keeps that heading, and so
  // stands, until the target moves farther than leave_tolerance; with 10 cm a target moved 6-9
  // cm, as a ball beside the goal moves it, left the keeper where it was.
  LineKeeper keeper(config());
  const double turned = -kHalfPi + 0.6;
  Trace t = follow(keeper, on_line(0.0), {0.0, turned}, 30);
  ASSERT_TRUE(keeper.at_target());
  t = follow(keeper, t.pose, {0.06, turned}, 40);
  EXPECT_NEAR(t.pose.y, 0.06, 0.021);
  EXPECT_NEAR(t.pose.theta, turned, config().heading_tolerance);
}

TEST(GoalieLineKeeper, FromTheKickOffPoseItTurnsBeforeItDrives) {
  // The referee places the keeper facing the opponent goal, its back 0.15 m from the goal line
  // (sim/src/referee.cpp): centre at x = −4.5 + 0.15 + 0.225.
  LineKeeper keeper(config());
  const Trace t = follow(keeper, {-4.125, 0.0, 0.0}, {0.5, std::nullopt}, 40);
  EXPECT_GT(t.first_moving_cycle, 0);
  EXPECT_LT(t.heading_error_then, config().drive_angle + config().max_lateral_angle);
  EXPECT_NEAR(t.pose.y, 0.5, 0.03);
  EXPECT_NEAR(t.pose.theta, -kHalfPi, 0.05);
  EXPECT_LT(std::abs(t.pose.x - goal().line_x), config().recover_enter);
}

TEST(GoalieLineKeeper, SteersBackOntoTheLineWhileDriving) {
  LineKeeper keeper(config());
  Pose2D start = on_line(0.6);
  start.x += 0.08;  // off, but not so far that it goes straight back
  const Trace t = follow(keeper, start, {-0.6, std::nullopt}, 40);
  EXPECT_LT(std::abs(t.pose.x - goal().line_x), 0.02);
  EXPECT_LT(t.widest_heading_error, config().max_lateral_angle + 0.02);
  EXPECT_NEAR(t.pose.y, -0.6, 0.03);
}

TEST(GoalieLineKeeper, PushedFarOffItGoesStraightBackToTheLine) {
  LineKeeper keeper(config());
  Pose2D start = on_line(0.3);
  start.x += 0.5;
  const Trace t = follow(keeper, start, {0.3, std::nullopt}, 60);
  EXPECT_LT(std::abs(t.pose.x - goal().line_x), config().recover_exit + 0.01);
  EXPECT_NEAR(t.pose.y, 0.3, 0.03);
  EXPECT_NEAR(t.pose.theta, -kHalfPi, 0.05);
  EXPECT_FALSE(keeper.recovering());
}

TEST(GoalieLineKeeper, TurnsToATacticsHeadingOnlyAtTheTarget) {
  LineKeeper keeper(config());
  const double turned = -kHalfPi + 1.0;
  const Trace there = follow(keeper, on_line(-0.5), {0.5, turned}, 40);
  EXPECT_NEAR(there.pose.theta, turned, config().heading_tolerance);
  EXPECT_NEAR(there.pose.y, 0.5, 0.03);
  EXPECT_TRUE(keeper.at_target());
  // Sent elsewhere, it turns back to the line heading before it drives.
  const Trace back = follow(keeper, there.pose, {-0.5, std::nullopt}, 40);
  EXPECT_GT(back.first_moving_cycle, 0);
  EXPECT_LT(back.heading_error_then, config().drive_angle + config().max_lateral_angle);
  EXPECT_NEAR(back.pose.y, -0.5, 0.03);
}

TEST(GoalieLineKeeper, BrakesOnAnUnusablePoseOrTarget) {
  LineKeeper keeper(config());
  keeper.reset({.v = 1.0, .omega = 1.0});
  const MotionCommand c = keeper.step({NAN, 0.0, -kHalfPi}, {0.0, std::nullopt}, kPeriod);
  EXPECT_NEAR(c.v, 1.0 - 1.5 * kPeriod, 1e-12);  // within the braking limit, not a jump to 0
  EXPECT_NEAR(c.omega, 1.0 - 6.0 * kPeriod, 1e-12);
  const MotionCommand d = keeper.step(on_line(0.0), {INFINITY, std::nullopt}, kPeriod);
  EXPECT_LT(std::abs(d.v), std::abs(c.v));
  EXPECT_FALSE(keeper.at_target());
}

TEST(GoalieLineKeeper, RefusesABadConfiguration) {
  LineKeeperConfig c = config();
  c.limits.max_speed = 0.0;
  EXPECT_THROW(LineKeeper{c}, csf::Error);
  c = config();
  c.leave_tolerance = c.arrive_tolerance;
  EXPECT_THROW(LineKeeper{c}, csf::Error);
  c = config();
  c.drive_angle = 1.0;  // with the steering, too far from the line heading to drive
  EXPECT_THROW(LineKeeper{c}, csf::Error);
}

}  // namespace
