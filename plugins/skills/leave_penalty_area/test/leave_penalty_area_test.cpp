// LeavePenaltyArea through the test kit, in a closed kinematic loop: from the own and the
// opponent penalty area, on both rules variants, the robot leaves the area well within the
// 10-seconds rule and ends clearly outside it, takes the nearest way out, goes around robots
// blocking it without touching them, announces its path, and stands when outside every area.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <csf/error.hpp>
#include <csf/model/geometry.hpp>
#include <csf/model/role.hpp>
#include <csf/model/team_message.hpp>
#include <csf/sim/field.hpp>
#include <csf/skills/field_scene.hpp>
#include <csf/skills/test/scripted_world.hpp>
#include <csf/testing/harness.hpp>

namespace {

using csf::model::MotionCommand;
using csf::model::Pose2D;
using csf::model::Role;
using csf::model::RoleState;
using csf::model::SkillOutbox;
using csf::model::TeamPaths;
using csf::sim::End;
using csf::skills::test::drive;
using csf::skills::test::world_of;
using csf::testing::ComponentHarness;
using csf::testing::ParameterList;
using csf::testing::PluginUnderTest;

constexpr double kPeriod = 0.1;
constexpr double kRobotRadius = 0.31;  // the body's circumscribed circle
constexpr double kPi = std::numbers::pi;

const PluginUnderTest& plugin() {
  static const PluginUnderTest p(CSF_LEAVE_PENALTY_AREA_PLUGIN);
  return p;
}

// Whether any part of a robot at `p` (its circle) is in the penalty area at `end`.
bool in_area(const csf::sim::Field& field, End end, const Pose2D& p) {
  return field.penalty_area(end).contains(p.position(), kRobotRadius);
}

// What the skill reads besides the world: the player's role and the team's paths (none).
void give_role(ComponentHarness& skill, Role role) {
  RoleState state;
  state.role = role;
  skill.put(state);
  skill.put(TeamPaths{});
}

struct Leave {
  Pose2D pose;
  double seconds_to_leave = -1.0;  // until no part of the body is in the area
  double closest_opponent = 1e9;   // centre to centre
  int announced_cycles = 0;
  bool reentered = false;
};

Leave leave(Pose2D start, End end, const std::vector<Pose2D>& opponents, int cycles,
            const ParameterList& parameters = {}, const std::string& rules = "2001") {
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "LeavePenaltyArea", parameters);
  const csf::sim::Field field = csf::sim::Field::of_rules(rules);
  give_role(skill, Role::support);
  Leave run{start};
  for (int k = 0; k < cycles; ++k) {
    skill.put(world_of(run.pose, 2, {}, opponents));
    skill.tick();
    if (!skill.get<SkillOutbox>().messages.empty()) ++run.announced_cycles;
    run.pose = drive(run.pose, skill.get<MotionCommand>(), kPeriod);
    for (const auto& o : opponents) {
      run.closest_opponent =
          std::min(run.closest_opponent, std::hypot(run.pose.x - o.x, run.pose.y - o.y));
    }
    const bool inside = in_area(field, end, run.pose);
    if (!inside && run.seconds_to_leave < 0) run.seconds_to_leave = (k + 1) * kPeriod;
    if (inside && run.seconds_to_leave >= 0) run.reentered = true;
  }
  return run;
}

// Gap between the robot's circle and the area's outline (negative: overlapping).
double gap_outside(End end, const Pose2D& p) {
  const csf::sim::Rect a = csf::sim::Field::rules_2001().penalty_area(end);
  const double dx = std::max({a.x_min - p.x, 0.0, p.x - a.x_max});
  const double dy = std::max({a.y_min - p.y, 0.0, p.y - a.y_max});
  return std::hypot(dx, dy) - kRobotRadius;
}

void expect_left(const Leave& run, End end, double within_seconds) {
  EXPECT_GT(run.seconds_to_leave, 0.0);
  EXPECT_LE(run.seconds_to_leave, within_seconds);
  EXPECT_FALSE(run.reentered);
  EXPECT_NEAR(gap_outside(end, run.pose), 0.15, 0.06);  // clearly outside: the margin
}

