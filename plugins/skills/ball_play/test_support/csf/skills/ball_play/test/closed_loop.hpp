#pragma once
// A skill with the ball in a closed kinematic loop through the test kit: every cycle the world
// model is built from the robot's pose, the scripted ball and the standing robots, the skill
// ticks, the robot moves by its command (csf::skills::test::drive) and the ball follows
// (ScriptedBall). The commands, poses and kicks are kept for the assertions.
#include <functional>
#include <optional>
#include <vector>

#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/skills/test/scripted_world.hpp>
#include <csf/testing/harness.hpp>

#include "csf/skills/ball_play/test/scripted_ball.hpp"

namespace csf::skills::ball_play::test {

inline constexpr double kPeriod = 0.1;  // s, the harness's default cycle

struct ClosedLoop {
  ClosedLoop(csf::testing::ComponentHarness& harness, model::Pose2D start,
             std::optional<ScriptedBall> scripted_ball = std::nullopt,
             std::vector<model::Pose2D> standing_opponents = {})
      : skill(harness),
        pose(start),
        ball(std::move(scripted_ball)),
        opponents(std::move(standing_opponents)) {}

  csf::testing::ComponentHarness& skill;
  model::Pose2D pose;
  std::optional<ScriptedBall> ball;  // nullopt: no ball in the world model
  std::vector<model::Pose2D> opponents;
  std::vector<csf::skills::test::Robot> teammates;
  std::uint8_t number = 2;
  // Called before every cycle (k, this loop), e.g. to move an opponent.
  std::function<void(int, ClosedLoop&)> script;

  std::vector<model::MotionCommand> commands;
  std::vector<model::Pose2D> poses;  // before each command
  model::MotionCommand last;

  model::WorldModel world() const {
    std::optional<Eigen::Vector2d> b;
    if (ball) b = ball->position();
    model::WorldModel w = csf::skills::test::world_of(pose, number, teammates, opponents, b);
    w.self.state(3) = last.v;  // the motion estimate: what the robot was last told
    w.self.state(4) = last.omega;
    return w;
  }

  /// Runs `cycles` cycles, or until the first kick if `until_kick`.
  void run(int cycles, bool until_kick = false) {
    for (int k = 0; k < cycles; ++k) {
      if (script) script(k, *this);
      skill.put(world());
      skill.tick();
      last = skill.get<model::MotionCommand>();
      commands.push_back(last);
      poses.push_back(pose);
      const model::Pose2D before = pose;
      pose = csf::skills::test::drive(pose, last, kPeriod);
      if (ball) ball->step(before, pose, last, kPeriod, k);
      if (until_kick && ball && !ball->kicks().empty()) return;
    }
  }

  std::size_t kicks() const { return ball ? ball->kicks().size() : 0; }
};

}  // namespace csf::skills::ball_play::test
