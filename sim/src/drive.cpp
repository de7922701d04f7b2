// Speed saturation and acceleration ramps of the drive (see drive.hpp).
#include "csf/sim/drive.hpp"

#include <algorithm>
#include <cmath>

namespace csf::sim {
namespace {

// Moves `from` towards `to` by at most `max_delta`.
double approach(double from, double to, double max_delta) {
  return from + std::clamp(to - from, -max_delta, max_delta);
}

}  // namespace

csf::model::Velocity2D drive_step(Drive drive, const DriveLimits& limits,
                                  const csf::model::Velocity2D& current,
                                  const csf::model::MotionCommand& command, double dt) {
  csf::model::Velocity2D out;
  out.omega =
      approach(current.omega, std::clamp(command.omega, -limits.max_omega, limits.max_omega),
               limits.max_angular_acceleration * dt);
  const double max_dv = limits.max_acceleration * dt;
  if (drive == Drive::differential) {
    out.vx =
        approach(current.vx, std::clamp(command.v, -limits.max_speed, limits.max_speed), max_dv);
    out.vy = 0.0;
    return out;
  }
  // Omnidirectional: saturate the commanded vector, then ramp the vector difference.
  double tx = command.v, ty = command.vy;
  const double speed = std::hypot(tx, ty);
  if (speed > limits.max_speed) {
    tx *= limits.max_speed / speed;
    ty *= limits.max_speed / speed;
  }
  double dx = tx - current.vx, dy = ty - current.vy;
  const double dv = std::hypot(dx, dy);
  if (dv > max_dv) {
    dx *= max_dv / dv;
    dy *= max_dv / dv;
  }
  out.vx = current.vx + dx;
  out.vy = current.vy + dy;
  return out;
}

}  // namespace csf::sim