TEST(LeavePenaltyArea, LeavesTheOwnAreaForwardsOnTheNearestWay) {
  // Deep in the own area (x from −4.5 to −3.5): the front side is 0.7 m away, a lateral one 1.5.
  const Leave run = leave({-4.2, 0.0, kPi / 2}, End::own, {}, 60);
  expect_left(run, End::own, 3.0);
  EXPECT_GT(run.pose.x, -3.5);           // out through the front
  EXPECT_LT(std::abs(run.pose.y), 0.1);  // straight ahead of where it stood
  EXPECT_GT(run.announced_cycles, 5);
}

TEST(LeavePenaltyArea, LeavesTheOpponentAreaSidewaysWhenThatIsNearer) {
  const Leave run = leave({4.0, -1.3, 0.0}, End::opponent, {}, 60);
  expect_left(run, End::opponent, 3.0);
  EXPECT_LT(run.pose.y, -1.5);  // out through the −y side
}

TEST(LeavePenaltyArea, GoesAroundOpponentsBlockingTheWayOut) {
  std::vector<Pose2D> wall;
  for (double y = -1.5; y <= 1.51; y += 0.6) wall.push_back({-3.0, y, 0.0});
  const Leave run = leave({-4.0, 0.2, 0.0}, End::own, wall, 100);
  expect_left(run, End::own, 6.0);
  EXPECT_GT(run.closest_opponent, 2 * kRobotRadius);
}

TEST(LeavePenaltyArea, BoxedInItPushesOutInsteadOfStanding) {
  // Eight opponents in a ring 0.75 m round the robot, their circles overlapping: no collision-free
  // path exists, and standing would break the 10-seconds rule. It drives straight for the
  // nearest exit (forwards) and, in this kinematic loop without contacts, leaves the area.
  std::vector<Pose2D> ring;
  for (int k = 0; k < 8; ++k) {
    const double a = k * kPi / 4;
    ring.push_back({-4.0 + 0.75 * std::cos(a), 0.75 * std::sin(a), 0.0});
  }
  const Leave run = leave({-4.0, 0.0, 0.0}, End::own, ring, 80);
  expect_left(run, End::own, 6.0);
  EXPECT_GT(run.pose.x, -3.5);  // the nearest way out: forwards
}

TEST(LeavePenaltyArea, PinnedAtTheEndWallItBacksStraightOffAndThenLeaves) {
  // In the corner by the own goal line, its front at the end wall (x = -4.5): in the simulator
  // it cannot turn there. The test pins it for 0.8 s (the pose does not follow the commands),
  // then lets it drive.
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "LeavePenaltyArea");
  give_role(skill, Role::active);
  Pose2D pose{-4.2, 1.48, -2.81};
  std::vector<MotionCommand> commands;
  double left_after = -1.0;
  for (int k = 0; k < 60; ++k) {
    skill.put(world_of(pose, 2));
    skill.tick();
    commands.push_back(skill.get<MotionCommand>());
    if (k >= 8) pose = drive(pose, commands.back(), kPeriod);
    if (left_after < 0 && !in_area(csf::sim::Field::rules_2001(), End::own, pose)) {
      left_after = (k + 1) * kPeriod;
    }
  }
  for (int k = 0; k < 8; ++k) {
    const auto& c = commands[static_cast<std::size_t>(k)];
    EXPECT_TRUE(std::abs(c.v) > 0.05 || std::abs(c.omega) > 0.3) << "cycle " << k;
  }
  // After 0.8 s without progress: straight back, away from the wall ahead (the way with more
  // room), for 0.6 s.
  for (int k = 8; k < 14; ++k) {
    const auto& c = commands[static_cast<std::size_t>(k)];
    EXPECT_NEAR(c.v, -0.3, 1e-12) << "cycle " << k;
    EXPECT_EQ(c.omega, 0.0) << "cycle " << k;
  }
  EXPECT_NE(commands[14].v, -0.3);  // planning again
  EXPECT_GT(left_after, 0.0);
  EXPECT_LT(left_after, 4.0);
}

