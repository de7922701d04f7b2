// The tactics (a)–(d) through the test kit, the plugin loaded by path, in scripted closed-loop
// situations: Block stands on the bisector and leaves less open goal than the centre, Intercept
// is at the crossing point before a 2 m/s ball arrives and blends with Block by speed, the
// keeper never leaves its band, TurnToCorner ends turned towards the ball's corner, SearchBall
// alternates steps towards the centre with sweeps; no ball, no pose and bad parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <csf/error.hpp>
#include <csf/goalkeeper/keeper_geometry.hpp>
#include <csf/skills/body.hpp>
#include <csf/skills/test/scripted_world.hpp>

#include "goalie_test_support.hpp"

namespace {

using namespace csf::goalkeeper;
using namespace csf::goalkeeper::test;
using Eigen::Vector2d;

constexpr double kBodyAlongLine = 0.225;  // m, half the body length: the keeper's half-extent
constexpr double kContact = 0.21 + 0.11;  // m, keeper front (half width) plus ball radius

// The largest open part of the goal seen from `ball` (rad), with the keeper a segment on its
// line (heading along it): the shot an attacker would pick.
double largest_gap(const Vector2d& ball, double keeper_y) {
  const Vector2d centre(goal().goal_line_x, 0.0);
  const Vector2d axis = centre - ball;
  auto rel = [&](const Vector2d& p) {
    const Vector2d d = p - ball;
    return std::atan2(axis.x() * d.y() - axis.y() * d.x(), axis.dot(d));
  };
  const double a = rel(goal().left_post), b = rel(goal().right_post);
  const double k1 = rel({goal().line_x, keeper_y - kBodyAlongLine});
  const double k2 = rel({goal().line_x, keeper_y + kBodyAlongLine});
  const double lo = std::min(a, b), hi = std::max(a, b);
  const double klo = std::min(k1, k2), khi = std::max(k1, k2);
  return std::max(std::max(0.0, std::min(klo, hi) - lo), std::max(0.0, hi - std::max(khi, lo)));
}

TEST(GoalieBlock, StandsOnTheBisectorForSeveralBallPositions) {
  double worst_angle_difference = 0.0;
  for (const Vector2d& ball : {Vector2d(-1.0, 0.0), Vector2d(-2.5, 1.5), Vector2d(-3.0, -1.0),
                               Vector2d(-3.5, 0.6), Vector2d(-2.0, -2.0)}) {
    const Outcome r = run("GoalieBlock", on_line(0.0), still(Ball{ball}), 40);
    const Vector2d keeper = r.pose.position();
    auto angle = [&](const Vector2d& post) {
      return std::acos((post - ball).normalized().dot((keeper - ball).normalized()));
    };
    const double difference = std::abs(angle(goal().left_post) - angle(goal().right_post));
    worst_angle_difference = std::max(worst_angle_difference, difference);
    EXPECT_LT(difference, 0.5 * std::numbers::pi / 180) << ball.transpose();
    // The area of attack: never more open goal than standing in the centre; off the axis less.
    EXPECT_LE(largest_gap(ball, r.pose.y), largest_gap(ball, 0.0) + 1e-9);
    if (std::abs(ball.y()) > 0.5) {
      EXPECT_LT(largest_gap(ball, r.pose.y), largest_gap(ball, 0.0));
    }
    EXPECT_LT(r.widest_off_line, 0.01);
    EXPECT_LT(r.widest_heading_error, 0.26);
    EXPECT_TRUE(r.limits_kept);
  }
  RecordProperty("worst_angle_difference_deg",
                 std::to_string(worst_angle_difference * 180 / std::numbers::pi));
}

TEST(GoalieBlock, WithoutABallItHoldsItsPlace) {
  const Outcome r = run("GoalieBlock", on_line(0.4), still(std::nullopt), 30);
  EXPECT_NEAR(r.pose.y, 0.4, 1e-9);
  EXPECT_NEAR(r.pose.x, goal().line_x, 1e-9);
}

TEST(GoalieBlock, HoldsWhereTheBallWasLostNotWhereItWasGoing) {
  // Driving towards a ball that then disappears, it stops within its braking distance.
  auto world = [](int k, const Pose2D& keeper) {
    return keeper_world(keeper, k < 6 ? std::optional<Ball>(Ball{{-2.0, -2.0}}) : std::nullopt);
  };
  const Outcome r = run("GoalieBlock", on_line(0.6), world, 40);
  const double lost_at = r.trace[5].y;
  EXPECT_LT(std::abs(r.pose.y - lost_at), 0.25);
  EXPECT_GT(r.pose.y, block_y(goal(), {-2.0, -2.0}) + 0.2);  // did not go on to the block point
}

TEST(GoalieBlock, StandsAsideForATeammateInFrontOfIt) {
  // A field player in the goal area right in front of the block point (a rusher may pin it
  // there): the keeper leaves it room to turn and leave the area, staying on its own side.
  const Pose2D mate{goal().line_x + 0.35, 0.05, 0.0};
  auto world = [&](int, const Pose2D& keeper) {
    WorldModel w = keeper_world(keeper, Ball{{-1.0, 0.0}});
    w.teammates = csf::skills::test::world_of(keeper, kKeeperNumber, {{mate, 3}}).teammates;
    return w;
  };
  const Outcome r = run("GoalieBlock", on_line(-0.2), world, 40);
  const csf::skills::Body body;
  const double clearance = std::hypot(std::max(0.0, mate.x - r.pose.x - body.width / 2),
                                      std::max(0.0, std::abs(mate.y - r.pose.y) - body.length / 2));
  EXPECT_LT(r.pose.y, -0.4);                           // aside, on its own side
  EXPECT_NEAR(clearance, body.radius() + 0.05, 0.02);  // just the room to turn
  EXPECT_TRUE(r.limits_kept);
  // Without the teammate it blocks in the centre.
  EXPECT_NEAR(run("GoalieBlock", on_line(-0.2), still(Ball{{-1.0, 0.0}}), 40).pose.y, 0.0, 0.02);
}

// A shot at 2 m/s: the ball rolls (slowing at 0.4 m/s²) from `from` along `direction`; the keeper
// starts at `keeper_y`. Returns how far the keeper is from the crossing point when the ball
// reaches its front, and the margin (s) by which it got there first.
struct Save {
  double miss = 1e9;
  double margin = -1e9;
  Outcome run;
};
Save shoot(Vector2d from, Vector2d direction, double keeper_y) {
  Ball ball{from, 2.0 * direction.normalized()};
  const double crossing = from.y() + direction.y() * (goal().line_x - from.x()) / direction.x();
  std::vector<Ball> flight;
  Ball b = ball;
  while (b.position.x() > goal().line_x + kContact) {
    flight.push_back(b);
    b.roll(kPeriod);
  }
  const int arrival = static_cast<int>(flight.size());  // cycles until the ball touches it
  Save s;
  s.run = run("GoalieIntercept", on_line(keeper_y),
              [&](int k, const Pose2D& keeper) {
                return keeper_world(keeper, flight[std::min<std::size_t>(k, flight.size() - 1)]);
              },
              arrival, {}, {.max_speed = 1.5});
  s.miss = std::abs(s.run.pose.y - crossing);
  int there = arrival;  // the first cycle from which it stays within 5 cm
  for (int k = arrival - 1; k >= 0 && std::abs(s.run.trace[k].y - crossing) < 0.05; --k) there = k;
  s.margin = (arrival - 1 - there) * kPeriod;
  return s;
}

TEST(GoalieIntercept, ReachesTheCrossingPointBeforeA2MpsBallArrives) {
  const Save straight = shoot({-1.5, 1.2}, {-3.0, -1.8}, 0.3);
  const Save far_post = shoot({-2.0, -1.5}, {-2.5, 2.3}, -0.2);
  for (const Save* s : {&straight, &far_post}) {
    EXPECT_LT(s->miss, 0.05);
    EXPECT_GT(s->margin, 0.15);  // two cycles or more before the ball
    EXPECT_LT(s->run.widest_off_line, 0.03);
    EXPECT_TRUE(s->run.limits_kept);
  }
  RecordProperty("miss_m", std::to_string(straight.miss) + " " + std::to_string(far_post.miss));
  RecordProperty("margin_s",
                 std::to_string(straight.margin) + " " + std::to_string(far_post.margin));
}

TEST(GoalieIntercept, BlendsBlockAndInterceptByTheBallsSpeedTowardsTheGoal) {
  // The ball's estimate held still at (−3.7, 0.6), moving along (−1, −1.5) at different speeds:
  // its path crosses the keeper's line at y = 0 (fast enough, the ball gets there).
  const Vector2d at(-3.7, 0.6), direction = Vector2d(-1.0, -1.5).normalized();
  const double crossing = 0.6 - 1.5 * (goal().line_x - at.x()) / -1.0;
  const double blocking = block_y(goal(), at);
  auto settle = [&](double speed_to_goal) {
    const Ball ball{at, direction * speed_to_goal / -direction.x()};
    return run("GoalieIntercept", on_line(0.3), still(ball), 40, {}, {.max_speed = 1.5}).pose.y;
  };
  EXPECT_NEAR(settle(0.2), blocking, 0.01);                      // slow: block
  EXPECT_NEAR(settle(0.65), 0.5 * (blocking + crossing), 0.01);  // half-way through the ramp
  EXPECT_NEAR(settle(1.5), crossing, 0.01);                      // fast: intercept
  EXPECT_GT(std::abs(blocking - crossing), 0.3);                 // the test can tell them apart
}

TEST(GoalieIntercept, TrustsTheCrossingAsFarAsTheBallTracksHeading) {
  // A fast ball (1.5 m/s towards the goal) whose track is fresh: its heading not learnt yet
  // (σθ 1.3 rad, as the ball filter starts a track). The keeper stays near the block point
  // rather than running to a crossing the heading does not support; with a settled track
  // (σθ = shot_spread = 0.3 rad) it goes half-way.
  const Vector2d at(-3.7, 0.6), direction = Vector2d(-1.0, -1.5).normalized();
  const double crossing = 0.6 - 1.5 * (goal().line_x - at.x()) / -1.0;
  const double blocking = block_y(goal(), at);
  auto settle = [&](double sigma_heading) {
    const Ball ball{at, direction * 1.5 / -direction.x()};
    auto world = [&](int, const Pose2D& keeper) {
      WorldModel w = keeper_world(keeper, ball);
      w.ball->track.covariance(2, 2) = sigma_heading * sigma_heading;
      return w;
    };
    return run("GoalieIntercept", on_line(0.3), world, 40, {}, {.max_speed = 1.5}).pose.y;
  };
  EXPECT_NEAR(settle(1.3), blocking + 0.05 * (crossing - blocking), 0.01);
  EXPECT_NEAR(settle(0.3), 0.5 * (blocking + crossing), 0.01);
}

TEST(GoalieIntercept, NeverLeavesItsBandNorTurnsAwayFromTheLine) {
  // Eight shots from all over the own half, 2.5 s each, one after another.
  const std::vector<std::pair<Vector2d, Vector2d>> shots = {
      {{-1.0, 2.0}, {-3.4, -2.6}}, {{-2.0, -2.2}, {-2.1, 2.6}}, {{0.0, 0.0}, {-4.5, 0.9}},
      {{-3.0, 2.3}, {-1.5, -2.9}}, {{-2.5, 0.0}, {-2.0, -0.7}}, {{-3.5, -1.8}, {-0.6, 2.4}},
      {{-1.5, 1.0}, {-3.0, 0.0}},  {{-2.8, -0.5}, {-1.7, 1.3}}};
  constexpr int kCyclesPerShot = 25;
  auto world = [&](int k, const Pose2D& keeper) {
    const auto& [from, direction] = shots[static_cast<std::size_t>(k / kCyclesPerShot)];
    Ball ball{from, 2.5 * direction.normalized()};
    for (int i = 0; i < k % kCyclesPerShot; ++i) ball.roll(kPeriod);
    return keeper_world(keeper, ball);
  };
  // Its wheels slip: the heading wanders by up to ±2° a cycle and the body by up to ±1 cm
  // across the line, deterministically. It starts from the referee's kick-off pose (facing the
  // opponent goal, its back 0.15 m from the goal line).
  auto slip = [](int k, Pose2D& p) {
    p.theta = csf::model::normalize_angle(p.theta + 0.035 * std::sin(0.9 * k));
    p.x += 0.01 * std::sin(1.3 * k + 0.5);
  };
  const Outcome r =
      run("GoalieIntercept", {-4.125, 0.0, 0.0}, world,
          kCyclesPerShot * static_cast<int>(shots.size()), {}, {.max_speed = 1.5}, slip);
  EXPECT_LT(r.widest_off_line, 0.05);
  EXPECT_LT(r.widest_heading_error, 0.3);  // the steering tilt and the slip
  EXPECT_LE(r.widest_y, goal().y_limit + 0.02);
  EXPECT_TRUE(r.limits_kept);
  RecordProperty("widest_off_line_m", std::to_string(r.widest_off_line));
  RecordProperty("widest_heading_error_deg",
                 std::to_string(r.widest_heading_error * 180 / std::numbers::pi));
}

TEST(GoalieTurnToCorner, EndsAtTheNearPostTurnedTowardsTheBallsCorner) {
  for (const double side : {1.0, -1.0}) {
    const Vector2d ball(-4.0, side * 1.7);
    const Outcome r = run("GoalieTurnToCorner", on_line(-side * 0.3), still(Ball{ball}), 60);
    EXPECT_NEAR(r.pose.y, side * goal().y_limit, 0.03);
    EXPECT_LT(std::abs(r.pose.x - goal().line_x), 0.02);
    const Vector2d to_ball = ball - r.pose.position();
    const double bearing = std::atan2(to_ball.y(), to_ball.x());
    const double looking = sensor_direction(r.pose.theta);
    EXPECT_NEAR(looking, bearing, 0.08);  // the ball in the middle of the camera's view
    RecordProperty(side > 0 ? "left_view_error_deg" : "right_view_error_deg",
                   std::to_string((looking - bearing) * 180 / std::numbers::pi));
    RecordProperty(side > 0 ? "left_post_error_m" : "right_post_error_m",
                   std::to_string(std::abs(r.pose.y - side * goal().y_limit)));
    EXPECT_GT(side * looking, 1.0);  // turned towards the ball's corner, not the other way
    EXPECT_TRUE(r.limits_kept);
  }
}

TEST(GoalieTurnToCorner, WithATeammateBesideItItDoesNotTurn) {
  // A field player in the goal area beside the near post, as close as the keeper's room for
  // it allows: turned to the corner, the keeper's corners would swing into the room the
  // teammate needs to turn and leave the area. It keeps the line heading instead.
  const Vector2d ball(-4.0, 1.7);
  const Pose2D mate{goal().line_x + 0.3, goal().y_limit + 0.1, 0.0};
  auto world = [&](int, const Pose2D& keeper) {
    WorldModel w = keeper_world(keeper, Ball{ball});
    w.teammates = csf::skills::test::world_of(keeper, kKeeperNumber, {{mate, 3}}).teammates;
    return w;
  };
  const Outcome r = run("GoalieTurnToCorner", on_line(-0.3), world, 60);
  EXPECT_LT(std::abs(csf::model::normalize_angle(r.pose.theta + kHalfPi)), 0.05);
  EXPECT_LT(r.pose.y, mate.y);  // and it stays on its side of the teammate
  EXPECT_TRUE(r.limits_kept);
}

TEST(GoalieTurnToCorner, TurnsBackToTheLineBeforeCrossingToTheOtherPost) {
  auto world = [](int k, const Pose2D& keeper) {
    return keeper_world(keeper, Ball{{-4.0, k < 40 ? 1.7 : -1.7}});
  };
  const Outcome r = run("GoalieTurnToCorner", on_line(0.0), world, 110);
  for (int k = 40; k < r.cycles; ++k) {
    const Pose2D& p = r.trace[static_cast<std::size_t>(k)];
    if (std::abs(p.y) < goal().y_limit - 0.1) {  // on the way between the posts
      EXPECT_LT(std::abs(csf::model::normalize_angle(p.theta + kHalfPi)), 0.5) << k;
    }
  }
  EXPECT_NEAR(r.pose.y, -goal().y_limit, 0.03);
  EXPECT_LT(sensor_direction(r.pose.theta), -1.0);
}

TEST(GoalieSearchBall, AlternatesStepsTowardsTheCentreWithSweeps) {
  const Outcome r = run("GoalieSearchBall", on_line(0.45), still(std::nullopt), 260);
  // Where it stood while its sensors looked far to the left or right of the field axis.
  const std::vector<double> stands = {0.35, 0.25, 0.15, 0.05, 0.0};
  std::vector<bool> swept_left(stands.size(), false), swept_right(stands.size(), false);
  double widest_left = 0.0, widest_right = 0.0, last_abs_y = 0.45;
  for (const Pose2D& p : r.trace) {
    const double looking = sensor_direction(p.theta);
    widest_left = std::max(widest_left, looking);
    widest_right = std::min(widest_right, looking);
    EXPECT_LT(std::abs(p.y), last_abs_y + 0.01);  // never away from the centre
    last_abs_y = std::min(last_abs_y, std::abs(p.y));
    if (std::abs(looking) < 0.9) continue;
    const auto near = std::find_if(stands.begin(), stands.end(),
                                   [&](double s) { return std::abs(p.y - s) < 0.03; });
    ASSERT_NE(near, stands.end()) << "swept at y = " << p.y;  // only while standing at a step
    const auto i = static_cast<std::size_t>(near - stands.begin());
    (looking > 0 ? swept_left : swept_right)[i] = true;
  }
  for (std::size_t i = 0; i < stands.size(); ++i) {
    EXPECT_TRUE(swept_left[i] && swept_right[i]) << "at y = " << stands[i];
  }
  EXPECT_NEAR(widest_left, std::numbers::pi / 3, 0.05);
  EXPECT_NEAR(widest_right, -std::numbers::pi / 3, 0.05);
  // Turning back to the line it drives once within 20° of it: a little drift, steered out.
  EXPECT_LT(r.widest_off_line, 0.025);
  RecordProperty("sweep_deg", std::to_string(widest_left * 180 / std::numbers::pi) + " " +
                                  std::to_string(widest_right * 180 / std::numbers::pi));
  RecordProperty("widest_off_line_m", std::to_string(r.widest_off_line));
  EXPECT_TRUE(r.limits_kept);
}

const std::vector<std::string>& tactics() {
  static const std::vector<std::string> all = {"GoalieSearchBall",
                                               "GoalieBlock",
                                               "GoalieIntercept",
                                               "GoalieTurnToCorner",
                                               "GoalieInterceptOpponentHeading",
                                               "GoalieOpponentBallHeading"};
  return all;
}

TEST(GoalieSkills, WithoutABallTheySearchOrHoldAndNeverThrow) {
  for (const std::string& skill : tactics()) {
    Outcome r;
    ASSERT_NO_THROW(r = run(skill, on_line(0.4), still(std::nullopt, {{-2.0, 0.0, 3.0}}), 30, {},
                            {.max_speed = 1.5}))
        << skill;
    if (skill == "GoalieSearchBall") {
      EXPECT_LT(r.pose.y, 0.4 - 0.05);  // under way to the centre
    } else {
      EXPECT_NEAR(r.pose.y, 0.4, 1e-9) << skill;
      EXPECT_NEAR(r.pose.theta, -kHalfPi, 1e-9) << skill;
    }
  }
}

TEST(GoalieSkills, StopWhileNotLocalisedAndOnNonsenseEstimates) {
  for (const std::string& skill : tactics()) {
    auto lost = [](int, const Pose2D& keeper) {
      WorldModel w = keeper_world(keeper, Ball{{-2.0, 1.0}, {-2.0, 0.0}});
      w.localized = false;
      return w;
    };
    EXPECT_NEAR(run(skill, on_line(0.4), lost, 10).pose.y, 0.4, 1e-9) << skill;
    auto nonsense = [](int, const Pose2D& keeper) {
      WorldModel w = keeper_world(keeper, Ball{{NAN, 1.0}, {INFINITY, 0.0}}, {{NAN, 0.0, NAN}});
      return w;
    };
    Outcome r;
    ASSERT_NO_THROW(r = run(skill, on_line(0.4), nonsense, 10)) << skill;
    EXPECT_TRUE(std::isfinite(r.pose.x) && std::isfinite(r.pose.y)) << skill;
  }
}

TEST(GoalieSkills, RefuseParametersOutOfRange) {
  const auto& registry = plugin().registry();
  using csf::testing::ComponentHarness;
  for (const std::string& skill : tactics()) {
    EXPECT_THROW(ComponentHarness(registry, skill, {{"max_speed", 9.0}}), csf::Error) << skill;
    EXPECT_THROW(ComponentHarness(registry, skill, {{"line_distance", 0.1}}), csf::Error);
    EXPECT_THROW(ComponentHarness(registry, skill, {{"field", "1998"}}), csf::Error);
  }
  EXPECT_THROW(ComponentHarness(registry, "GoalieSearchBall", {{"sweep", 2.0}}), csf::Error);
  EXPECT_THROW(ComponentHarness(registry, "GoalieSearchBall", {{"step_to_centre", 0.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(registry, "GoalieIntercept", {{"blend_full", 0.2}}), csf::Error);
  EXPECT_THROW(ComponentHarness(registry, "GoalieTurnToCorner", {{"max_turn", 2.0}}), csf::Error);
  EXPECT_THROW(ComponentHarness(registry, "GoalieOpponentBallHeading", {{"enabled", 1.0}}),
               csf::Error);
}

TEST(GoalieSkills, DeclareTheParametersTheGoalkeeperNetworkSets) {
  // networks/goalkeeper.ebn: GoalieSearchBall { step_to_centre = 0.1 m; sweep = 60 deg; },
  // GoalieIntercept { max_speed = 1.5 m/s; }; the values arrive in SI units.
  const auto& search = plugin().spec("GoalieSearchBall");
  ASSERT_NE(search.find_parameter("step_to_centre"), nullptr);
  EXPECT_EQ(search.find_parameter("step_to_centre")->unit, "m");
  EXPECT_EQ(search.find_parameter("sweep")->unit, "rad");
  EXPECT_EQ(plugin().spec("GoalieIntercept").find_parameter("max_speed")->unit, "m/s");
  csf::testing::ComponentHarness(plugin().registry(), "GoalieSearchBall",
                                 {{"step_to_centre", 0.1}, {"sweep", std::numbers::pi / 3}});
  csf::testing::ComponentHarness(plugin().registry(), "GoalieIntercept", {{"max_speed", 1.5}});
  for (const std::string& skill : tactics()) {
    EXPECT_EQ(plugin().spec(skill).kind(), csf::ComponentKind::skill);
  }
  for (const char* skill : {"GoalieInterceptOpponentHeading", "GoalieOpponentBallHeading"}) {
    const auto* enabled = plugin().spec(skill).find_parameter("enabled");
    ASSERT_NE(enabled, nullptr) << skill;
    EXPECT_EQ(std::get<bool>(enabled->default_value), true);
  }
}

}  // namespace
