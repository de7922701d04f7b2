// The world model as the ball skills read it (csf/skills/ball_play/situation.hpp).
#include "csf/skills/ball_play/situation.hpp"

#include <cmath>

namespace csf::skills::ball_play {

std::vector<fields::Disc> Situation::robots() const {
  return robots_except(0);
}

std::vector<fields::Disc> Situation::robots_except(std::uint8_t skip) const {
  std::vector<fields::Disc> out = opponents;
  for (const Teammate& t : teammates) {
    if (skip == 0 || t.number != skip) out.push_back(t.disc);
  }
  return out;
}

Eigen::Vector2d Situation::ball_or_mouth(const Body& body) const {
  if (ball) return *ball;
  return (self * model::Pose2D{body.ball_rest_x(), 0.0, 0.0}).position();
}

Situation situation_of(const model::WorldModel& world, const Body& body) {
  Situation s;
  s.self = world.self.pose();
  s.number = world.self.player;
  if (world.ball) {
    s.ball = world.ball->track.position();
    s.held = ball_in_mouth(body, s.self, *s.ball, kHoldTolerance);
  }
  for (const auto& o : world.opponents) s.opponents.push_back({o.track.position(), kRobotRadius});
  for (const auto& t : world.teammates) {
    if (t.track.player == s.number && s.number != 0) continue;  // itself, relayed back
    s.teammates.push_back({t.track.player, {t.track.position(), kRobotRadius}});
  }
  return s;
}

model::MotionCommand current_motion(const model::WorldModel& world) {
  model::MotionCommand command;
  command.v = world.self.state(3);
  command.omega = world.self.state(4);
  return command;
}

double bearing(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return std::atan2(d.y(), d.x());
}

Eigen::Vector2d unit(double heading) {
  return {std::cos(heading), std::sin(heading)};
}

}  // namespace csf::skills::ball_play