TEST(LeavePenaltyArea, ABackOffThatGotNowhereIsTriedTheOtherWayNext) {
  // From a match: by the end wall with a corner 2 cm from it, the ball against its front and
  // rushers beyond. Each back-off went the same way, into the wall, six times in 5 s. Here
  // the robot is held where it is throughout: the back-offs alternate.
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "LeavePenaltyArea");
  give_role(skill, Role::active);
  const Pose2D pose{-4.177, 1.747, -0.917};
  const std::vector<csf::skills::test::Robot> mates{
      {{-4.101, 0.883, -0.234}, 1}, {{-1.606, 0.563, 2.695}, 2}, {{-2.703, 0.387, 2.297}, 3}};
  const std::vector<Pose2D> rushers{{-3.799, 2.006, -2.476},
                                    {-3.063, 1.830, -2.476},
                                    {-3.527, 1.661, -2.476},
                                    {-3.335, 2.176, -2.476}};
  std::vector<double> back_offs;  // the speed of each back-off, in order
  double last = 0.0;
  for (int k = 0; k < 80; ++k) {
    skill.put(world_of(pose, 4, mates, rushers, Eigen::Vector2d(-3.962, 1.473)));
    skill.tick();
    const MotionCommand c = skill.get<MotionCommand>();
    const bool backing = c.omega == 0.0 && std::abs(std::abs(c.v) - 0.3) < 1e-12;
    if (backing && c.v != last) back_offs.push_back(c.v);
    last = backing ? c.v : 0.0;
  }
  ASSERT_GE(back_offs.size(), 3u);
  for (std::size_t i = 1; i < back_offs.size(); ++i) {
    EXPECT_EQ(back_offs[i], -back_offs[i - 1]) << "back-off " << i;
  }
}

TEST(LeavePenaltyArea, PinnedWithATeammateBehindItDrivesForwards) {
  // Facing -y near the own goal line, a teammate touching it from behind: backing off would
  // push into the teammate, so it drives forwards, where there is room.
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "LeavePenaltyArea");
  give_role(skill, Role::active);
  const Pose2D pose{-3.95, 1.45, -1.6};
  const std::vector<csf::skills::test::Robot> mates{{{-3.97, 1.95, 3.0}, 3}};
  std::vector<MotionCommand> commands;
  for (int k = 0; k < 12; ++k) {  // pinned throughout
    skill.put(world_of(pose, 2, mates));
    skill.tick();
    commands.push_back(skill.get<MotionCommand>());
  }
  EXPECT_NEAR(commands[8].v, 0.3, 1e-12);
  EXPECT_EQ(commands[8].omega, 0.0);
}

TEST(LeavePenaltyArea, PinnedWithItsBodyJustOverTheLineItTurnsOutAndHolds) {
  // On the front line of the own area facing -y, 5 degrees off: a corner is 1.4 cm in the area
  // (the referee's rectangle). Rushers all round keep it where it is. A 5-degree turn takes
  // the body out; a way round would first turn it in.
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "LeavePenaltyArea");
  give_role(skill, Role::active);
  const Pose2D pinned{-3.285, 0.91, -85.0 * kPi / 180.0};
  const std::vector<Pose2D> crowd{{-2.77, 1.05, kPi}, {-2.61, 0.64, kPi}, {-3.3, 0.4, kPi / 2}};
  const csf::skills::Body body;
  const csf::sim::Rect area = csf::sim::Field::rules_2001().penalty_area(End::own);
  ASSERT_TRUE(csf::skills::body_overlaps(pinned, body, area));
  MotionCommand c;
  for (int k = 0; k < 12; ++k) {  // pinned: commanded, it does not move
    skill.put(world_of(pinned, 2, {}, crowd));
    skill.tick();
    c = skill.get<MotionCommand>();
  }
  EXPECT_EQ(c.v, 0.0);  // the least motion out: a turn clockwise, to -90 degrees
  EXPECT_LT(c.omega, 0.0);
  const Pose2D turned{-3.285, 0.91, -kPi / 2};
  ASSERT_FALSE(csf::skills::body_overlaps(turned, body, area));
  for (int k = 0; k < 5; ++k) {  // out: it holds there
    skill.put(world_of(turned, 2, {}, crowd));
    skill.tick();
    EXPECT_EQ(skill.get<MotionCommand>().v, 0.0);
    EXPECT_EQ(skill.get<MotionCommand>().omega, 0.0);
  }
}

