// The rushers keep the 10-second rule: a rusher going for a ball it cannot reach in the CS
// Freiburg goal (it drives into the goal mouth, in the penalty area, and stays there) leaves
// the area before 10 s are up, keeps out for a while and then goes back. Without the rule (a
// limit of 10⁶ s) it stays in the area for the whole run, so the scenario does keep it there.
// With camera perception they know the ball only from their cameras, shared in the team: a
// ball in view is chased, one behind them is searched for, a lost one remembered for a while.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <csf/error.hpp>
#include <csf/match/rushers.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

namespace {

using csf::match::RusherConfig;
using csf::match::RusherPerception;
using csf::match::Rushers;

csf::sim::RobotConfig rusher(const csf::model::Pose2D& pose, double speed = 1.5) {
  csf::sim::RobotConfig rc;
  rc.name = "rusher";
  rc.team = csf::sim::Team::opponent;
  rc.drive = csf::sim::Drive::omnidirectional;
  rc.limits.max_speed = speed;
  rc.pose = pose;
  return rc;
}

// A world of rushers at `poses` and the ball at `ball`, their cameras exact (no noise, no
// misses), and the camera rushers' controller.
struct CameraTeam {
  CameraTeam(const std::vector<csf::model::Pose2D>& poses, const Eigen::Vector2d& ball,
             RusherConfig config = {})
      : world(make_world(poses, ball)),
        cameras(world, csf::sim::SensorConfig::noise_free(), 7),
        rushers(indices(poses.size()), config, &cameras) {}

  // One control cycle: the rushers' commands, then the physics.
  std::vector<csf::model::MotionCommand> cycle() {
    const auto commands = rushers.commands(world);
    for (std::size_t k = 0; k < commands.size(); ++k) {
      world.set_command(static_cast<int>(k), commands[k]);
    }
    world.step_cycle();
    return commands;
  }

  Eigen::Vector2d position(int robot) const { return world.robot(robot).pose.position(); }

  static csf::sim::World make_world(const std::vector<csf::model::Pose2D>& poses,
                                    const Eigen::Vector2d& ball) {
    csf::sim::WorldConfig wc;
    wc.ball_position = ball;
    for (const auto& p : poses) wc.robots.push_back(rusher(p));
    return csf::sim::World(wc);
  }
  static std::vector<int> indices(std::size_t n) {
    std::vector<int> out;
    for (std::size_t k = 0; k < n; ++k) out.push_back(static_cast<int>(k));
    return out;
  }

