// The mirrored field frame of the second team (csf/sim/field_frame.hpp): the rotation by π
// itself, a mirrored robot's sensors (it finds itself where it is in its own frame, its own goal
// at −x with the own goal's colour), and two hosts in one world — each team's command moves its
// robot towards the goal it attacks.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <csf/model/motion.hpp>
#include <csf/model/sensors.hpp>
#include <csf/plugin.hpp>
#include <csf/registry.hpp>
#include <csf/sim/field.hpp>
#include <csf/sim/field_frame.hpp>
#include <csf/sim/sensor_link.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/team_host.hpp>
#include <csf/sim/world.hpp>
#include <csf/transport.hpp>

#include "sim/sensor_test_support.hpp"
#include "sim/sim_test_support.hpp"

namespace frame_test {

// The odometry a player read in each cycle, and the goals it saw.
struct SensedLog {
  std::vector<csf::model::Odometry> odometry;
  std::vector<csf::model::GoalPercept> goals;
};

}  // namespace frame_test

CSF_REPRESENTATION(frame_test::SensedLog, "test.frame.SensedLog");

namespace frame_test {
namespace {

using csf::model::GoalColour;
using csf::model::Pose2D;
using csf::sim::FieldFrame;
using csf::sim::FramedSensorSource;
using csf::sim::SensorSuite;
using csf::sim::SimulatedRobot;
using csf::sim::SuiteSensorSource;
using csf::sim::TeamHost;
using csf::sim::World;
using sensor_test::kNow;
using sensor_test::kPi;
using sim_test::robot_at;
using namespace std::chrono_literals;

// Senses through the host's link and drives straight ahead at `v`.
class SenseAndDrive final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("SenseAndDrive", csf::ComponentKind::other)
        .parameter(csf::ParameterSpec::real("v", 0.0, "m/s", "speed"))
        .requires_<SimulatedRobot>()
        .provides<csf::model::MotionCommand>()
        .provides<SensedLog>();
  }
  void configure(const csf::Parameters& p) override { v_ = p.real("v"); }
  void tick(csf::Context& ctx) override {
    const auto& link = ctx.read<SimulatedRobot>();
    auto& log = ctx.write<SensedLog>();
    log.odometry.push_back(link.sensors->odometry(ctx.now()));
    log.goals.push_back(link.sensors->goals(ctx.now()));
    ctx.write<csf::model::MotionCommand>() = {.v = v_};
  }

 private:
  double v_ = 0.0;
};

// Box2D keeps poses in single precision: 1e-6 is exact enough.
void expect_pose(const Pose2D& got, const Pose2D& want, double tolerance = 1e-6) {
  EXPECT_NEAR(got.x, want.x, tolerance);
  EXPECT_NEAR(got.y, want.y, tolerance);
  EXPECT_NEAR(csf::model::normalize_angle(got.theta - want.theta), 0.0, tolerance);
}

// The bearing from a pose to a point, in the robot frame.
double bearing(const Pose2D& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d local = from.to_local(to);
  return std::atan2(local.y(), local.x());
}

TEST(FieldFrame, MirroredIsTheRotationByPiAboutTheCentreSpotAndItsOwnInverse) {
  const FieldFrame m = FieldFrame::mirrored();
  EXPECT_TRUE(m.is_mirrored());
  expect_pose(m.to_player(Pose2D{2.0, 1.0, kPi / 2}), {-2.0, -1.0, -kPi / 2});
  expect_pose(m.to_player(Pose2D{3.9, 0.0, kPi}), {-3.9, 0.0, 0.0});  // at its own goal
  const Pose2D p{-1.25, 0.75, 2.5};
  expect_pose(m.to_world(m.to_player(p)), p);
  EXPECT_LE(std::abs(m.to_player(Pose2D{0.0, 0.0, 3.0}).theta), kPi);  // normalised
  const Eigen::Vector2d q = m.to_player(Eigen::Vector2d{4.5, -0.5});
  EXPECT_EQ(q, Eigen::Vector2d(-4.5, 0.5));
  EXPECT_EQ(m.to_world(q), Eigen::Vector2d(4.5, -0.5));
  EXPECT_EQ(m.to_player(GoalColour::blue), GoalColour::yellow);
  EXPECT_EQ(m.to_player(GoalColour::yellow), GoalColour::blue);

  const FieldFrame w = FieldFrame::world();
  EXPECT_FALSE(w.is_mirrored());
  EXPECT_EQ(w, FieldFrame{});
  expect_pose(w.to_player(p), p);
  EXPECT_EQ(w.to_player(GoalColour::blue), GoalColour::blue);
}