TEST(LeavePenaltyArea, PinnedByARusherPressedAgainstItsFrontItBacksAway) {
  // From a match: in the own area facing +x, a rusher pressed against its front (the circles
  // overlap), a teammate beside its back, rushers beyond. Pinned, it backs off: the teammate
  // is beside the way back, not on it, and the rusher it overlaps lies ahead, not behind.
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "LeavePenaltyArea");
  give_role(skill, Role::strategic);
  const Pose2D pose{-3.815, 1.648, 0.036};
  const std::vector<csf::skills::test::Robot> mates{
      {{-4.101, 0.685, -0.636}, 1}, {{-4.027, 2.154, -0.391}, 2}, {{-2.132, 0.437, 1.919}, 4}};
  const std::vector<Pose2D> rushers{{-3.351, 1.824, -3.108},
                                    {-2.894, 2.266, -3.116},
                                    {-2.880, 1.825, -3.113},
                                    {-3.368, 2.270, -3.141}};
  std::vector<MotionCommand> commands;
  for (int k = 0; k < 12; ++k) {  // pinned throughout
    skill.put(world_of(pose, 3, mates, rushers));
    skill.tick();
    commands.push_back(skill.get<MotionCommand>());
  }
  EXPECT_NEAR(commands[8].v, -0.3, 1e-12);
  EXPECT_EQ(commands[8].omega, 0.0);
}

TEST(LeavePenaltyArea, AStepOutThatGetsNowhereGivesWayToTheOtherKind) {
  // From a match: facing +x with its back corner 1.3 cm in the own area, a teammate 2 cm in
  // front of it. The quickest step out, a turn of a few degrees, swings a front corner into
  // the teammate and gets nowhere; a move forwards of 1.3 cm does it. In this test the robot
  // cannot turn at all.
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "LeavePenaltyArea");
  give_role(skill, Role::active);
  Pose2D pose{-3.268, 1.195, 0.085};
  const std::vector<csf::skills::test::Robot> mates{
      {{-4.106, 0.849, -1.475}, 1}, {{-0.702, 0.639, 2.819}, 3}, {{-2.810, 1.285, 1.723}, 4}};
  const std::vector<Pose2D> rushers{{-3.780, 2.124, -3.120},
                                    {-3.311, 2.086, -3.126},
                                    {-4.251, 2.191, -3.116},
                                    {-4.250, 1.751, -3.118}};
  const csf::skills::Body body;
  const csf::sim::Rect area = csf::sim::Field::rules_2001().penalty_area(End::own);
  ASSERT_TRUE(csf::skills::body_overlaps(pose, body, area));
  bool turned_first = false;
  int out_after = -1;
  for (int k = 0; k < 40; ++k) {
    skill.put(world_of(pose, 2, mates, rushers));
    skill.tick();
    MotionCommand c = skill.get<MotionCommand>();
    if (k == 8) turned_first = c.v == 0.0 && c.omega != 0.0;  // the first step: a turn
    c.omega = 0.0;                                            // it cannot turn
    c.v = std::min(c.v, 0.02 / kPeriod);  // nor move more than 2 cm forwards: the teammate
    pose = drive(pose, c, kPeriod);
    if (out_after < 0 && !csf::skills::body_overlaps(pose, body, area)) out_after = k;
  }
  EXPECT_TRUE(turned_first);
  EXPECT_GT(out_after, 8);
  EXPECT_LT(out_after, 25);  // the turn given up after 0.8 s without progress
  EXPECT_FALSE(csf::skills::body_overlaps(pose, body, area));  // and it holds there
}

