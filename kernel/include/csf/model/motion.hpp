#pragma once
// What a skill produces every cycle and the actuators execute. The default value stops the
// robot: it is what the player writes when no skill is running or a skill failed.
#include <cstdint>
#include <string>

#include "csf/representation.hpp"

namespace csf::model {

enum class Kick : std::uint8_t { none, normal, strong };
enum class Flippers : std::uint8_t { open, closed };

struct MotionCommand {
  double v = 0.0;      // m/s, translational, along the heading
  double vy = 0.0;     // m/s, sideways (omnidirectional robots only)
  double omega = 0.0;  // rad/s
  Kick kick = Kick::none;
  Flippers flippers = Flippers::open;
};

/// The command the actuators executed in the last cycle (written by the host, or a robot's
/// motor driver, before the cycle): what stall detection compares the robot's motion with.
struct AppliedCommand {
  MotionCommand command;
};

/// Which skill the player runs this cycle (written by action selection, or by a host).
struct SkillSelection {
  std::string skill;  // a skill name of the player's setup; empty: none
};

}  // namespace csf::model

CSF_REPRESENTATION(csf::model::MotionCommand, "csf.model.MotionCommand");
CSF_REPRESENTATION(csf::model::SkillSelection, "csf.model.SkillSelection");
CSF_REPRESENTATION(csf::model::AppliedCommand, "csf.model.AppliedCommand");