TEST(FieldFrame, AMirroredRobotFindsItselfInItsOwnFrameWithItsOwnGoalAtMinusX) {
  // A robot of the second team just in front of the goal it defends (the world's +x, blue),
  // facing the field.
  World world(sensor_test::field_2001());
  world.add_robot(robot_at("b-keeper", 3.8, 0.5, kPi));
  SensorSuite suite(world, csf::sim::SensorConfig::noise_free(), 3);
  SuiteSensorSource truth(suite, 0);
  FramedSensorSource framed(truth, FieldFrame::mirrored());

  // Its odometry starts at its pose, in its frame: in front of its own goal at −x, facing +x.
  const Pose2D self = framed.odometry(kNow).pose;
  expect_pose(self, {-3.8, -0.5, 0.0});

  // Facing the world's −x it sees the world's yellow goal, the one it attacks: it calls it by
  // the colour its map gives the goal at its +x (blue), at the bearing that goal has from its
  // own pose in its own frame.
  const csf::sim::Field field = world.config().field;
  ASSERT_EQ(field.goal_colour(csf::sim::End::own), csf::sim::GoalColour::yellow);  // the map's
  const auto attacked = framed.goals(kNow);
  ASSERT_EQ(attacked.goals.size(), 1u);
  EXPECT_EQ(attacked.goals[0].colour, GoalColour::blue);
  EXPECT_NEAR(attacked.goals[0].bearing, bearing(self, field.goal(csf::sim::End::opponent).centre),
              1e-6);

  // Turned round, facing its own goal: the world's blue goal, called by the own goal's colour.
  world.place_robot(0, {3.0, 0.5, 0.0});
  const Pose2D turned = FieldFrame::mirrored().to_player(world.robot(0).pose);
  const auto own = framed.goals(kNow);
  ASSERT_EQ(own.goals.size(), 1u);
  EXPECT_EQ(own.goals[0].colour, GoalColour::yellow);
  EXPECT_NEAR(own.goals[0].bearing, bearing(turned, field.goal(csf::sim::End::own).centre), 1e-6);

  // Robot-frame data passes unchanged: the ball percept and the laser scan are the world's.
  world.place_ball(1.0, 0.5);
  const auto ball = framed.ball(kNow), ball_truth = truth.ball(kNow);
  EXPECT_FALSE(ball.seen);  // behind it now
  EXPECT_EQ(ball.seen, ball_truth.seen);
  EXPECT_EQ(framed.laser(kNow).ranges, truth.laser(kNow).ranges);
}

TEST(FieldFrame, TheWorldFrameChangesNothing) {
  World world(sensor_test::field_2001());
  world.add_robot(robot_at("a", -3.0, 1.0, 0.2));
  SensorSuite suite(world, csf::sim::SensorConfig::noise_free(), 3);
  SuiteSensorSource truth(suite, 0);
  FramedSensorSource framed(truth, FieldFrame::world());
  expect_pose(framed.odometry(kNow).pose, {-3.0, 1.0, 0.2});
  const auto goals = framed.goals(kNow);
  ASSERT_EQ(goals.goals.size(), 1u);
  EXPECT_EQ(goals.goals[0].colour, GoalColour::blue);
}