TEST(LeavePenaltyArea, WhenNeitherKindOfStepGetsOutItGivesUpSteppingAndDrivesTheOtherWay) {
  // From a match: a back corner of the body just in the own area by its corner, rushers pressed
  // against its back and its side. Every step out (a turn, or backing a few centimetres) gets
  // nowhere; it backed into the rusher for 5 s until the referee counted 10 s. In this test
  // the robot can neither turn nor back; forwards the way is free.
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "LeavePenaltyArea");
  give_role(skill, Role::active);
  Pose2D pose{-3.702, -1.738, 0.625};
  const std::vector<csf::skills::test::Robot> mates{
      {{-4.094, -0.682, -0.805}, 1}, {{-2.157, -0.240, -3.032}, 2}, {{-2.394, -1.326, -1.258}, 4}};
  const std::vector<Pose2D> rushers{{-3.818, -2.270, 3.139},
                                    {-4.191, -1.510, 2.724},
                                    {-3.349, -2.270, 3.140},
                                    {-4.271, -2.036, 1.565}};
  const csf::skills::Body body;
  const csf::sim::Rect area = csf::sim::Field::rules_2001().penalty_area(End::own);
  ASSERT_TRUE(csf::skills::body_overlaps(pose, body, area));
  std::vector<MotionCommand> commands;
  int out_after = -1;
  for (int k = 0; k < 80; ++k) {
    skill.put(world_of(pose, 3, mates, rushers));
    skill.tick();
    MotionCommand c = skill.get<MotionCommand>();
    commands.push_back(c);
    c.omega = 0.0;             // it cannot turn
    c.v = std::max(c.v, 0.0);  // nor back
    pose = drive(pose, c, kPeriod);
    if (out_after < 0 && !csf::skills::body_overlaps(pose, body, area)) out_after = k;
  }
  // Pinned while turning to a line out (0.8 s), it steps back (0.8 s), then gives up
  // stepping and drives forwards, the way with room.
  EXPECT_LT(commands[10].v, 0.0);
  EXPECT_GT(commands[17].v, 0.0);
  EXPECT_GT(out_after, 17);
  EXPECT_FALSE(csf::skills::body_overlaps(pose, body, area));  // out, and it stays out
}

// Whether the body of a robot at `pose` is within the playing area (not into a wall).
bool body_on_field(const Pose2D& pose) {
  const csf::sim::Rect playing = csf::sim::Field::rules_2001().playing_area();
  for (const Eigen::Vector2d& corner : csf::skills::body_corners(pose, csf::skills::Body{})) {
    if (!playing.contains(corner)) return false;
  }
  return true;
}

TEST(LeavePenaltyArea, InTheCornerByTheGoalLineItTurnsAlongTheWallAndBacksOut) {
  // From a match: in the opponent area by the goal line, a rear corner 2 cm from the end wall,
  // facing into the area; the ball in the goal, rushers in front. The way out is along the
  // wall (-y): a line that passes 9 cm from the wall, which its circle would not. It stood 5 s,
  // turning into the wall and backing against it. Here the wall stops it as in the simulator.
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "LeavePenaltyArea");
  give_role(skill, Role::active);
  Pose2D pose{4.200, -1.284, 1.971};
  const std::vector<csf::skills::test::Robot> mates{
      {{-4.105, -0.048, -1.571}, 1}, {{1.425, -0.333, -0.200}, 3}, {{3.102, 0.067, 0.744}, 4}};
  const std::vector<Pose2D> rushers{{3.214, -0.638, -0.565},
                                    {3.824, -0.714, -1.866},
                                    {4.327, -0.516, -1.538},
                                    {4.765, -0.519, 1.594}};
  ASSERT_TRUE(body_on_field(pose));
  const csf::skills::Body body;
  const csf::sim::Rect area = csf::sim::Field::rules_2001().penalty_area(End::opponent);
  int out_after = -1;
  for (int k = 0; k < 40; ++k) {
    skill.put(world_of(pose, 2, mates, rushers, Eigen::Vector2d(4.52, -0.885)));
    skill.tick();
    const Pose2D next = drive(pose, skill.get<MotionCommand>(), kPeriod);
    if (body_on_field(next)) pose = next;  // else the wall stops it
    if (out_after < 0 && !csf::skills::body_overlaps(pose, body, area)) out_after = k;
  }
  EXPECT_GT(out_after, 0);
  EXPECT_LT(out_after, 30);  // out within 3 s
  EXPECT_LT(pose.y, -1.5);   // along the wall, through the side of the area
}

