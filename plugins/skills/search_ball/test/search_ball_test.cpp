// SearchBall through the test kit, with a scripted camera that sees the ball only within 30° of
// the heading: the robot turns on the spot at turn_speed until the ball comes into view and
// then stands; a recent sighting sets the turning direction, an old one does not. When a full
// turn does not find the ball, it drives towards the last sighting (go_to_last_seen_for), stops
// approach_distance short of it and turns again; never with go_to_last_seen_for = 0, without a
// sighting, with a too old one or without localization.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include <csf/error.hpp>
#include <csf/model/role.hpp>
#include <csf/model/team_message.hpp>
#include <csf/skills/test/scripted_world.hpp>
#include <csf/testing/harness.hpp>

namespace {

using csf::model::MotionCommand;
using csf::model::Pose2D;
using csf::model::Role;
using csf::model::RoleState;
using csf::model::SkillOutbox;
using csf::model::TeamPaths;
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

// --- Driving towards the last sighting -----------------------------------------------------

// What the camera shows at a pose: the ball's position, or nothing.
using Camera = std::function<std::optional<Eigen::Vector2d>(const Pose2D&)>;

struct Trace {
  Pose2D pose;
  int first_drive = -1;          // cycle of the first command with v ≠ 0
  int first_announcement = -1;   // cycle of the first path announcement
  int cycles_to_see = -1;        // cycle in which the ball came into the world model
  double distance_driven = 0.0;  // m
  MotionCommand last;            // the last cycle's command
  int turning_again = -1;        // first cycle after the drive with a turn on the spot at 90°/s
  Pose2D arrived;                // the pose in that cycle
};

// A skill that already saw the ball at `ball` from `start` (one cycle), then `cycles` cycles of
// the closed loop with what `camera` shows, as the active player without teammates.
Trace after_sighting(ComponentHarness& skill, Pose2D start, const Eigen::Vector2d& ball,
                     const Camera& camera, int cycles, bool localized = true) {
  RoleState role;
  role.role = Role::active;
  skill.put(role);
  skill.put(TeamPaths{});
  skill.put(world_of(start, 2, {}, {}, ball));
  skill.tick();
  Trace t;
  t.pose = start;
  for (int k = 0; k < cycles; ++k) {
    auto world = world_of(t.pose, 2, {}, {}, camera(t.pose));
    world.localized = localized;
    if (world.ball && t.cycles_to_see < 0) t.cycles_to_see = k;
    skill.put(world);
    skill.tick();
    t.last = skill.get<MotionCommand>();
    if (t.last.v != 0.0 && t.first_drive < 0) t.first_drive = k;
    if (t.first_drive >= 0 && t.turning_again < 0 && t.last.v == 0.0 &&
        std::abs(t.last.omega) == kPi / 2) {
      t.turning_again = k;
      t.arrived = t.pose;
    }
    if (!skill.get<SkillOutbox>().messages.empty() && t.first_announcement < 0) {
      t.first_announcement = k;
    }
    const Pose2D next = drive(t.pose, t.last, kPeriod);
    t.distance_driven += std::hypot(next.x - t.pose.x, next.y - t.pose.y);
    t.pose = next;
  }
  return t;
}

// The ball hidden (jammed behind robots, say): the camera never shows it again.
std::optional<Eigen::Vector2d> hidden(const Pose2D&) {
  return std::nullopt;
}

double distance(const Pose2D& pose, const Eigen::Vector2d& p) {
  return (pose.position() - p).norm();
}

double bearing(const Pose2D& pose, const Eigen::Vector2d& p) {
  const Eigen::Vector2d local = pose.to_local(p);
  return std::atan2(local.y(), local.x());
}

TEST(SearchBall, AfterAFullTurnItDrivesToApproachDistanceShortOfTheLastSighting) {
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "SearchBall");  // 90°/s, 1 m short, 20 s
  const Eigen::Vector2d ball{1.0, -1.0};
  const Trace t = after_sighting(skill, {-2.0, -1.0, 0.0}, ball, hidden, 150);  // 3 m away
  // One full turn on the spot first: 2π at 90°/s is 4 s, 40 cycles.
  EXPECT_GE(t.first_announcement, 39);
  EXPECT_LE(t.first_announcement, 41);
  EXPECT_GT(t.first_drive, t.first_announcement - 1);
  // Then it drove, arrived approach_distance short of the sighting, facing it, and turns on the
  // spot again there.
  ASSERT_GT(t.turning_again, t.first_drive);
  EXPECT_NEAR(distance(t.arrived, ball), 1.0, 0.08);
  EXPECT_LT(std::abs(bearing(t.arrived, ball)), 0.12);
  EXPECT_NEAR(distance(t.pose, ball), 1.0, 0.08);
  EXPECT_GT(t.distance_driven, 1.9);
  EXPECT_EQ(t.last.v, 0.0);
  EXPECT_NEAR(std::abs(t.last.omega), kPi / 2, 1e-12);
}

