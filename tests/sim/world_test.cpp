// The simulated world's physics against the figures it promises: the ball motion model of the
// paper (eq. 10), wall rebounds, kick distances, solid walls and robots, drive limits, flippers,
// and bit-identical runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <csf/sim/drive.hpp>
#include <csf/sim/world.hpp>

#include "sim/sim_test_support.hpp"

namespace {

using csf::model::Flippers;
using csf::model::Kick;
using csf::model::MotionCommand;
using csf::sim::World;
using csf::sim::WorldConfig;
using sim_test::open_world;
using sim_test::robot_at;

constexpr double kPi = std::numbers::pi;

// --- Ball: eq. 10 ----------------------------------------------------------------------------

struct Roll {
  double a_b, v0, heading;
};

class BallDeceleration : public ::testing::TestWithParam<Roll> {};

TEST_P(BallDeceleration, RollsOnAStraightLineAsEquation10) {
  const Roll roll = GetParam();
  WorldConfig config = open_world();
  config.ball.deceleration = roll.a_b;
  World world(config);
  const double x0 = -15.0, y0 = -5.0, c = std::cos(roll.heading), s = std::sin(roll.heading);
  world.place_ball(x0, y0, roll.v0 * c, roll.v0 * s);
  const double stop_time = roll.v0 / roll.a_b;
  double max_error = 0.0, first_stop = -1.0;
  while (world.time() < stop_time + 1.0) {
    world.step_once();
    const double t = world.time(), tp = std::min(t, stop_time);
    const double rolled = roll.v0 * tp - roll.a_b * tp * tp / 2;  // eq. 10
    const auto b = world.ball();
    max_error = std::max(max_error, std::hypot(b.x - (x0 + c * rolled), b.y - (y0 + s * rolled)));
    EXPECT_NEAR(std::hypot(b.vx, b.vy), roll.v0 - roll.a_b * tp, 1e-3) << "t = " << t;
    if (first_stop < 0 && b.vx == 0.0 && b.vy == 0.0) first_stop = t;
  }
  RecordProperty("max_position_error_m", std::to_string(max_error));
  EXPECT_LT(max_error, 0.005);  // 5 mm over up to 20 m of rolling
  EXPECT_NEAR(first_stop, stop_time, world.config().physics_step_s);
}

INSTANTIATE_TEST_SUITE_P(Rolls, BallDeceleration,
                         ::testing::Values(Roll{0.4, 3.0, 0.0}, Roll{0.4, 2.0, 0.6},
                                           Roll{0.2, 1.5, -0.3}, Roll{0.8, 4.0, 0.0}));

// --- Walls ------------------------------------------------------------------------------------

// Rolls the ball at `speed` towards the +y side wall at `angle` from the wall normal; returns
// the velocity just before and just after the rebound.
std::pair<Eigen::Vector2d, Eigen::Vector2d> rebound(double restitution, double friction,
                                                    double speed, double angle) {
  WorldConfig config;  // the 2001 field: side wall at y = 2.5
  config.walls = {restitution, friction};
  World world(config);
  world.place_ball(0.0, 1.5, speed * std::sin(angle), speed * std::cos(angle));
  Eigen::Vector2d before = Eigen::Vector2d::Zero();
  for (int i = 0; i < 200; ++i) {
    const auto b = world.ball();
    world.step_once();
    const auto a = world.ball();
    if (b.vy > 0 && a.vy <= 0) {
      before = {b.vx, b.vy};
      world.step_once();  // one clean step away from the wall
      const auto c = world.ball();
      return {before, {c.vx, c.vy}};
    }
  }
  ADD_FAILURE() << "the ball never reached the wall";
  return {before, before};
}

TEST(Walls, RebounPerpendicularlyKeepsTheConfiguredShareOfSpeed) {
  for (double e : {0.3, 0.6, 0.9}) {
    const auto [before, after] = rebound(e, 0.3, 2.0, 0.0);
    const double share = after.norm() / before.norm();
    RecordProperty("share_at_e_" + std::to_string(e), std::to_string(share));
    EXPECT_NEAR(share, e, 0.01) << "restitution " << e;
    EXPECT_LT(after.y(), 0.0);
  }
}

TEST(Walls, FrictionTakesTangentialSpeedNotLikeABilliardBall) {
  const auto [b0, a0] = rebound(0.6, 0.0, 2.0, kPi / 4);
  EXPECT_NEAR(a0.x() / b0.x(), 1.0, 0.01);   // frictionless: tangential speed kept
  EXPECT_NEAR(-a0.y() / b0.y(), 0.6, 0.01);  // normal speed: the restitution share
  const auto [b1, a1] = rebound(0.6, 0.3, 2.0, kPi / 4);
  EXPECT_LT(a1.x() / b1.x(), 0.8);  // friction takes tangential speed
  EXPECT_NEAR(-a1.y() / b1.y(), 0.6, 0.01);
}

TEST(Walls, TheBallEntersAGoalAndStaysBehindItsBackWall) {
  World world(WorldConfig{});
  world.place_ball(3.0, 0.3, 3.0, 0.0);
  bool entered = false;
  for (int i = 0; i < 800; ++i) {
    world.step_once();
    const auto b = world.ball();
    entered = entered || b.x > 4.5 + 0.11;
    ASSERT_LE(b.x, 5.0 - 0.11 + 0.01) << "through the back wall at t = " << world.time();
  }
  EXPECT_TRUE(entered);
}

TEST(Walls, ContinuousCollisionStopsTunnellingOfVeryFastBalls) {
  // 20 m/s with 50 ms steps: a metre per step, five times the wall's thickness.
  for (bool continuous : {false, true}) {
    WorldConfig config;
    config.physics_step_s = 0.05;
    config.continuous_collision = continuous;
    World world(config);
    world.place_ball(0.0, 1.9, 0.0, 20.0);
    world.step(0.5);
    EXPECT_EQ(std::abs(world.ball().y) <= 2.5, continuous) << "continuous " << continuous;
  }
}

// --- Kicker -----------------------------------------------------------------------------------

double kicked_distance(Kick kick) {
  World world(open_world());
  world.add_robot(robot_at("kicker", -18.0, 0.0, 0.0));
  const Eigen::Vector2d spot = sim_test::mouth_spot(world, 0);
  world.place_ball(spot.x(), spot.y());
  world.set_command(0, {.kick = kick});
  world.step_cycle();
  world.set_command(0, {});
  world.step(20.0);
  const auto b = world.ball();
  EXPECT_EQ(b.vx, 0.0);
  EXPECT_NEAR(b.y, 0.0, 1e-3);  // straight ahead
  return b.x - spot.x();
}

TEST(Kicker, NormalAndStrongKicksRollTheDistanceTheirSpeedImplies) {
  const csf::sim::RobotConfig rc;
  const double a_b = csf::sim::BallConfig{}.deceleration;
  const double normal = kicked_distance(Kick::normal), strong = kicked_distance(Kick::strong);
  RecordProperty("normal_m", std::to_string(normal));
  RecordProperty("strong_m", std::to_string(strong));
  const double vn = rc.kicker.normal_speed, vs = rc.kicker.strong_speed;
  EXPECT_NEAR(normal, vn * vn / (2 * a_b), 0.02 * vn * vn / (2 * a_b));  // 5 m
  EXPECT_NEAR(strong, vs * vs / (2 * a_b), 0.02 * vs * vs / (2 * a_b));  // 20 m
  EXPECT_GT(strong, 9.0);  // "shoots the ball well over the whole field" (paper II-A)
}

TEST(Kicker, KicksOnlyABallInTheMouthAndNeedsToReload) {
  World world(open_world());
  world.add_robot(robot_at("kicker", 0.0, 0.0, 0.0));
  world.place_ball(0.0, 1.0);  // beside the robot, not in front
  world.set_command(0, {.kick = Kick::strong});
  world.step_cycle();
  EXPECT_EQ(world.ball().vx, 0.0);
  EXPECT_GT(world.robot(0).time_to_kick_s, 0.0);  // the plate fired into the air
  const Eigen::Vector2d spot = sim_test::mouth_spot(world, 0);
  world.place_ball(spot.x(), spot.y());
  world.set_command(0, {.kick = Kick::strong});  // within the reload time: dropped
  world.step_cycle();
  EXPECT_EQ(world.ball().vx, 0.0);
  world.step(1.0);
  world.set_command(0, {.kick = Kick::strong});
  world.step_cycle();
  EXPECT_GT(world.ball().vx, 3.5);
}

// --- Solid walls and robots ------------------------------------------------------------------

TEST(Solid, RobotsDrivingIntoWallsAtFullSpeedStayInside) {
  struct Case {
    csf::model::Pose2D start;
    double limit_x, limit_y;  // the footprint must stay within |x| ≤ limit_x, |y| ≤ limit_y
  };
  const std::vector<Case> cases = {
      {{0.0, 1.5, kPi / 2}, 4.5, 2.5},  // side wall
      {{3.5, 1.8, 0.0}, 4.5, 2.5},      // end wall beside the goal
      {{3.5, 0.0, 0.0}, 5.0, 1.0},      // into the goal, against its back wall
      {{3.5, 1.5, kPi / 4}, 4.5, 2.5},  // into a corner
      {{-3.0, -1.0, -2.5}, 4.5, 2.5},   // the other end, at an angle
  };
  for (const Case& c : cases) {
    World world(WorldConfig{});
    world.place_ball(-4.0, 2.0);
    world.add_robot(robot_at("driver", c.start.x, c.start.y, c.start.theta));
    world.set_command(0, {.v = 1.0});
    bool entered_goal = false;
    for (int i = 0; i < 500; ++i) {  // 5 s at full speed
      world.step_once();
      const auto corners = sim_test::footprint(world.robot(0).pose, 0.45, 0.42);
      for (const auto& p : corners) {
        entered_goal = entered_goal || p.x() > 4.5;
        ASSERT_LE(std::abs(p.x()), c.limit_x + 0.01) << "t = " << world.time();
        const double limit_y = p.x() > 4.5 ? c.limit_y : 2.5;  // inside the goal: its side walls
        ASSERT_LE(std::abs(p.y()), limit_y + 0.01) << "t = " << world.time();
      }
    }
    EXPECT_EQ(entered_goal, c.limit_x > 4.5);
  }
}

TEST(Solid, RobotsPushingEachOtherNeverInterpenetrate) {
  World world(WorldConfig{});
  world.place_ball(0.0, 2.0);
  world.add_robot(robot_at("a", -1.0, 0.0, 0.0));  // head-on pair
  world.add_robot(robot_at("b", 1.0, 0.05, kPi));
  world.add_robot(robot_at("c", -0.25, -1.5, kPi / 2));  // T-bone into a's side
  csf::sim::RobotConfig omni = robot_at("d", 2.5, -1.5, 0.0);
  omni.drive = csf::sim::Drive::omnidirectional;
  omni.limits.max_speed = 1.5;  // a faster rival
  world.add_robot(omni);
  world.set_command(0, {.v = 1.0});
  world.set_command(1, {.v = 1.0});
  world.set_command(2, {.v = 1.0});
  world.set_command(3, {.v = -1.0, .vy = 1.0});  // sideways into the pile
  double worst = -1.0;
  double closest[4][4] = {};  // deepest approach per pair; > -2 cm: they pushed each other
  for (auto& row : closest) std::fill(std::begin(row), std::end(row), -1e9);
  for (int i = 0; i < 500; ++i) {
    world.step_once();
    for (int a = 0; a < 4; ++a) {
      for (int b = a + 1; b < 4; ++b) {
        const double depth =
            sim_test::penetration(sim_test::footprint(world.robot(a).pose, 0.45, 0.42),
                                  sim_test::footprint(world.robot(b).pose, 0.45, 0.42));
        worst = std::max(worst, depth);
        closest[a][b] = std::max(closest[a][b], depth);
        ASSERT_LT(depth, 0.01) << a << " into " << b << " at t = " << world.time();
      }
    }
  }
  RecordProperty("worst_penetration_m", std::to_string(worst));
  // They did meet: a and b nose to nose, c into a's side, d into the pile.
  EXPECT_GT(closest[0][1], -0.02);
  EXPECT_GT(closest[0][2], -0.02);
  EXPECT_GT(std::max({closest[0][3], closest[1][3], closest[2][3]}), -0.02);
}

// --- Drive limits -----------------------------------------------------------------------------

TEST(Drive, SpeedAndAccelerationStayWithinTheLimits) {
  World world(open_world());
  world.add_robot(robot_at("pioneer", 0.0, 0.0, 0.0));
  csf::sim::RobotConfig omni = robot_at("rival", 0.0, 5.0, 0.0);
  omni.drive = csf::sim::Drive::omnidirectional;
  omni.limits = {1.6, 4.0, 2.5, 8.0};
  world.add_robot(omni);
  world.set_command(0, {.v = 5.0, .omega = 10.0});  // beyond every limit
  world.set_command(1, {.v = 3.0, .vy = 3.0, .omega = -10.0});
  const double dt = world.config().physics_step_s;
  std::vector<csf::model::Velocity2D> last(2);
  for (int i = 0; i < 200; ++i) {
    world.step_once();
    for (int r = 0; r < 2; ++r) {
      const auto& lim = world.robot_config(r).limits;
      const auto v = world.robot(r).velocity;
      const double tol = 1e-4;
      EXPECT_LE(std::hypot(v.vx, v.vy), lim.max_speed + tol);
      EXPECT_LE(std::abs(v.omega), lim.max_omega + tol);
      EXPECT_LE(std::hypot(v.vx - last[r].vx, v.vy - last[r].vy), lim.max_acceleration * dt + tol);
      EXPECT_LE(std::abs(v.omega - last[r].omega), lim.max_angular_acceleration * dt + tol);
      last[r] = v;
    }
    EXPECT_NEAR(world.robot(0).velocity.vy, 0.0, 1e-4);  // a differential drive never slides
    if (world.time() > 0.7) {                            // 1.0 m/s at 1.5 m/s² takes 0.67 s
      EXPECT_NEAR(world.robot(0).velocity.vx, 1.0, 1e-4);
      EXPECT_NEAR(world.robot(0).velocity.omega, 3.0, 1e-4);
    }
  }
  EXPECT_NEAR(std::hypot(last[1].vx, last[1].vy), 1.6, 1e-4);
}

TEST(Drive, ALongSpinKeepsTheHeadingPreciseAndThePlace) {
  World world(open_world());
  world.add_robot(robot_at("spinner", 1.0, 2.0, 0.5));
  world.set_command(0, {.omega = 3.0});
  double expected = 0.5;
  for (int i = 0; i < 3000; ++i) {  // 30 s, about 90 rad
    world.step_once();
    expected += world.robot(0).velocity.omega * world.config().physics_step_s;
  }
  const auto pose = world.robot(0).pose;
  EXPECT_NEAR(csf::model::normalize_angle(pose.theta - expected), 0.0, 1e-3);
  EXPECT_GT(pose.theta, -kPi);
  EXPECT_LE(pose.theta, kPi);
  EXPECT_NEAR(pose.x, 1.0, 1e-3);
  EXPECT_NEAR(pose.y, 2.0, 1e-3);
}

TEST(Drive, StepRampsAndSaturates) {
  const csf::sim::DriveLimits lim;  // 1 m/s, 3 rad/s, 1.5 m/s², 6 rad/s²
  const auto v = csf::sim::drive_step(csf::sim::Drive::differential, lim, {0.9, 0.2, 0.0},
                                      {.v = 2.0, .vy = 1.0, .omega = -1.0}, 0.1);
  EXPECT_DOUBLE_EQ(v.vx, 1.0);
  EXPECT_DOUBLE_EQ(v.vy, 0.0);
  EXPECT_DOUBLE_EQ(v.omega, -0.6);
}

// --- Flippers ---------------------------------------------------------------------------------

TEST(Flippers, HoldTheBallWhileTurningAndLetGoWhenOpened) {
  World world(open_world());
  world.add_robot(robot_at("dribbler", 0.0, 0.0, 0.0));
  const Eigen::Vector2d spot = sim_test::mouth_spot(world, 0);
  world.place_ball(spot.x(), spot.y());
  world.set_command(0, {.flippers = Flippers::closed});
  world.step_cycle();
  ASSERT_EQ(world.ball().held_by, 0);
  ASSERT_TRUE(world.robot(0).holds_ball);
  world.set_command(0, {.v = 0.5, .omega = 3.0, .flippers = Flippers::closed});
  double worst = 0.0, turned = 0.0, theta = 0.0;
  for (int i = 0; i < 400; ++i) {  // 4 s: nearly two turns on a tight circle
    world.step_once();
    const auto b = world.ball();
    ASSERT_EQ(b.held_by, 0) << "lost at t = " << world.time();
    const Eigen::Vector2d mouth = sim_test::mouth_spot(world, 0);
    worst = std::max(worst, std::hypot(b.x - mouth.x(), b.y - mouth.y()));
    turned += std::abs(csf::model::normalize_angle(world.robot(0).pose.theta - theta));
    theta = world.robot(0).pose.theta;
  }
  RecordProperty("worst_offset_mm", std::to_string(worst * 1000));
  EXPECT_LT(worst, 0.02);
  EXPECT_GT(turned, 3.0 * 3.5);  // 3 rad/s after the ramp: more than 10 rad
  world.set_command(0, {.omega = 3.0, .flippers = Flippers::open});
  world.step_cycle();
  EXPECT_EQ(world.ball().held_by, -1);
  EXPECT_FALSE(world.robot(0).holds_ball);
}

TEST(Flippers, OpenFlippersDoNotHoldAndAFastBallBouncesOff) {
  World world(open_world());
  world.add_robot(robot_at("a", 0.0, 0.0, 0.0));
  const Eigen::Vector2d spot = sim_test::mouth_spot(world, 0);
  world.place_ball(spot.x(), spot.y());
  world.step_cycle();
  EXPECT_EQ(world.ball().held_by, -1);
  world.set_command(0, {.flippers = Flippers::closed});
  world.place_ball(3.0, 0.0, -3.0, 0.0);  // faster than capture_max_speed
  world.step(1.0);
  EXPECT_EQ(world.ball().held_by, -1);
  EXPECT_GT(world.ball().vx, 0.0);  // rebounded off the plate
}

// --- Determinism ------------------------------------------------------------------------------

MotionCommand scripted(int robot, int cycle) {
  MotionCommand c;
  if (robot == 0 && cycle < 120) {  // robot 0 catches the ball, dribbles a curve, kicks
    c.v = cycle < 30 ? 0.3 : 0.5;
    c.omega = cycle < 30 ? 0.0 : 1.0;
    c.flippers = Flippers::closed;
    c.kick = cycle == 119 ? Kick::strong : Kick::none;
    return c;
  }
  c.v = std::sin(0.05 * cycle + robot);
  c.vy = 0.5 * std::cos(0.07 * cycle + 2 * robot);
  c.omega = 2.0 * std::cos(0.03 * cycle + 3 * robot);
  c.flippers = ((cycle / 25 + robot) % 2 == 0) ? Flippers::closed : Flippers::open;
  c.kick = cycle % 37 == robot ? (robot % 2 ? Kick::strong : Kick::normal) : Kick::none;
  return c;
}

WorldConfig kick_off() {
  WorldConfig config;
  config.ball_position = {-0.6, -1.5};  // straight ahead of robot 0
  for (int i = 0; i < 8; ++i) {
    const bool own = i < 4;
    csf::sim::RobotConfig rc =
        robot_at(own ? "own" : "opp", (own ? -1.0 : 1.0) * (1.2 + 0.8 * (i % 4)), -1.5 + (i % 4),
                 own ? 0.0 : kPi);
    rc.team = own ? csf::sim::Team::own : csf::sim::Team::opponent;
    if (!own) rc.drive = csf::sim::Drive::omnidirectional;
    config.robots.push_back(rc);
  }
  return config;
}

std::uint64_t bits(double d) {
  return std::bit_cast<std::uint64_t>(d);
}

TEST(Determinism, TwoWorldsWithTheSameConfigurationAreBitIdenticalFor60Seconds) {
  World a(kick_off()), b(kick_off());
  int mismatches = 0, holds = 0;
  for (int cycle = 0; cycle < 600; ++cycle) {
    for (int r = 0; r < 8; ++r) {
      a.set_command(r, scripted(r, cycle));
      b.set_command(r, scripted(r, cycle));
    }
    a.step_cycle();
    b.step_cycle();
    const auto ba = a.ball(), bb = b.ball();
    holds += ba.held_by >= 0;
    // Through all the pushing and pinching nothing leaves the walls.
    ASSERT_TRUE(a.config().field.inside_bounds({ba.x, ba.y})) << "ball at t = " << a.time();
    for (int r = 0; r < 8; ++r) {
      const auto p = a.robot(r).pose;
      ASSERT_TRUE(a.config().field.inside_bounds({p.x, p.y})) << r << " at t = " << a.time();
    }
    mismatches += bits(ba.x) != bits(bb.x) || bits(ba.y) != bits(bb.y) ||
                  bits(ba.vx) != bits(bb.vx) || bits(ba.vy) != bits(bb.vy) ||
                  ba.held_by != bb.held_by;
    for (int r = 0; r < 8; ++r) {
      const auto ra = a.robot(r), rb = b.robot(r);
      mismatches += bits(ra.pose.x) != bits(rb.pose.x) || bits(ra.pose.y) != bits(rb.pose.y) ||
                    bits(ra.pose.theta) != bits(rb.pose.theta) ||
                    bits(ra.velocity.vx) != bits(rb.velocity.vx) ||
                    bits(ra.velocity.omega) != bits(rb.velocity.omega);
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_DOUBLE_EQ(a.time(), 60.0);
  EXPECT_EQ(a.steps(), 6000);
  EXPECT_GT(holds, 50);  // the run exercised holding and kicking, not only driving
  RecordProperty("cycles_with_ball_held", holds);
}

}  // namespace
