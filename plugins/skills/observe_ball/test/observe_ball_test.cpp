// ObserveBall through the test kit, in a closed kinematic loop: from any bearing the robot turns
// on the spot until facing the ball within the tolerance and then stops turning; it follows a
// rolling ball; it does not twitch for a ball jittering at the edge; without a ball it stands.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <csf/error.hpp>
#include <csf/skills/test/scripted_world.hpp>
#include <csf/testing/harness.hpp>

namespace {

using csf::model::MotionCommand;
using csf::model::Pose2D;
using csf::skills::test::drive;
using csf::skills::test::world_of;
using csf::testing::ComponentHarness;
using csf::testing::PluginUnderTest;

constexpr double kPeriod = 0.1;
constexpr double kPi = std::numbers::pi;
constexpr double kTolerance = 0.087;  // the default

const PluginUnderTest& plugin() {
  static const PluginUnderTest p(CSF_OBSERVE_BALL_PLUGIN);
  return p;
}

double bearing(const Pose2D& pose, const Eigen::Vector2d& ball) {
  const Eigen::Vector2d local = pose.to_local(ball);
  return std::atan2(local.y(), local.x());
}

struct Observe {
  Pose2D pose;
  int cycles_to_face = -1;  // the first cycle after which the robot stopped turning
  double max_speed = 0.0;
};

Observe observe(ComponentHarness& skill, Pose2D pose, const Eigen::Vector2d& ball, int cycles) {
  Observe run{pose};
  for (int k = 0; k < cycles; ++k) {
    skill.put(world_of(run.pose, 3, {}, {}, ball));
    skill.tick();
    const MotionCommand& command = skill.get<MotionCommand>();
    run.max_speed = std::max(run.max_speed, std::abs(command.v));
    if (command.omega == 0.0 && run.cycles_to_face < 0) run.cycles_to_face = k;
    run.pose = drive(run.pose, command, kPeriod);
  }
  return run;
}

TEST(ObserveBall, TurnsUntilFacingTheBallAndStopsFromAnyHeading) {
  const Eigen::Vector2d ball{1.0, 2.0};
  for (const double heading : {0.0, 2.0, -2.5, kPi, 0.5}) {
    SCOPED_TRACE(heading);
    ComponentHarness skill(plugin().registry(), "ObserveBall");
    const Pose2D start{-1.0, 0.5, heading};
    const Observe run = observe(skill, start, ball, 40);
    EXPECT_LE(std::abs(bearing(run.pose, ball)), kTolerance);
    EXPECT_GT(run.cycles_to_face, 0);
    EXPECT_LE(run.cycles_to_face, 25);
    EXPECT_EQ(skill.get<MotionCommand>().omega, 0.0);
    EXPECT_EQ(run.max_speed, 0.0);  // on the spot
    EXPECT_NEAR(run.pose.x, start.x, 1e-12);
    EXPECT_NEAR(run.pose.y, start.y, 1e-12);
  }
}

TEST(ObserveBall, FollowsARollingBall) {
  ComponentHarness skill(plugin().registry(), "ObserveBall");
  Pose2D pose{0.0, 0.0, 0.0};
  double worst = 0.0;
  for (int k = 0; k < 60; ++k) {
    // 0.5 m/s across the robot's view, 1.5 m ahead.
    const Eigen::Vector2d ball{1.5, -1.5 + 0.05 * k};
    skill.put(world_of(pose, 3, {}, {}, ball));
    skill.tick();
    pose = drive(pose, skill.get<MotionCommand>(), kPeriod);
    if (k >= 10) worst = std::max(worst, std::abs(bearing(pose, ball)));
  }
  EXPECT_LT(worst, 3 * kTolerance);
}

TEST(ObserveBall, DoesNotTwitchForABallJitteringAtTheEdgeOfTheTolerance) {
  ComponentHarness skill(plugin().registry(), "ObserveBall");
  const Pose2D pose{0.0, 0.0, 0.0};
  skill.put(world_of(pose, 3, {}, {}, Eigen::Vector2d{2.0, 0.0}));
  skill.tick();
  for (int k = 0; k < 20; ++k) {
    const double off = (k % 2 == 0 ? 1.5 : -1.5) * kTolerance;
    skill.put(world_of(pose, 3, {}, {}, Eigen::Vector2d{2.0 * std::cos(off), 2.0 * std::sin(off)}));
    skill.tick();
    EXPECT_EQ(skill.get<MotionCommand>().omega, 0.0) << "cycle " << k;
  }
  // Twice the tolerance off: it turns again.
  skill.put(world_of(pose, 3, {}, {}, Eigen::Vector2d{2.0, 2.0 * std::tan(2.5 * kTolerance)}));
  skill.tick();
  EXPECT_GT(skill.get<MotionCommand>().omega, 0.0);
}

TEST(ObserveBall, WithoutTheBallItStands) {
  ComponentHarness skill(plugin().registry(), "ObserveBall");
  skill.put(world_of({0.0, 0.0, 1.0}, 3));
  EXPECT_NO_THROW(skill.tick(3));
  EXPECT_EQ(skill.get<MotionCommand>().omega, 0.0);
  EXPECT_EQ(skill.get<MotionCommand>().v, 0.0);
}

TEST(ObserveBall, TurnsNoFasterThanTurnSpeed) {
  ComponentHarness skill(plugin().registry(), "ObserveBall", {{"turn_speed", 0.5}});
  skill.put(world_of({0.0, 0.0, 0.0}, 3, {}, {}, Eigen::Vector2d{-1.0, 0.1}));
  skill.tick();
  EXPECT_DOUBLE_EQ(skill.get<MotionCommand>().omega, 0.5);
}

TEST(ObserveBall, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "ObserveBall", {{"tolerance", 1.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "ObserveBall", {{"turn_speed", 0.0}}),
               csf::Error);
}

}  // namespace
