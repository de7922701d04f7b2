// WaitForPass through the test kit: the spot sees the goal past the robots and has a free pass
// line; the supporter drives there on its path, faces the ball, then signals — every cycle, for
// at most max_wait.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <csf/error.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/role.hpp>
#include <csf/model/team_message.hpp>
#include <csf/skills/test/scripted_world.hpp>
#include <csf/testing/harness.hpp>

#include "pass_position.hpp"

namespace {

using csf::model::Pose2D;
using csf::skills::test::Robot;
using csf::skills::test::world_of;
using csf::testing::ComponentHarness;
namespace wfp = csf::skills::wait_for_pass;

const csf::testing::PluginUnderTest& plugin() {
  static const csf::testing::PluginUnderTest p(CSF_WAIT_FOR_PASS_PLUGIN);
  return p;
}

const csf::sim::Field kField = csf::sim::Field::rules_2001();

TEST(PassPosition, SeesTheGoalPastTheKeeperWithAFreePassLine) {
  // The keeper covers the left half of the goal; the ball owner stands at (0.7, 0).
  const std::vector<csf::fields::Disc> robots{{{4.2, 0.5}, 0.31}, {{0.7, 0.0}, 0.31}};
  const auto best = wfp::best_pass_position(kField, {1.0, -1.0}, {1.0, 0.0}, robots);
  ASSERT_TRUE(best.has_value());
  EXPECT_GT(best->free_goal_angle, 0.3);
  EXPECT_LT(best->point.x(), 4.5 - 1.2 + 1e-9);
  EXPECT_GT(best->point.x(), 4.5 - 2.5 - 1e-9);
  // Every candidate it could have taken scores no better.
  for (double d = 1.2; d <= 2.5; d += 0.25) {
    for (double y = -1.5; y <= 1.5; y += 0.25) {
      const auto c =
          wfp::evaluate_pass_position(kField, {4.5 - d, y}, {1.0, -1.0}, {1.0, 0.0}, robots);
      if (c) {
        EXPECT_LE(c->score, best->score + 1e-12);
      }
    }
  }
}

TEST(PassPosition, ABlockedPassLineOrAnOccupiedSpotIsNoSpot) {
  const std::vector<csf::fields::Disc> blocker{{{2.0, 0.0}, 0.31}};
  EXPECT_FALSE(wfp::evaluate_pass_position(kField, {3.0, 0.0}, {0, 0}, {1.0, 0.0}, blocker));
  const std::vector<csf::fields::Disc> occupant{{{3.0, 0.8}, 0.31}};
  EXPECT_FALSE(wfp::evaluate_pass_position(kField, {3.0, 1.0}, {0, 0}, {1.0, 0.0}, occupant));
  EXPECT_TRUE(wfp::evaluate_pass_position(kField, {3.0, -1.0}, {0, 0}, {1.0, 0.0}, occupant));
}

struct Waiting {
  Pose2D pose;
  int first_signal = -1;  // cycle of the first pass request
  int signals = 0;
  int last_signal = -1;
  Eigen::Vector2d spot = Eigen::Vector2d::Zero();
};

Waiting wait(int cycles, const csf::testing::ParameterList& parameters = {}) {
  csf::skills::test::seed();
  ComponentHarness skill(plugin().registry(), "WaitForPass", parameters);
  csf::model::RoleState role;
  role.role = csf::model::Role::support;
  skill.put(role);
  skill.put(csf::model::TeamPaths{});
  const Eigen::Vector2d ball{0.5, 0.0};
  Waiting w{{-1.0, -1.5, 0.0}};
  for (int k = 0; k < cycles; ++k) {
    skill.put(world_of(w.pose, 3, {Robot{{0.2, 0.0, 0.0}, 2}}, {{4.2, 0.5, 0.0}}, ball));
    skill.tick();
    for (const auto& m : skill.get<csf::model::SkillOutbox>().messages) {
      if (!m.pass_request) continue;
      if (w.first_signal < 0) w.first_signal = k;
      ++w.signals;
      w.last_signal = k;
      w.spot = m.pass_request->position;
    }
    w.pose = csf::skills::test::drive(w.pose, skill.get<csf::model::MotionCommand>(), 0.1);
  }
  return w;
}

TEST(WaitForPass, DrivesToTheSpotFacesTheBallThenSignals) {
  const Waiting w = wait(120);
  ASSERT_GE(w.first_signal, 0);
  EXPECT_GT(w.first_signal, 10);  // not before it got there (about 4 m away)
  EXPECT_LT((w.pose.position() - w.spot).norm(), 0.3);
  const double to_ball = std::atan2(0.0 - w.pose.y, 0.5 - w.pose.x);
  EXPECT_LT(std::abs(csf::model::normalize_angle(to_ball - w.pose.theta)), 0.15);
  EXPECT_GT(w.spot.x(), 1.9);
}

TEST(WaitForPass, StopsSignallingAfterMaxWait) {
  const Waiting w = wait(150, {{"max_wait", 2.0}});
  ASSERT_GE(w.first_signal, 0);
  // Signals every cycle for about max_wait (± a cycle), then no more.
  EXPECT_NEAR(w.signals, 21, 1);
  EXPECT_EQ(w.last_signal - w.first_signal + 1, w.signals);
  EXPECT_LT(w.last_signal, 149);
}

TEST(WaitForPass, WithoutABallItStandsAndSaysNothing) {
  ComponentHarness skill(plugin().registry(), "WaitForPass");
  skill.put(csf::model::RoleState{});
  skill.put(csf::model::TeamPaths{});
  skill.put(world_of({0.0, 0.0, 0.0}, 3));
  skill.tick(5);
  EXPECT_DOUBLE_EQ(skill.get<csf::model::MotionCommand>().v, 0.0);
  EXPECT_TRUE(skill.get<csf::model::SkillOutbox>().messages.empty());
}

TEST(WaitForPass, RefusesParametersOutOfRange) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "WaitForPass", {{"max_wait", 0.0}}),
               csf::Error);
}

}  // namespace