TEST(SearchBall, FindsABallVisibleOnlyFromNearByDrivingTowardsTheLastSighting) {
  csf::skills::test::seed();
  // The ball is still where it was seen, but from farther than 2.5 m robots hide it.
  const Eigen::Vector2d ball{2.0, 1.5};
  const Camera near = [&](const Pose2D& pose) -> std::optional<Eigen::Vector2d> {
    if (distance(pose, ball) > 2.5 || std::abs(bearing(pose, ball)) > kHalfFieldOfView) {
      return std::nullopt;
    }
    return ball;
  };
  ComponentHarness skill(plugin().registry(), "SearchBall");
  const Trace t = after_sighting(skill, {-1.0, 0.0, kPi}, ball, near, 150);  // 3.35 m away
  ASSERT_GE(t.cycles_to_see, 0) << "never found the ball";
  EXPECT_EQ(t.last.v, 0.0);  // found: stands
  EXPECT_EQ(t.last.omega, 0.0);
  EXPECT_LE(distance(t.pose, ball), 2.5);
  // Turning alone (the old behaviour) never finds it.
  ComponentHarness turning(plugin().registry(), "SearchBall", {{"go_to_last_seen_for", 0.0}});
  EXPECT_LT(after_sighting(turning, {-1.0, 0.0, kPi}, ball, near, 150).cycles_to_see, 0);
}

TEST(SearchBall, AFarSightingIsDrivenToWithoutTurningFirst) {
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "SearchBall", {{"drive_at_once_beyond", 4.0}});
  const Eigen::Vector2d ball{3.0, 1.0};
  const Trace t = after_sighting(skill, {-2.0, 0.0, 0.0}, ball, hidden, 120);  // 5.1 m away
  EXPECT_EQ(t.first_announcement, 0);
  ASSERT_GT(t.turning_again, 0);
  EXPECT_NEAR(distance(t.arrived, ball), 1.0, 0.08);
}

TEST(SearchBall, WithGoToLastSeenForZeroItOnlyTurnsOnTheSpot) {
  ComponentHarness skill(plugin().registry(), "SearchBall", {{"go_to_last_seen_for", 0.0}});
  const Pose2D start{-2.0, -1.0, 0.0};
  const Trace t = after_sighting(skill, start, {1.0, -1.0}, hidden, 150);
  EXPECT_EQ(t.first_drive, -1);
  EXPECT_EQ(t.first_announcement, -1);
  EXPECT_LT(distance(t.pose, start.position()), 1e-12);
  EXPECT_NEAR(std::abs(t.last.omega), kPi / 2, 1e-12);
}

TEST(SearchBall, NeverSeenItOnlyTurnsOnTheSpot) {
  ComponentHarness skill(plugin().registry(), "SearchBall");
  skill.put(TeamPaths{});
  Pose2D pose{-2.0, -1.0, 0.0};
  for (int k = 0; k < 150; ++k) {
    skill.put(world_of(pose, 2));
    skill.tick();
    ASSERT_EQ(skill.get<MotionCommand>().v, 0.0) << "cycle " << k;
    ASSERT_DOUBLE_EQ(skill.get<MotionCommand>().omega, kPi / 2) << "cycle " << k;
    ASSERT_TRUE(skill.get<SkillOutbox>().messages.empty());
    pose = drive(pose, skill.get<MotionCommand>(), kPeriod);
  }
  EXPECT_LT(distance(pose, {-2.0, -1.0}), 1e-12);
}

