// Driving with the ball (csf/skills/ball_play/steering.hpp).
#include "csf/skills/ball_play/steering.hpp"

#include <algorithm>
#include <cmath>

#include "csf/skills/ball_play/field_lines.hpp"
#include "csf/skills/ball_play/situation.hpp"

namespace csf::skills::ball_play {

double BallKeeping::max_omega() const {
  return std::sqrt(hold_acceleration / ball_x);
}

double BallKeeping::pull(const model::MotionCommand& command, const model::MotionCommand& last,
                         double dt) const {
  const double braking = std::max(0.0, (last.v - command.v) / dt);
  return command.omega * command.omega * ball_x + braking;
}

model::MotionCommand BallKeeping::limit(model::MotionCommand command,
                                        const model::MotionCommand& last, double dt) const {
  // Braking is bounded on its own; the turn gets the rest of the pull the ball stands.
  const double braking = std::clamp((last.v - command.v) / dt, 0.0, hold_acceleration);
  if (command.v < last.v) command.v = last.v - braking * dt;
  const double omega_left = std::sqrt(std::max(0.0, hold_acceleration - braking) / ball_x);
  command.omega = std::clamp(command.omega, -omega_left, omega_left);
  return command;
}

double turn_rate(double heading_error, double max_omega, double gain) {
  return std::clamp(gain * heading_error, -max_omega, max_omega);
}

double room_ahead(const sim::Field& field, const Eigen::Vector2d& origin, double heading,
                  std::span<const fields::Disc> discs, double inflate, double range) {
  const fields::Segment way{origin, origin + range * unit(heading)};
  double room = range;
  for (const fields::Segment& line : border(field)) {
    if (auto d = fields::first_contact(way, line)) room = std::min(room, *d);
  }
  for (fields::Disc disc : discs) {
    disc.radius += inflate;
    if (auto d = fields::first_contact(way, disc)) room = std::min(room, *d);
  }
  return room;
}

}  // namespace csf::skills::ball_play
