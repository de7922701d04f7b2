#pragma once
// What the motor controller makes of a motion command: the velocity the drive actually runs
// during one physics step, given the velocity it has now. Saturates at the speed limits and
// ramps at the acceleration limits. Pure, so the limits can be tested without physics.
#include <csf/model/geometry.hpp>
#include <csf/model/motion.hpp>

#include "csf/sim/config.hpp"

namespace csf::sim {

/// `current` and the result are in the robot frame (vx along the heading, vy to the left).
/// Differential drive: vy is always 0 (wheels do not slip sideways) and command.vy is ignored.
/// Omnidirectional: the translational limits apply to the vector (vx, vy).
csf::model::Velocity2D drive_step(Drive drive, const DriveLimits& limits,
                                  const csf::model::Velocity2D& current,
                                  const csf::model::MotionCommand& command, double dt);

}  // namespace csf::sim