TEST(SearchBall, ASightingOlderThanGoToLastSeenForIsNotDrivenTo) {
  ComponentHarness skill(plugin().registry(), "SearchBall", {{"go_to_last_seen_for", 20.0}});
  RoleState role;
  role.role = Role::active;
  skill.put(role);
  skill.put(TeamPaths{});
  const Pose2D start{-2.0, -1.0, 0.0};
  skill.put(world_of(start, 2, {}, {}, Eigen::Vector2d{1.0, -1.0}));  // 3 m away
  skill.tick();
  skill.stop();
  skill.advance(21s);  // another skill ran meanwhile
  skill.start();
  Pose2D pose = start;
  for (int k = 0; k < 150; ++k) {
    skill.put(world_of(pose, 2));
    skill.tick();
    ASSERT_EQ(skill.get<MotionCommand>().v, 0.0) << "cycle " << k;
    pose = drive(pose, skill.get<MotionCommand>(), kPeriod);
  }
  EXPECT_LT(distance(pose, start.position()), 1e-12);
}

TEST(SearchBall, NotLocalizedItDoesNotDrive) {
  ComponentHarness skill(plugin().registry(), "SearchBall");
  const Pose2D start{-2.0, -1.0, 0.0};
  const Trace t = after_sighting(skill, start, {3.0, -1.0}, hidden, 150, false);  // even 5 m
  EXPECT_EQ(t.first_drive, -1);
  EXPECT_EQ(t.first_announcement, -1);
  EXPECT_LT(distance(t.pose, start.position()), 1e-12);
  EXPECT_NEAR(std::abs(t.last.omega), kPi / 2, 1e-12);
}

TEST(SearchBall, LosingLocalizationWhileDrivingStopsTheDrive) {
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "SearchBall");
  const Trace driving = after_sighting(skill, {-2.0, 0.0, 0.0}, {3.0, 0.0}, hidden, 10);
  ASSERT_GE(driving.first_announcement, 0);  // 5 m: driving at once
  auto world = world_of(driving.pose, 2);
  world.localized = false;
  skill.put(world);
  skill.tick();
  EXPECT_EQ(skill.get<MotionCommand>().v, 0.0);
  EXPECT_NEAR(std::abs(skill.get<MotionCommand>().omega), kPi / 2, 1e-12);
  EXPECT_TRUE(skill.get<SkillOutbox>().messages.empty());
}

TEST(SearchBall, ADriveCutShortByTheNetworkIsNotStartedAgain) {
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "SearchBall");
  const Trace driving = after_sighting(skill, {-2.0, 0.0, 0.0}, {3.0, 0.0}, hidden, 10);
  ASSERT_GE(driving.first_announcement, 0);  // 5 m: driving at once
  skill.stop();                              // GoToPos took over, say, and brought it back
  skill.start();
  Pose2D pose = driving.pose;
  for (int k = 0; k < 100; ++k) {  // more than a full turn
    skill.put(world_of(pose, 2));
    skill.tick();
    ASSERT_EQ(skill.get<MotionCommand>().v, 0.0) << "cycle " << k;
    ASSERT_TRUE(skill.get<SkillOutbox>().messages.empty()) << "cycle " << k;
    pose = drive(pose, skill.get<MotionCommand>(), kPeriod);
  }
}

TEST(SearchBall, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "SearchBall", {{"turn_speed", 0.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "SearchBall", {{"turn_speed", 20.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "SearchBall", {{"remember_for", -1.0}}),
               csf::Error);
  for (const auto& [name, value] :
       std::vector<std::pair<const char*, double>>{{"go_to_last_seen_for", -1.0},
                                                   {"go_to_last_seen_for", 500.0},
                                                   {"approach_distance", 0.1},
                                                   {"approach_distance", 9.0},
                                                   {"drive_at_once_beyond", 0.1},
                                                   {"drive_at_once_beyond", 50.0}}) {
    EXPECT_THROW(ComponentHarness(plugin().registry(), "SearchBall", {{name, value}}), csf::Error)
        << name << " = " << value;
  }
}

}  // namespace
