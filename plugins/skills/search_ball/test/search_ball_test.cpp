// SearchBall through the test kit, with a scripted camera that sees the ball only within 30° of
// the heading: the robot turns on the spot at turn_speed until the ball comes into view and
// then stands; a recent sighting sets the turning direction, an old one does not.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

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
using namespace std::chrono_literals;

constexpr double kPeriod = 0.1;
constexpr double kPi = std::numbers::pi;
constexpr double kHalfFieldOfView = kPi / 6;

const PluginUnderTest& plugin() {
  static const PluginUnderTest p(CSF_SEARCH_BALL_PLUGIN);
  return p;
}

// The world as the robot sees it: the ball only when it is within the camera's view.
csf::model::WorldModel seen(const Pose2D& pose, const Eigen::Vector2d& ball) {
  const Eigen::Vector2d local = pose.to_local(ball);
  const bool in_view = std::abs(std::atan2(local.y(), local.x())) <= kHalfFieldOfView;
  return world_of(pose, 2, {}, {}, in_view ? std::optional(ball) : std::nullopt);
}

struct Search {
  Pose2D pose;
  int cycles_to_see = -1;
  double max_speed = 0.0;  // |v| over the run
};

Search search(ComponentHarness& skill, Pose2D start, const Eigen::Vector2d& ball, int cycles) {
  Search run{start};
  for (int k = 0; k < cycles; ++k) {
    const auto world = seen(run.pose, ball);
    if (world.ball && run.cycles_to_see < 0) run.cycles_to_see = k;
    skill.put(world);
    skill.tick();
    run.max_speed = std::max(run.max_speed, std::abs(skill.get<MotionCommand>().v));
    run.pose = drive(run.pose, skill.get<MotionCommand>(), kPeriod);
  }
  return run;
}

TEST(SearchBall, TurnsOnTheSpotAtTurnSpeedWhileTheBallIsUnseen) {
  ComponentHarness skill(plugin().registry(), "SearchBall", {{"turn_speed", 1.0}});
  Pose2D pose{1.0, -0.5, 0.0};
  for (int k = 0; k < 20; ++k) {
    skill.put(world_of(pose, 2));
    skill.tick();
    EXPECT_DOUBLE_EQ(skill.get<MotionCommand>().omega, 1.0);
    EXPECT_EQ(skill.get<MotionCommand>().v, 0.0);
    pose = drive(pose, skill.get<MotionCommand>(), kPeriod);
  }
  EXPECT_NEAR(pose.x, 1.0, 1e-12);
  EXPECT_NEAR(pose.y, -0.5, 1e-12);
  EXPECT_NEAR(csf::model::normalize_angle(pose.theta - 2.0), 0.0, 1e-9);  // 2 s at 1 rad/s
}

TEST(SearchBall, StopsOnceTheBallComesIntoView) {
  ComponentHarness skill(plugin().registry(), "SearchBall");  // 90°/s
  const Search run = search(skill, {0.0, 0.0, 0.0}, {-2.0, 0.5}, 40);
  // The ball is at about 166°, so 136° of turning bring it into view: 1.5 s at 90°/s.
  EXPECT_GE(run.cycles_to_see, 14);
  EXPECT_LE(run.cycles_to_see, 17);
  EXPECT_EQ(skill.get<MotionCommand>().omega, 0.0);  // stands, the ball in view
  const Eigen::Vector2d local = run.pose.to_local({-2.0, 0.5});
  EXPECT_LE(std::abs(std::atan2(local.y(), local.x())), kHalfFieldOfView);
  EXPECT_EQ(run.max_speed, 0.0);
}

TEST(SearchBall, TurnsTowardsWhereTheBallWasSeenRecently) {
  ComponentHarness skill(plugin().registry(), "SearchBall");
  // Seen to the right, then lost (it rolled out of view).
  skill.put(world_of({0.0, 0.0, 0.0}, 2, {}, {}, Eigen::Vector2d{1.0, -0.4}));
  skill.tick();
  skill.put(world_of({0.0, 0.0, 0.0}, 2));
  skill.tick();
  EXPECT_LT(skill.get<MotionCommand>().omega, 0.0);  // clockwise, to the right
}

TEST(SearchBall, ForgetsAnOldSightingAndTurnsCounterClockwise) {
  ComponentHarness skill(plugin().registry(), "SearchBall", {{"remember_for", 2.0}});
  skill.put(world_of({0.0, 0.0, 0.0}, 2, {}, {}, Eigen::Vector2d{1.0, -0.4}));
  skill.tick();
  skill.stop();
  skill.advance(5s);  // another skill ran meanwhile
  skill.start();
  skill.put(world_of({0.0, 0.0, 0.0}, 2));
  skill.tick();
  EXPECT_GT(skill.get<MotionCommand>().omega, 0.0);
}

TEST(SearchBall, KeepsItsDirectionWhenTurningPastTheRememberedBearing) {
  ComponentHarness skill(plugin().registry(), "SearchBall", {{"remember_for", 30.0}});
  skill.put(world_of({0.0, 0.0, 0.0}, 2, {}, {}, Eigen::Vector2d{1.0, 0.2}));
  skill.tick();
  // The ball is gone from where it was: a full turn, always the same way.
  Pose2D pose{0.0, 0.0, 0.0};
  for (int k = 0; k < 45; ++k) {
    skill.put(world_of(pose, 2));
    skill.tick();
    ASSERT_GT(skill.get<MotionCommand>().omega, 0.0) << "cycle " << k;
    pose = drive(pose, skill.get<MotionCommand>(), kPeriod);
  }
}

TEST(SearchBall, NotLocalizedItStillTurns) {
  ComponentHarness skill(plugin().registry(), "SearchBall");
  auto world = world_of({0.0, 0.0, 0.0}, 2);
  world.localized = false;
  skill.put(world);
  EXPECT_NO_THROW(skill.tick(3));
  EXPECT_NEAR(skill.get<MotionCommand>().omega, kPi / 2, 1e-12);
}

TEST(SearchBall, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "SearchBall", {{"turn_speed", 0.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "SearchBall", {{"turn_speed", 20.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "SearchBall", {{"remember_for", -1.0}}),
               csf::Error);
}

}  // namespace