  csf::sim::World world;
  csf::sim::SensorSuite cameras;
  Rushers rushers;
};

struct Chase {
  double longest_in_area_s = 0.0;  // uninterrupted, any part of the body's circle in the area
  int entries = 0;                 // times the rusher came into the area
};

Chase chase_ball_in_goal(const RusherConfig& config, double seconds) {
  csf::sim::WorldConfig wc;  // the 2001 field: goal line at x = −4.5, goal 2 m wide
  const csf::sim::RobotConfig rc = rusher({-2.0, 1.0, std::numbers::pi}, config.speed);
  wc.robots.push_back(rc);
  csf::sim::World world(wc);
  world.place_ball(-4.75, 0.3);  // in the goal, behind the line
  const csf::sim::Rect area = wc.field.penalty_area(csf::sim::End::own);
  const double body = 0.5 * std::hypot(rc.length, rc.width);
  Rushers rushers({0}, config);
  Chase out;
  double in_since = -1.0;
  const int cycles = static_cast<int>(seconds / 0.1);
  for (int cycle = 0; cycle < cycles; ++cycle) {
    world.set_command(0, rushers.commands(world).front());
    world.step_cycle();
    const bool in = area.contains(world.robot(0).pose.position(), body);
    if (in && in_since < 0.0) {
      in_since = world.time();
      ++out.entries;
    }
    if (!in) in_since = -1.0;
    if (in) out.longest_in_area_s = std::max(out.longest_in_area_s, world.time() - in_since);
  }
  return out;
}

TEST(Rushers, KeepTheTenSecondRule) {
  RusherConfig config;  // leave after 7 s, keep out 3 s
  config.perception = csf::match::RusherPerception::omniscient;
  const Chase c = chase_ball_in_goal(config, 40.0);
  RecordProperty("longest_in_area_s", std::to_string(c.longest_in_area_s));
  EXPECT_GT(c.longest_in_area_s, 6.5);  // it stayed for the ball until close to the limit
  EXPECT_LT(c.longest_in_area_s, 9.0);  // and left in time
  EXPECT_GE(c.entries, 3);              // and came back after each rest
}

TEST(Rushers, WithoutTheRuleOneStaysInTheAreaForGood) {
  RusherConfig config;
  config.area_limit_s = 1e6;
  config.perception = csf::match::RusherPerception::omniscient;
  const Chase c = chase_ball_in_goal(config, 40.0);
  EXPECT_GT(c.longest_in_area_s, 30.0);
  EXPECT_EQ(c.entries, 1);
}

TEST(CameraRushers, ChaseABallTheySee) {
  CameraTeam t({{0.0, 0.0, std::numbers::pi}}, {-2.0, 0.3});  // 2 m ahead, in view
  t.cycle();
  ASSERT_TRUE(t.rushers.known_ball());
  EXPECT_NEAR((*t.rushers.known_ball() - Eigen::Vector2d(-2.0, 0.3)).norm(), 0.0, 1e-6);
  double closest = 1e9;
  for (int k = 0; k < 30; ++k) {
    t.cycle();
    const csf::sim::BallState b = t.world.ball();
    closest = std::min(closest, (t.position(0) - Eigen::Vector2d(b.x, b.y)).norm());
  }
  EXPECT_LT(closest, 0.45);           // it got to the ball
  EXPECT_LT(t.world.ball().x, -2.5);  // and drove or kicked it towards the goal it attacks
}

TEST(CameraRushers, SearchForABallBehindThemByTurningOnTheSpot) {
  const RusherConfig config;
  CameraTeam t({{0.0, 0.0, std::numbers::pi}}, {2.0, 0.0});  // behind: out of the camera's view
  const auto first = t.cycle();
  EXPECT_FALSE(t.rushers.known_ball());
  EXPECT_DOUBLE_EQ(first[0].omega, config.search_omega);
  EXPECT_DOUBLE_EQ(first[0].v, 0.0);
  EXPECT_DOUBLE_EQ(first[0].vy, 0.0);
  // A half turn at 2 rad/s brings the ball into the ±45° view within about a second.
  int cycles = 1;
  while (!t.rushers.known_ball() && cycles < 30) {
    t.cycle();
    ++cycles;
  }
  ASSERT_TRUE(t.rushers.known_ball()) << "still searching after 3 s";
  EXPECT_LT(t.position(0).norm(), 0.1);  // it searched on the spot
  EXPECT_NEAR((*t.rushers.known_ball() - Eigen::Vector2d(2.0, 0.0)).norm(), 0.0, 1e-6);
  for (int k = 0; k < 25; ++k) t.cycle();
  EXPECT_GT(t.position(0).x(), 1.0);  // and then went for it
}

TEST(CameraRushers, OneThatSeesTheBallTellsTheOthers) {
  // Rusher 1 faces the ball; rusher 2 stands with its back to it.
  CameraTeam t({{0.0, 1.0, 0.0}, {0.0, -1.0, std::numbers::pi}}, {2.0, 0.0});
  const auto commands = t.cycle();
  ASSERT_TRUE(t.rushers.known_ball());
  // Rusher 2 runs for the ball at once (towards +x in the world; it faces −x, so v < 0).
  EXPECT_LT(commands[1].v, -0.5);
}

TEST(CameraRushers, RememberALostBallForAWhileThenSearch) {
  RusherConfig config;
  config.ball_memory_s = 1.0;
  CameraTeam t({{0.0, 0.0, std::numbers::pi}}, {-3.0, 0.0}, config);
  t.cycle();
  ASSERT_TRUE(t.rushers.known_ball());
  t.world.place_ball(4.0, 2.0);  // far behind it, out of view
  double forgotten_after = -1.0;
  const double lost_at = t.world.time();
  for (int k = 0; k < 30 && forgotten_after < 0.0; ++k) {
    t.cycle();
    if (t.rushers.known_ball()) {
      EXPECT_NEAR((*t.rushers.known_ball() - Eigen::Vector2d(-3.0, 0.0)).norm(), 0.0, 1e-6);
    } else {
      forgotten_after = t.world.time() - lost_at;
    }
  }
  EXPECT_NEAR(forgotten_after, 1.0, 0.15);
}

TEST(CameraRushers, AfterAWholeTurnWithoutTheBallTheyDriveToTheCentre) {
  const RusherConfig config;
  // The ball 7 m away, beyond the camera's 5 m: never seen.
  CameraTeam t({{-3.0, 1.5, 0.0}}, {3.5, -1.5});
  const Eigen::Vector2d start = t.position(0);
  const double turn_s = 2.0 * std::numbers::pi / config.search_omega;
  while (t.world.time() < turn_s - 0.2) t.cycle();
  EXPECT_FALSE(t.rushers.known_ball());
  EXPECT_LT((t.position(0) - start).norm(), 0.05);  // turning on the spot
  while (t.world.time() < turn_s + 2.0) t.cycle();
  // On the way to the centre spot, still turning (at 2 rad/s the drive's acceleration limit
  // allows about 0.75 m/s).
  EXPECT_LT(t.position(0).norm(), start.norm() - 0.8);
}

TEST(OmniscientRushers, KnowTheBallWhereverItIs) {
  csf::sim::WorldConfig wc;
  wc.robots.push_back(rusher({0.0, 0.0, std::numbers::pi}));
  wc.ball_position = {2.0, 0.0};  // behind it
  csf::sim::World world(wc);
  RusherConfig config;
  config.perception = RusherPerception::omniscient;
  Rushers rushers({0}, config);
  rushers.commands(world);
  ASSERT_TRUE(rushers.known_ball());
  EXPECT_NEAR((*rushers.known_ball() - Eigen::Vector2d(2.0, 0.0)).norm(), 0.0, 1e-9);
}

// A rusher running through the ball towards the goal at −x, with a CS Freiburg robot standing
// still on its line between it and the ball. Returns how far that robot was moved in
// `seconds`, and the closest the two centres came.
struct Encounter {
  double pushed_m = 0.0;
  double closest_m = 1e9;
};

Encounter run_into_a_standing_robot(const RusherConfig& config, double seconds) {
  csf::sim::WorldConfig wc;
  wc.robots.push_back(rusher({0.0, 0.0, std::numbers::pi}, config.speed));
  csf::sim::RobotConfig standing;  // CS Freiburg's: differential drive, commanded to stand
  standing.pose = {-1.2, 0.0, 0.0};
  wc.robots.push_back(standing);
  wc.ball_position = {-2.5, 0.0};
  csf::sim::World world(wc);
  Rushers rushers({0}, config);
  Encounter out;
  for (int cycle = 0; cycle < static_cast<int>(seconds / 0.1); ++cycle) {
    world.set_command(0, rushers.commands(world).front());
    world.step_cycle();
    const Eigen::Vector2d a = world.robot(0).pose.position(), b = world.robot(1).pose.position();
    out.closest_m = std::min(out.closest_m, (a - b).norm());
  }
  out.pushed_m = (world.robot(1).pose.position() - Eigen::Vector2d(-1.2, 0.0)).norm();
  return out;
}

TEST(Rushers, StopShortOfAnOpposingRobotInsteadOfPushingIt) {
  RusherConfig config;  // keep_clear 0.05 m
  config.perception = RusherPerception::omniscient;
  const Encounter e = run_into_a_standing_robot(config, 6.0);
  RecordProperty("closest_m", std::to_string(e.closest_m));
  const double circles = 2 * 0.5 * std::hypot(0.45, 0.42);  // both robots' circumcircles
  EXPECT_LT(e.pushed_m, 0.01);
  EXPECT_GT(e.closest_m, circles + 0.05 - 0.01);  // it arrived at the stand-off, not beyond
  EXPECT_LT(e.closest_m, circles + 0.05 + 0.05);  // and did go there
}

TEST(Rushers, ThatChargeDriveThroughAnOpposingRobot) {
  RusherConfig config;
  config.perception = RusherPerception::omniscient;
  config.charge = true;
  const Encounter e = run_into_a_standing_robot(config, 6.0);
  RecordProperty("pushed_m", std::to_string(e.pushed_m));
  EXPECT_GT(e.pushed_m, 0.3);
  EXPECT_LT(e.closest_m, 0.5);  // bodies in contact: 0.45 m nose to nose
}

TEST(Rushers, RefuseANegativeKeepClear) {
  RusherConfig config;
  config.perception = RusherPerception::omniscient;
  config.keep_clear = -0.1;
  try {
    Rushers r({0}, config);
    FAIL() << "built with a negative keep_clear";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
    EXPECT_NE(std::string(e.what()).find("keep_clear"), std::string::npos) << e.what();
  }
}

TEST(Rushers, RefuseCameraPerceptionWithoutCamerasAndABadSearch) {
  const RusherConfig camera;  // the default
  try {
    Rushers r({0}, camera);
    FAIL() << "built without cameras";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
    EXPECT_NE(std::string(e.what()).find("camera"), std::string::npos) << e.what();
  }
  csf::sim::WorldConfig wc;
  wc.robots.push_back(rusher({0.0, 0.0, 0.0}));
  wc.ball_position = {2.0, 0.0};
  csf::sim::World world(wc);
  csf::sim::SensorSuite cameras(world, csf::sim::SensorConfig::noise_free(), 1);
  RusherConfig still = camera;
  still.search_omega = 0.0;
  EXPECT_THROW(Rushers({0}, still, &cameras), csf::Error);
}

}  // namespace