// Distance from `p` to the body of a robot at `pose` (0 inside).
double distance_to_body(const Pose2D& pose, const Eigen::Vector2d& p) {
  const csf::skills::Body body;
  const Eigen::Vector2d d = p - pose.position();
  const double along = d.x() * std::cos(pose.theta) + d.y() * std::sin(pose.theta);
  const double beside = -d.x() * std::sin(pose.theta) + d.y() * std::cos(pose.theta);
  return std::hypot(std::max(0.0, std::abs(along) - body.length / 2),
                    std::max(0.0, std::abs(beside) - body.width / 2));
}

TEST(LeavePenaltyArea, InACrowdItTurnsToAStraightLineOutAndDrivesIt) {
  // From a match: 10 cm in the own area, four rushers 0.51-0.76 m round it, its keeper behind.
  // The planner drops the robots whose circles overlap its own and plans through them; it
  // pushed against them for 7 s. A straight line out with room for its body is there: turn on
  // the spot, then back along it.
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "LeavePenaltyArea");
  give_role(skill, Role::active);
  Pose2D pose{-3.365, 1.247, -1.949};
  const std::vector<csf::skills::test::Robot> mates{
      {{-4.113, 0.668, -1.571}, 1}, {{-1.727, 0.235, 2.918}, 2}, {{-2.841, 0.396, 2.369}, 4}};
  const std::vector<Pose2D> rushers{{-2.997, 0.889, -2.334},
                                    {-3.736, 1.707, -2.288},
                                    {-3.327, 0.553, -2.323},
                                    {-4.108, 1.409, -2.287}};
  std::vector<Eigen::Vector2d> others;
  for (const auto& m : mates) others.push_back(m.pose.position());
  for (const auto& r : rushers) others.push_back(r.position());
  std::vector<double> nearest;
  for (const auto& o : others) nearest.push_back(distance_to_body(pose, o));
  const csf::sim::Field field = csf::sim::Field::rules_2001();
  double left_after = -1.0;
  int announced = 0;
  for (int k = 0; k < 30; ++k) {
    skill.put(world_of(pose, 3, mates, rushers));
    skill.tick();
    if (!skill.get<SkillOutbox>().messages.empty()) ++announced;
    const MotionCommand c = skill.get<MotionCommand>();
    // In the area: turning on the spot, or driving with at most the small correction of a
    // straight line (out, it drives on to its exit point clear by the margin).
    if (in_area(field, End::own, pose)) {
      EXPECT_TRUE(c.v == 0.0 || std::abs(c.omega) <= 0.45) << "cycle " << k;
    }
    pose = drive(pose, c, kPeriod);
    for (std::size_t i = 0; i < others.size(); ++i) {
      nearest[i] = std::min(nearest[i], distance_to_body(pose, others[i]));
    }
    if (left_after < 0 && !in_area(field, End::own, pose)) left_after = (k + 1) * kPeriod;
  }
  EXPECT_GT(left_after, 0.0);
  EXPECT_LT(left_after, 2.0);
  EXPECT_FALSE(in_area(field, End::own, pose));
  EXPECT_GT(announced, 5);  // the line, announced as its path
  // It drove into no one: every robot stays at least its circle (0.31 m) from the body, or as
  // far as it was at the start if it was closer.
  for (std::size_t i = 0; i < others.size(); ++i) {
    const double start = distance_to_body({-3.365, 1.247, -1.949}, others[i]);
    EXPECT_GE(nearest[i], std::min(start, 0.31) - 0.01) << "robot " << i;
  }
}

TEST(LeavePenaltyArea, FacingTheGoalItBacksOutToAnExitBehindIt) {
  // Just inside the own area, facing the own goal: the way out is 0.6 m behind it. Pinned by
  // opponents a robot often cannot turn (match logs), so it backs out without turning round.
  const Leave run = leave({-3.6, 0.3, kPi}, End::own, {}, 40);
  expect_left(run, End::own, 1.5);
  EXPECT_GT(run.pose.x, -3.5);
  EXPECT_LT(std::abs(csf::model::normalize_angle(run.pose.theta - kPi)), 0.3);  // not turned
}

