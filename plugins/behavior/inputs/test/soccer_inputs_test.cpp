// The propositions and features, on hand-computed situations (2001 field: 9 × 5 m, goals 2 m
// wide, penalty areas 1 m deep and 3 m wide; body 0.45 × 0.42 m, plate 0.225 m ahead).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include <csf/behavior/soccer_inputs.hpp>
#include <csf/error.hpp>
#include <csf/features.hpp>
#include <csf/skills/test/scripted_world.hpp>

namespace {

using csf::behavior::SoccerInputs;
using csf::behavior::SoccerInputsConfig;
using csf::model::BehaviorInputs;
using csf::model::Pose2D;
using csf::model::Role;
using csf::model::RoleState;
using csf::model::WorldModel;
using csf::skills::test::world_of;
using namespace std::chrono_literals;
constexpr double kPi = std::numbers::pi;

csf::TimePoint at(double s) {
  return csf::TimePoint{} +
         std::chrono::duration_cast<csf::Duration>(std::chrono::duration<double>(s));
}

WorldModel with_ball(const Pose2D& self, Eigen::Vector2d ball, csf::TimePoint seen = at(0.0),
                     double speed = 0.0, double heading = 0.0) {
  WorldModel w = world_of(self, 2, {}, {}, ball);
  w.ball->track.stamp = seen;
  w.ball->track.state(2) = heading;
  w.ball->track.state(3) = speed;
  w.ball->track.covariance.setZero();
  return w;
}

BehaviorInputs inputs_of(const WorldModel& w, const RoleState& role = {},
                         csf::TimePoint now = at(0.0)) {
  SoccerInputs s;
  BehaviorInputs out;
  s.update(w, role, nullptr, nullptr, now, out);
  return out;
}

double value(const BehaviorInputs& in, const char* name) {
  const auto v = in.get(name);
  EXPECT_TRUE(v.has_value()) << name;
  return v.value_or(std::nan(""));
}

TEST(SoccerInputs, WritesEveryBuiltinFeatureAndPropositionWithAndWithoutABall) {
  for (const WorldModel& w : {world_of({0, 0, 0}, 2), with_ball({0, 0, 0}, {1.0, 1.0})}) {
    const BehaviorInputs in = inputs_of(w);
    for (const auto* registry :
         {&csf::FeatureRegistry::builtin(), &csf::FeatureRegistry::builtin_propositions()}) {
      for (const auto& f : registry->all()) {
        const auto v = in.get(f.name);
        ASSERT_TRUE(v.has_value()) << f.name;
        EXPECT_TRUE(std::isfinite(*v)) << f.name;
      }
    }
  }
}

TEST(SoccerInputs, BallRelativeToTheRobotAndTheGoals) {
  const BehaviorInputs in = inputs_of(with_ball({0.0, 0.0, kPi / 2}, {1.0, 1.0}));
  EXPECT_DOUBLE_EQ(value(in, "ball_seen"), 1.0);
  EXPECT_NEAR(value(in, "ball.distance"), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(value(in, "ball.angle"), -kPi / 4, 1e-12);  // ahead-right of a robot facing +y
  EXPECT_NEAR(value(in, "ball.to_own_goal"), std::hypot(5.5, 1.0), 1e-12);
  EXPECT_NEAR(value(in, "ball.to_opponent_goal"), std::hypot(3.5, 1.0), 1e-12);
  EXPECT_NEAR(value(in, "goal.distance"), 4.5, 1e-12);
  EXPECT_NEAR(value(in, "goal.angle"), -kPi / 2, 1e-12);
  EXPECT_NEAR(value(in, "own_goal.distance"), 4.5, 1e-12);
  EXPECT_DOUBLE_EQ(value(in, "have_ball"), 0.0);
}

TEST(SoccerInputs, HaveBallIsTheBallBetweenTheFlippers) {
  // Resting against the plate: 0.225 + 0.11 ahead.
  EXPECT_DOUBLE_EQ(value(inputs_of(with_ball({1, 1, 0}, {1.335, 1.0})), "have_ball"), 1.0);
  EXPECT_DOUBLE_EQ(value(inputs_of(with_ball({1, 1, 0}, {1.335, 1.14})), "have_ball"), 1.0);
  EXPECT_DOUBLE_EQ(value(inputs_of(with_ball({1, 1, 0}, {1.335, 1.2})), "have_ball"), 0.0);
  EXPECT_DOUBLE_EQ(value(inputs_of(with_ball({1, 1, 0}, {1.5, 1.0})), "have_ball"), 0.0);
  EXPECT_DOUBLE_EQ(value(inputs_of(with_ball({1, 1, kPi}, {1.335, 1.0})), "have_ball"), 0.0);
}

TEST(SoccerInputs, BallInAGoalIsBehindItsLineBetweenThePosts) {
  EXPECT_DOUBLE_EQ(value(inputs_of(with_ball({0, 0, 0}, {4.7, 0.9})), "ball_in_opp_goal"), 1.0);
  EXPECT_DOUBLE_EQ(value(inputs_of(with_ball({0, 0, 0}, {4.4, 0.0})), "ball_in_opp_goal"), 0.0);
  EXPECT_DOUBLE_EQ(value(inputs_of(with_ball({0, 0, 0}, {4.7, 1.1})), "ball_in_opp_goal"), 0.0);
  EXPECT_DOUBLE_EQ(value(inputs_of(with_ball({0, 0, 0}, {-4.6, 0.0})), "ball_in_own_goal"), 1.0);
}

TEST(SoccerInputs, AnUnobservedBallIsForgottenAfterBallLostAfter) {
  const WorldModel w = with_ball({0, 0, 0}, {1.0, 0.0}, at(10.0));
  EXPECT_DOUBLE_EQ(value(inputs_of(w, {}, at(12.9)), "ball_seen"), 1.0);
  const BehaviorInputs lost = inputs_of(w, {}, at(13.1));
  EXPECT_DOUBLE_EQ(value(lost, "ball_seen"), 0.0);
  EXPECT_NEAR(value(lost, "ball.age"), 3.1, 1e-9);
  EXPECT_GE(value(lost, "ball.distance"), 20.0);
}

TEST(SoccerInputs, FreeGoalAngleIsSeenFromTheBallPastTheRobots) {
  // From (3.5, 0) the 2 m mouth 1 m away subtends 2·atan(1) = 90°; the robot itself (behind the
  // ball) does not count.
  const BehaviorInputs open = inputs_of(with_ball({2.0, 0.0, 0.0}, {3.5, 0.0}));
  EXPECT_NEAR(value(open, "goal.free_angle"), kPi / 2, 1e-9);
  WorldModel keeper = with_ball({2.0, 0.0, 0.0}, {3.5, 0.0});
  keeper.opponents.push_back(
      {csf::skills::test::track({4.3, 0.3, kPi / 2}, csf::model::ObjectIdentity::opponent)});
  EXPECT_LT(value(inputs_of(keeper), "goal.free_angle"), value(open, "goal.free_angle") - 0.3);
}

TEST(SoccerInputs, ObstacleAheadIsTheNearestRobotInTheCorridorOrTheBorder) {
  WorldModel w = world_of({0.0, 0.0, 0.0}, 2, {}, {{2.0, 0.1, 0.0}, {1.0, 1.5, 0.0}});
  const BehaviorInputs in = inputs_of(w);
  EXPECT_NEAR(value(in, "obstacle.distance"), 2.0 - 0.31 - 0.225, 1e-12);
  EXPECT_NEAR(value(in, "opponent.distance"), std::hypot(1.0, 1.5), 1e-12);
  // Facing the +y wall from y = 1: 1.5 m to the border, less the half body.
  const BehaviorInputs wall = inputs_of(world_of({0.0, 1.0, kPi / 2}, 2));
  EXPECT_NEAR(value(wall, "obstacle.distance"), 1.5 - 0.225, 1e-12);
  EXPECT_NEAR(value(wall, "self.border_distance"), 1.5, 1e-12);
}

TEST(SoccerInputs, RoleAndPreferredPose) {
  RoleState role;
  role.role = Role::strategic;
  role.preferred_pose[static_cast<std::size_t>(Role::strategic)] = {-3.0, 0.0, kPi / 2};
  const BehaviorInputs in = inputs_of(world_of({0.0, 0.0, 0.0}, 2), role);
  EXPECT_DOUBLE_EQ(value(in, "role_strategic"), 1.0);
  EXPECT_DOUBLE_EQ(value(in, "role_active"), 0.0);
  EXPECT_NEAR(value(in, "self.preferred_pose_distance"), 3.0, 1e-12);
  EXPECT_NEAR(value(in, "self.preferred_pose_angle"), kPi / 2, 1e-12);
}

TEST(SoccerInputs, StallTimeGrowsWhileTheCommandMakesNoProgress) {
  SoccerInputs s;
  BehaviorInputs out;
  const WorldModel w = world_of({0, 0, 0}, 2);
  csf::model::AppliedCommand pushing{{0.5, 0.0, 0.0}};
  csf::model::Odometry stuck;  // velocity 0
  csf::model::Odometry moving;
  moving.velocity.vx = 0.45;
  for (int k = 0; k <= 10; ++k) s.update(w, {}, &stuck, &pushing, at(0.1 * k), out);
  EXPECT_NEAR(value(out, "self.stall_time"), 1.0, 1e-9);
  s.update(w, {}, &moving, &pushing, at(1.1), out);
  EXPECT_DOUBLE_EQ(value(out, "self.stall_time"), 0.0);
  // Turning on the spot against an obstacle stalls too; standing still does not. The period
  // before the first stalled update counts (the robot was last seen free at its start).
  csf::model::AppliedCommand turning{{0.0, 0.0, 2.0}};
  s.update(w, {}, &stuck, &turning, at(1.2), out);
  s.update(w, {}, &stuck, &turning, at(1.3), out);
  EXPECT_NEAR(value(out, "self.stall_time"), 0.2, 1e-9);
  csf::model::AppliedCommand standing{};
  s.update(w, {}, &stuck, &standing, at(1.4), out);
  EXPECT_DOUBLE_EQ(value(out, "self.stall_time"), 0.0);
}

TEST(SoccerInputs, PenaltyAreaTimeCountsWhileTheBodyOverlapsAnArea) {
  SoccerInputs s;
  BehaviorInputs out;
  // The opponent area spans x ∈ [3.5, 4.5]; a body centred at x = 3.3 reaches 3.525.
  for (int k = 0; k <= 20; ++k)
    s.update(world_of({3.3, 0, 0}, 2), {}, nullptr, nullptr, at(0.1 * k), out);
  EXPECT_NEAR(value(out, "self.penalty_area_time"), 2.0, 1e-9);
  s.update(world_of({3.2, 0, 0}, 2), {}, nullptr, nullptr, at(2.1), out);
  EXPECT_DOUBLE_EQ(value(out, "self.penalty_area_time"), 0.0);
  // Turned sideways the same centre does not reach it (half width 0.21).
  s.update(world_of({3.28, 0, kPi / 2}, 2), {}, nullptr, nullptr, at(2.2), out);
  s.update(world_of({3.28, 0, kPi / 2}, 2), {}, nullptr, nullptr, at(2.3), out);
  EXPECT_DOUBLE_EQ(value(out, "self.penalty_area_time"), 0.0);
  // As the referee counts it: from the last update that saw the robot outside.
  s.update(world_of({-3.5, 1.0, 0.3}, 2), {}, nullptr, nullptr, at(2.4), out);
  s.update(world_of({-3.5, 1.0, 0.3}, 2), {}, nullptr, nullptr, at(2.5), out);
  EXPECT_NEAR(value(out, "self.penalty_area_time"), 0.2, 1e-9);
}

TEST(SoccerInputs, ATeammatesPassRequestHoldsForHalfASecond) {
  SoccerInputs s;
  BehaviorInputs out;
  csf::model::TeamMessage request;
  request.header.sender = 3;
  request.pass_request = csf::model::PassRequest{{3.0, 1.0}};
  s.receive(request, at(1.0));
  s.update(world_of({0, 0, 0}, 2), {}, nullptr, nullptr, at(1.4), out);
  EXPECT_DOUBLE_EQ(value(out, "teammate_waiting_for_pass"), 1.0);
  s.update(world_of({0, 0, 0}, 2), {}, nullptr, nullptr, at(1.6), out);
  EXPECT_DOUBLE_EQ(value(out, "teammate_waiting_for_pass"), 0.0);
  request.header.sender = 1;  // the goalkeeper is no pass target
  s.receive(request, at(2.0));
  s.update(world_of({0, 0, 0}, 2), {}, nullptr, nullptr, at(2.1), out);
  EXPECT_DOUBLE_EQ(value(out, "teammate_waiting_for_pass"), 0.0);
}

TEST(SoccerInputs, TheGoalkeepersAngles) {
  // A ball at (−3, 1) rolling towards −x at 2 m/s.
  WorldModel w = with_ball({-4.3, 0.0, kPi / 2}, {-3.0, 1.0}, at(0.0), 2.0, kPi);
  // The opponent nearest the ball at (−2, 1), facing the own goal centre (−4.5, 0).
  const double facing = std::atan2(-1.0, -2.5);
  w.opponents.push_back(
      {csf::skills::test::track({-2.0, 1.0, facing}, csf::model::ObjectIdentity::opponent)});
  const BehaviorInputs in = inputs_of(w);
  EXPECT_NEAR(value(in, "ball.speed_to_own_goal"), 2.0, 1e-12);
  EXPECT_NEAR(value(in, "ball.own_goal_angle"), std::atan2(1.0, 1.5), 1e-12);
  EXPECT_NEAR(value(in, "opponent.ball_distance"), 1.0, 1e-12);
  EXPECT_NEAR(value(in, "opponent.heading_to_own_goal"), 0.0, 1e-12);
  // Opponent → ball points along −x; opponent → goal centre at atan2(−1, −2.5).
  EXPECT_NEAR(value(in, "opponent.ball_line_to_own_goal"),
              csf::model::normalize_angle(kPi - facing), 1e-12);
}

TEST(SoccerInputs, TheOwnKickOffIsOnFromTheWhistleUntilTheBallLeavesTheCentre) {
  using Phase = csf::model::GameState::Phase;
  SoccerInputs s;
  BehaviorInputs out;
  const Pose2D kicker{-0.45, 0.0, 0.0};
  auto at_ball = [&](Eigen::Vector2d ball, double t) {
    s.update(with_ball(kicker, ball, at(t)), {}, nullptr, nullptr, at(t), out);
  };
  // No referee: no kick-off, and the last one "long ago".
  at_ball({0.0, 0.0}, 0.5);
  EXPECT_DOUBLE_EQ(value(out, "own_kick_off"), 0.0);
  EXPECT_DOUBLE_EQ(value(out, "opponent_kick_off"), 0.0);
  EXPECT_DOUBLE_EQ(value(out, "game.since_kick_off"), 3600.0);
  // The own kick-off, whistled at 1 s: on while the ball is within 0.5 m of the spot.
  s.referee({.phase = Phase::playing, .kick_off = at(1.0), .own_kick_off = true});
  at_ball({0.05, 0.0}, 1.5);
  EXPECT_DOUBLE_EQ(value(out, "own_kick_off"), 1.0);
  EXPECT_DOUBLE_EQ(value(out, "opponent_kick_off"), 0.0);
  EXPECT_NEAR(value(out, "game.since_kick_off"), 0.5, 1e-9);
  at_ball({0.3, 0.35}, 1.6);  // 0.46 m out: still the kick-off
  EXPECT_DOUBLE_EQ(value(out, "own_kick_off"), 1.0);
  at_ball({0.6, 0.0}, 1.7);  // played
  EXPECT_DOUBLE_EQ(value(out, "own_kick_off"), 0.0);
  at_ball({0.0, 0.0}, 1.8);  // back on the spot: still played
  EXPECT_DOUBLE_EQ(value(out, "own_kick_off"), 0.0);
  EXPECT_NEAR(value(out, "game.since_kick_off"), 0.8, 1e-9);
  // The opponent's kick-off after a goal: theirs until the ball moves, and at most 5 s.
  s.referee({.phase = Phase::stopped, .kick_off = at(1.0), .own_kick_off = true});
  at_ball({0.0, 0.0}, 20.0);
  EXPECT_DOUBLE_EQ(value(out, "own_kick_off"), 0.0);
  s.referee({.phase = Phase::playing, .kick_off = at(22.0), .own_kick_off = false});
  at_ball({0.0, 0.0}, 22.0);
  EXPECT_DOUBLE_EQ(value(out, "own_kick_off"), 0.0);
  EXPECT_DOUBLE_EQ(value(out, "opponent_kick_off"), 1.0);
  EXPECT_DOUBLE_EQ(value(out, "game.since_kick_off"), 0.0);
  at_ball({0.0, 0.0}, 27.0);
  EXPECT_DOUBLE_EQ(value(out, "opponent_kick_off"), 1.0);
  at_ball({0.0, 0.0}, 27.1);  // nobody moved the ball for longer than kick_off_time
  EXPECT_DOUBLE_EQ(value(out, "opponent_kick_off"), 0.0);
}

TEST(SoccerInputs, AKickOffWithoutABallEstimateLastsItsTimeOnly) {
  SoccerInputsConfig c;
  c.kick_off_time = 2.0;
  SoccerInputs s(c);
  BehaviorInputs out;
  s.referee(
      {.phase = csf::model::GameState::Phase::playing, .kick_off = at(0.0), .own_kick_off = true});
  s.update(world_of({-0.45, 0.0, 0.0}, 2), {}, nullptr, nullptr, at(1.9), out);
  EXPECT_DOUBLE_EQ(value(out, "own_kick_off"), 1.0);
  s.update(world_of({-0.45, 0.0, 0.0}, 2), {}, nullptr, nullptr, at(2.1), out);
  EXPECT_DOUBLE_EQ(value(out, "own_kick_off"), 0.0);
}

TEST(SoccerInputsConfig, RejectsNonsense) {
  SoccerInputsConfig c;
  c.stall_progress = 1.5;
  EXPECT_THROW(SoccerInputs{c}, csf::Error);
  c = {};
  c.ball_lost_after = 0.0;
  EXPECT_THROW(SoccerInputs{c}, csf::Error);
  c = {};
  c.kick_off_radius = 0.0;
  EXPECT_THROW(SoccerInputs{c}, csf::Error);
  c = {};
  c.kick_off_time = -1.0;
  EXPECT_THROW(SoccerInputs{c}, csf::Error);
}

}  // namespace