class TwoTeams : public ::testing::Test {
 protected:
  TwoTeams() {
    registry.add_builtin<SenseAndDrive>();
    csf::sim::WorldConfig config = sensor_test::field_2001();
    config.ball_position = {0.0, -2.0};
    config.robots.push_back(robot_at("own", -2.0, 1.0, 0.0));    // attacks +x
    config.robots.push_back(robot_at("other", 2.0, -1.0, kPi));  // attacks −x
    world.emplace(config);
    suite.emplace(*world, csf::sim::SensorConfig::noise_free(), 11);
    own_host.emplace(*world, *suite, own_bus, registry);
    other_host.emplace(*world, *suite, other_bus, registry, FieldFrame::mirrored());
  }

  static csf::PlayerSetup driver(const char* name, double v) {
    csf::PlayerSetup s;
    s.name = name;
    s.components = {{"SenseAndDrive", {{"v", v, {}}}}};
    return s;
  }

  csf::ComponentRegistry registry;
  std::optional<World> world;
  std::optional<SensorSuite> suite;
  csf::InProcessBus own_bus{1, csf::LinkModel{.latency = 0ms, .jitter = 0ns, .loss = 0.0}};
  csf::InProcessBus other_bus{2, csf::LinkModel{.latency = 0ms, .jitter = 0ns, .loss = 0.0}};
  std::optional<TeamHost> own_host, other_host;
};

TEST_F(TwoTeams, EachTeamsForwardCommandMovesItsRobotTowardsTheGoalItAttacks) {
  auto& own = own_host->add_robot_player(0, {0, 2}, driver("own", 0.5));
  auto& other = other_host->add_robot_player(1, {0, 2}, driver("other", 0.5));
  EXPECT_FALSE(own_host->frame().is_mirrored());
  EXPECT_TRUE(other_host->frame().is_mirrored());
  constexpr int kCycles = 20;
  for (int k = 0; k < kCycles; ++k) {
    // Both teams sense the same world and command their robots, then the world steps once.
    const auto a = own_host->run_cycle();
    const auto b = other_host->run_cycle();
    ASSERT_TRUE(a.ok()) << ::testing::PrintToString(a.failures());
    ASSERT_TRUE(b.ok()) << ::testing::PrintToString(b.failures());
    EXPECT_EQ(a.time, b.time);
    world->step_cycle();
  }
  EXPECT_NEAR(world->time(), kCycles * 0.1, 1e-9);  // one physics step per cycle, not two
  EXPECT_EQ(own_host->cycles(), static_cast<std::uint64_t>(kCycles));
  EXPECT_EQ(other_host->cycles(), static_cast<std::uint64_t>(kCycles));

  // In the world the own robot went to +x and the other to −x: each towards the goal it attacks.
  EXPECT_GT(world->robot(0).pose.x, -2.0 + 0.5);
  EXPECT_LT(world->robot(1).pose.x, 2.0 - 0.5);
  // Each player saw itself advance along +x of its own frame, from where it is in that frame.
  const auto& own_log = own.blackboard().get<SensedLog>();
  const auto& other_log = other.blackboard().get<SensedLog>();
  expect_pose(own_log.odometry.front().pose, {-2.0, 1.0, 0.0});
  expect_pose(other_log.odometry.front().pose, {-2.0, 1.0, 0.0});  // the mirror of (2, −1, π)
  EXPECT_GT(other_log.odometry.back().pose.x, other_log.odometry.front().pose.x + 0.4);
  // The last odometry was read before the last physics step: it lags the world by one cycle.
  expect_pose(other_log.odometry.back().pose,
              FieldFrame::mirrored().to_player(world->robot(1).pose), 0.1);
  // Both see the goal ahead of them as the one they attack: blue, in each team's own map.
  for (const auto* log : {&own_log, &other_log}) {
    ASSERT_FALSE(log->goals.back().goals.empty());
    EXPECT_EQ(log->goals.back().goals.front().colour, GoalColour::blue);
  }
}

TEST_F(TwoTeams, StepStillAdvancesTheWorldForASingleHost) {
  own_host->add_robot_player(0, {0, 2}, driver("own", 0.5));
  own_host->step();
  EXPECT_NEAR(world->time(), 0.1, 1e-9);
  EXPECT_EQ(own_host->cycles(), 1u);
}

}  // namespace
}  // namespace frame_test
