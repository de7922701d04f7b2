// Unit tests of the GoToPose skill through the csf test kit: the plugin is loaded from its file,
// the skill runs on a scripted world whose robot follows the commands (unicycle kinematics).
#include <gtest/gtest.h>
#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/testing/harness.hpp>

#include <cmath>
#include <numbers>

namespace {

using csf::model::MotionCommand;
using csf::model::Pose2D;
using csf::model::WorldModel;
using csf::testing::ComponentHarness;
using csf::testing::PluginUnderTest;

const PluginUnderTest& plugin() {
  static const PluginUnderTest loaded(HELLO_SKILL_PLUGIN);
  return loaded;
}

WorldModel world_at(const Pose2D& pose) {
  WorldModel world;
  world.self.state << pose.x, pose.y, pose.theta, 0.0, 0.0;
  world.localized = true;
  return world;
}

// Drives the robot with the skill's commands until it stops or `cycles` run out.
Pose2D drive(ComponentHarness& skill, Pose2D pose, int cycles) {
  const double dt = csf::seconds(skill.period());
  for (int i = 0; i < cycles; ++i) {
    skill.put(world_at(pose));
    skill.tick();
    const auto& command = skill.get<MotionCommand>();
    if (command.v == 0.0 && command.omega == 0.0) break;
    pose.x += command.v * std::cos(pose.theta) * dt;
    pose.y += command.v * std::sin(pose.theta) * dt;
    pose.theta = csf::model::normalize_angle(pose.theta + command.omega * dt);
  }
  return pose;
}

TEST(HelloSkillPlugin, DescriptorNamesThePluginAndItsSkill) {
  EXPECT_EQ(plugin().plugin().name, "hello_skill");
  EXPECT_EQ(plugin().plugin().version, "0.1.0");
  ASSERT_TRUE(plugin().has_component("GoToPose"));
  const auto& spec = plugin().spec("GoToPose");
  EXPECT_EQ(spec.kind(), csf::ComponentKind::skill);
  ASSERT_NE(spec.find_parameter("k_rho"), nullptr);
  EXPECT_EQ(spec.find_parameter("k_rho")->unit, "1/s");
}

TEST(GoToPose, DrivesStraightAheadAtTheGainTimesDistanceClampedToMaxSpeed) {
  ComponentHarness skill(plugin().registry(), "GoToPose",
                         {{"target_x", 2.0}, {"k_rho", 0.4}, {"max_speed", 0.5}});
  skill.put(world_at({0.0, 0.0, 0.0}));
  skill.tick();
  ASSERT_TRUE(skill.provided<MotionCommand>());
  EXPECT_NEAR(skill.get<MotionCommand>().v, 0.5, 1e-12);  // 0.4 * 2 = 0.8, clamped
  EXPECT_NEAR(skill.get<MotionCommand>().omega, 0.0, 1e-12);

  skill.put(world_at({1.0, 0.0, 0.0}));
  skill.tick();
  EXPECT_NEAR(skill.get<MotionCommand>().v, 0.4, 1e-12);  // 0.4 * 1
}

TEST(GoToPose, TurnsTowardsATargetToTheLeft) {
  ComponentHarness skill(plugin().registry(), "GoToPose", {{"target_x", 1.0}, {"target_y", 1.0}});
  skill.put(world_at({0.0, 0.0, 0.0}));
  skill.tick();
  EXPECT_GT(skill.get<MotionCommand>().omega, 0.0);
  EXPECT_GT(skill.get<MotionCommand>().v, 0.0);
}

TEST(GoToPose, BacksUpToATargetBehindWhenAllowed) {
  ComponentHarness reverse(plugin().registry(), "GoToPose", {{"target_x", -1.0}});
  reverse.put(world_at({0.0, 0.0, 0.0}));
  reverse.tick();
  EXPECT_LT(reverse.get<MotionCommand>().v, 0.0);

  ComponentHarness forward_only(plugin().registry(), "GoToPose",
                                {{"target_x", -1.0}, {"allow_reverse", false}});
  forward_only.put(world_at({0.0, 0.0, 0.0}));
  forward_only.tick();
  EXPECT_GE(forward_only.get<MotionCommand>().v, 0.0);
  EXPECT_NE(forward_only.get<MotionCommand>().omega, 0.0);
}

TEST(GoToPose, ReachesTargetPoseWithinTolerance) {
  const double target_theta = std::numbers::pi / 2;
  ComponentHarness skill(plugin().registry(), "GoToPose",
                         {{"target_x", 2.0},
                          {"target_y", 1.0},
                          {"target_theta", target_theta},
                          {"position_tolerance", 0.05},
                          {"angle_tolerance", 0.05}});
  const Pose2D end = drive(skill, {-1.0, -1.0, 0.0}, 600);
  EXPECT_LT(std::hypot(end.x - 2.0, end.y - 1.0), 0.05);
  EXPECT_LT(std::abs(csf::model::normalize_angle(end.theta - target_theta)), 0.05);
  // Arrived: the skill commands a stop.
  EXPECT_EQ(skill.get<MotionCommand>().v, 0.0);
  EXPECT_EQ(skill.get<MotionCommand>().omega, 0.0);
}

TEST(GoToPose, StaysWithinSpeedLimits) {
  ComponentHarness skill(
      plugin().registry(), "GoToPose",
      {{"target_x", 4.0}, {"target_y", -3.0}, {"max_speed", 0.3}, {"max_turn_rate", 0.5}});
  skill.put(world_at({0.0, 0.0, 3.0}));
  for (int i = 0; i < 5; ++i) {
    skill.tick();
    EXPECT_LE(std::abs(skill.get<MotionCommand>().v), 0.3 + 1e-12);
    EXPECT_LE(std::abs(skill.get<MotionCommand>().omega), 0.5 + 1e-12);
  }
}

TEST(GoToPose, RejectsParametersOutOfRangeOrOfTheWrongType) {
  try {
    ComponentHarness skill(plugin().registry(), "GoToPose", {{"k_rho", 50.0}});
    FAIL() << "k_rho = 50 should be refused";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::parameter_range);
    EXPECT_NE(std::string(e.what()).find("GoToPose: parameter 'k_rho' = 50 is out of range"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("[0.01, 10]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ComponentHarness(plugin().registry(), "GoToPose", {{"allow_reverse", 1.0}}),
               csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "GoToPose", {{"k_roh", 1.0}}), csf::Error);
}

}  // namespace