TEST(LeavePenaltyArea, WhenTheWayAlongItsAxisIsShortAndFreeItLeavesWithoutTurning) {
  // Just inside the own area, heading 29° off the way out: 0.41 m straight ahead its circle
  // is clear by the margin. Turning first to the nearest exit point costs time a pinned or
  // hurried robot does not have.
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "LeavePenaltyArea");
  give_role(skill, Role::active);
  const csf::sim::Field field = csf::sim::Field::rules_2001();
  Pose2D pose{-3.4, 0.5, 0.5};
  double left_after = -1.0;
  for (int k = 0; k < 20; ++k) {
    skill.put(world_of(pose, 2));
    skill.tick();
    const MotionCommand c = skill.get<MotionCommand>();
    EXPECT_EQ(c.omega, 0.0) << "cycle " << k;
    if (k == 0) {
      EXPECT_GT(c.v, 0.0);
      ASSERT_EQ(skill.get<SkillOutbox>().messages.size(), 1u);  // the straight way, announced
      ASSERT_TRUE(skill.get<SkillOutbox>().messages.front().path);
      EXPECT_EQ(skill.get<SkillOutbox>().messages.front().path->waypoints.size(), 2u);
    }
    pose = drive(pose, c, kPeriod);
    if (left_after < 0 && !in_area(field, End::own, pose)) left_after = (k + 1) * kPeriod;
  }
  EXPECT_GT(left_after, 0.0);
  EXPECT_LT(left_after, 1.0);
  EXPECT_NEAR(pose.theta, 0.5, 1e-9);                    // it never turned
  EXPECT_NEAR(gap_outside(End::own, pose), 0.15, 0.06);  // and stopped clear by the margin
  EXPECT_NEAR(pose.y, 0.5 + std::tan(0.5) * (pose.x + 3.4), 1e-6);  // on its axis
}

TEST(LeavePenaltyArea, ARobotOnItsAxisSendsItRoundInstead) {
  // The same start, an opponent standing where the straight way leads.
  const Leave run = leave({-3.4, 0.5, 0.5}, End::own, {{-2.75, 0.86, 0.0}}, 60);
  expect_left(run, End::own, 4.0);
  EXPECT_GT(run.closest_opponent, 0.61);  // the circles (0.3085 m) at most touch: no contact
}

TEST(LeavePenaltyArea, LeavesOnThe2002FieldToo) {
  const Leave run = leave({-4.1, 1.0, 0.0}, End::own, {}, 60, {{"field", "2002"}}, "2002");
  expect_left(run, End::own, 3.0);
}

TEST(LeavePenaltyArea, HonoursTheMargin) {
  const Leave run = leave({-4.2, 0.0, 0.0}, End::own, {}, 60, {{"margin", 0.5}});
  EXPECT_NEAR(gap_outside(End::own, run.pose), 0.5, 0.06);
}

TEST(LeavePenaltyArea, OutsideEveryAreaItStands) {
  const Leave run = leave({0.0, 0.0, 0.3}, End::own, {}, 10);
  EXPECT_LT(std::hypot(run.pose.x, run.pose.y), 1e-12);
  EXPECT_EQ(run.announced_cycles, 0);
}

TEST(LeavePenaltyArea, NotLocalizedItStops) {
  ComponentHarness skill(plugin().registry(), "LeavePenaltyArea");
  skill.put(RoleState{});
  skill.put(TeamPaths{});
  auto world = world_of({-4.0, 0.0, 0.0}, 2);
  world.localized = false;
  skill.put(world);
  EXPECT_NO_THROW(skill.tick(3));
  EXPECT_EQ(skill.get<MotionCommand>().v, 0.0);
  EXPECT_EQ(skill.get<MotionCommand>().omega, 0.0);
  EXPECT_TRUE(skill.get<SkillOutbox>().messages.empty());
}

TEST(LeavePenaltyArea, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "LeavePenaltyArea", {{"margin", -0.1}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "LeavePenaltyArea", {{"max_speed", 0.0}}),
               csf::Error);
}

}  // namespace
