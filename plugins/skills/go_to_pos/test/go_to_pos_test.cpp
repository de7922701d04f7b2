// GoToPos through the test kit: it reaches the role's preferred pose around obstacles, announces
// its path while driving, and — with csf_strategy's PathSharing carrying the paths between two
// players — a lower-priority teammate crossing its path slows down instead of colliding.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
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
using csf::model::WorldModel;
using csf::skills::test::drive;
using csf::skills::test::Robot;
using csf::skills::test::world_of;
using csf::testing::ComponentHarness;
using csf::testing::ParameterList;
using csf::testing::PluginUnderTest;
using namespace std::chrono_literals;

constexpr double kPeriod = 0.1;
constexpr double kRobotRadius = 0.31;

const PluginUnderTest& skill_plugin() {
  static const PluginUnderTest p(CSF_GO_TO_POS_PLUGIN);
  return p;
}
const PluginUnderTest& strategy_plugin() {
  static const PluginUnderTest p(CSF_STRATEGY_PLUGIN);
  return p;
}

RoleState role_at(Role role, const Pose2D& preferred) {
  RoleState r;
  r.role = role;
  r.preferred_pose[static_cast<std::size_t>(role)] = preferred;
  return r;
}

double distance(const Pose2D& a, const Pose2D& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

struct Drive {
  Pose2D pose;
  double closest_opponent = 1e9;
  int announced_cycles = 0;
  std::size_t longest_announcement = 0;
  bool announced_after_arrival = false;
};

// One GoToPos alone in a scripted world with standing opponents, for `cycles` cycles.
Drive drive_alone(Pose2D start, Role role, Pose2D preferred, const std::vector<Pose2D>& opponents,
                  int cycles, const ParameterList& parameters = {}) {
  csf::skills::test::seed();
  ComponentHarness skill(skill_plugin().registry(), "GoToPos", parameters);
  skill.put(role_at(role, preferred));
  skill.put(TeamPaths{});
  Drive run{start};
  bool arrived = false;
  for (int k = 0; k < cycles; ++k) {
    skill.put(world_of(run.pose, 2, {}, opponents));
    skill.tick();
    const auto& outbox = skill.get<SkillOutbox>();
    if (!outbox.messages.empty()) {
      ++run.announced_cycles;
      run.longest_announcement =
          std::max(run.longest_announcement, outbox.messages[0].path->waypoints.size());
      EXPECT_EQ(outbox.messages[0].path->role, role);
      if (arrived) run.announced_after_arrival = true;
    }
    run.pose = drive(run.pose, skill.get<MotionCommand>(), kPeriod);
    for (const auto& o : opponents) {
      run.closest_opponent = std::min(run.closest_opponent, distance(run.pose, o));
    }
    arrived = distance(run.pose, preferred) < 0.05;
  }
  return run;
}

TEST(GoToPos, DrivesToThePreferredPoseAndTurnsToItsHeading) {
  const Pose2D preferred{-2.0, 1.0, std::numbers::pi / 2};
  const Drive run = drive_alone({1.0, -1.0, 0.0}, Role::strategic, preferred, {}, 100);
  EXPECT_LT(distance(run.pose, preferred), 0.06);
  EXPECT_LT(std::abs(csf::model::normalize_angle(run.pose.theta - preferred.theta)), 0.12);
  EXPECT_GT(run.announced_cycles, 10);
  EXPECT_FALSE(run.announced_after_arrival);
}

TEST(GoToPos, PlansAroundAWallOfOpponents) {
  std::vector<Pose2D> wall;
  for (double y = -2.2; y < 1.0; y += 0.6) wall.push_back({0.0, y, 0.0});
  const Pose2D preferred{2.0, 0.0, 0.0};
  const Drive run = drive_alone({-2.0, 0.0, 0.0}, Role::support, preferred, wall, 200);
  EXPECT_LT(distance(run.pose, preferred), 0.06);
  EXPECT_GT(run.closest_opponent, 2 * kRobotRadius);  // never touched one
  EXPECT_GT(run.longest_announcement, 2u);            // announced a path with a bend
}

TEST(GoToPos, APreferredPoseInsideAnObstacleBringsItNextToIt) {
  const Pose2D opponent{1.0, 0.0, 0.0};
  const Drive run = drive_alone({-2.0, 0.0, 0.0}, Role::support, {1.0, 0.0, 0.0}, {opponent}, 100);
  EXPECT_GT(run.closest_opponent, 2 * kRobotRadius);
  EXPECT_LT(run.closest_opponent, 2 * kRobotRadius + 0.15);  // as close as it may get
}

TEST(GoToPos, StartingCloserToAWallThanThePlannersCircleItStepsAwayAndArrives) {
  // 0.28 m from the +y wall's face: the body (half width 0.21 m) fits, the planner's circle
  // (0.31 + 0.05 m) does not, so no path can start here.
  const Pose2D preferred{0.0, 0.0, 0.0};
  const Drive run = drive_alone({1.0, 2.5 - 0.28, 0.0}, Role::support, preferred, {}, 100);
  EXPECT_LT(distance(run.pose, preferred), 0.06);
}

// Whether the circle of a robot at `p` overlaps the own penalty area (x ≤ −3.5, |y| ≤ 1.5).
bool in_own_area(const Pose2D& p) {
  const double dx = std::max(p.x - -3.5, 0.0);
  const double dy = std::max(std::abs(p.y) - 1.5, 0.0);
  return std::hypot(dx, dy) < kRobotRadius;
}

TEST(GoToPos, KeepsOutOfTheOwnPenaltyArea) {
  // A pose inside the own area (the keeper's): it stops at the area's edge, on its way there.
  const Drive into = drive_alone({-2.0, 0.4, 0.0}, Role::strategic, {-4.0, 0.4, 0.0}, {}, 100);
  EXPECT_FALSE(in_own_area(into.pose));
  // As close as it may get: the circle 0.15 m clear of the front (kOwnPenaltyAreaGap).
  EXPECT_LT(into.pose.x, -3.5 + 0.15 + kRobotRadius + 0.15);
  // A pose beside the area, behind it as seen from the robot: the way goes round the area.
  const Pose2D beside{-4.0, 2.0, 0.0};
  csf::skills::test::seed();
  ComponentHarness skill(skill_plugin().registry(), "GoToPos");
  skill.put(role_at(Role::support, beside));
  skill.put(TeamPaths{});
  Pose2D pose{-3.0, -1.0, std::numbers::pi / 2};
  for (int k = 0; k < 150; ++k) {
    skill.put(world_of(pose, 2, {}, {}));
    skill.tick();
    pose = drive(pose, skill.get<MotionCommand>(), kPeriod);
    ASSERT_FALSE(in_own_area(pose)) << "cycle " << k << " at " << pose.x << ", " << pose.y;
  }
  EXPECT_LT(distance(pose, beside), 0.06);
}

TEST(GoToPos, StartingInTheOwnPenaltyAreaItLeavesItOnTheWay) {
  const Drive run = drive_alone({-4.0, 0.0, 0.0}, Role::support, {-4.0, 2.0, 0.0}, {}, 120);
  EXPECT_LT(distance(run.pose, {-4.0, 2.0, 0.0}), 0.06);
}

TEST(GoToPos, WithoutARoleItHoldsItsPlace) {
  const Drive run = drive_alone({-1.0, 0.5, 0.3}, Role::none, {2.0, 2.0, 0.0}, {}, 20);
  EXPECT_LT(distance(run.pose, {-1.0, 0.5, 0.3}), 1e-9);
  EXPECT_EQ(run.announced_cycles, 0);
}

TEST(GoToPos, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(skill_plugin().registry(), "GoToPos", {{"max_speed", 9.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(skill_plugin().registry(), "GoToPos", {{"field", "1998"}}),
               csf::Error);
}

// Two players, each with PathSharing and GoToPos, exchanging their path announcements with one
// cycle of latency, cross each other's way at the same speed: the active player from the left,
// the supporter from below. Returns the smallest centre distance; both must arrive.
double cross(bool coordinate) {
  csf::skills::test::seed();
  struct Player {
    std::uint8_t number;
    Role role;
    Pose2D pose;
    Pose2D preferred;
    std::unique_ptr<ComponentHarness> sharing;
    std::unique_ptr<ComponentHarness> skill;
    std::uint64_t sequence = 0;
  };
  const ParameterList parameters{{"max_speed", 1.0}, {"coordinate", coordinate}};
  auto sharing = [] {
    return std::make_unique<ComponentHarness>(strategy_plugin().registry(), "PathSharing");
  };
  auto skill = [&] {
    return std::make_unique<ComponentHarness>(skill_plugin().registry(), "GoToPos", parameters);
  };
  std::vector<Player> players;
  players.push_back({2, Role::active, {-2.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, sharing(), skill()});
  players.push_back({3,
                     Role::support,
                     {0.0, -2.0, std::numbers::pi / 2},
                     {0.0, 2.0, std::numbers::pi / 2},
                     sharing(),
                     skill()});
  std::vector<csf::model::TeamInbox> in_flight(players.size());  // arrive next cycle
  double closest = 1e9;
  for (int k = 0; k < 150; ++k) {
    const csf::TimePoint now = csf::TimePoint{} + k * 100ms;
    std::vector<csf::model::TeamInbox> sent(players.size());
    std::vector<MotionCommand> commands;
    for (std::size_t i = 0; i < players.size(); ++i) {
      Player& p = players[i];
      const Player& other = players[1 - i];
      p.sharing->put(in_flight[i]);
      p.sharing->tick();
      p.skill->put(p.sharing->get<TeamPaths>());
      p.skill->put(world_of(p.pose, p.number, {Robot{other.pose, other.number}}));
      p.skill->put(role_at(p.role, p.preferred));
      p.skill->tick();
      commands.push_back(p.skill->get<MotionCommand>());
      for (auto m : p.skill->get<SkillOutbox>().messages) {
        m.header = {0, p.number, ++p.sequence, now};
        sent[1 - i].messages.push_back(std::move(m));
      }
    }
    in_flight = std::move(sent);
    for (std::size_t i = 0; i < players.size(); ++i) {
      players[i].pose = drive(players[i].pose, commands[i], kPeriod);
    }
    closest = std::min(closest, distance(players[0].pose, players[1].pose));
  }
  for (const Player& p : players) {
    EXPECT_LT(distance(p.pose, p.preferred), 0.06) << "player " << int(p.number);
  }
  return closest;
}

TEST(GoToPos, CrossingTeammatesKeepApartWhenTheyShareTheirPaths) {
  EXPECT_GT(cross(true), 2 * kRobotRadius);
}

TEST(GoToPos, CrossingTeammatesCollideWithoutCoordination) {
  EXPECT_LT(cross(false), 2 * kRobotRadius);
}

}  // namespace
