// The rushers' controller (rushers.hpp).
#include "rushers.hpp"

#include <algorithm>
#include <cmath>

namespace csf::match {

std::vector<model::MotionCommand> rusher_commands(const sim::World& world,
                                                  const std::vector<int>& robots,
                                                  const RusherConfig& config) {
  const sim::BallState b = world.ball();
  const Eigen::Vector2d ball(b.x, b.y);
  const Eigen::Vector2d goal(-world.config().field.half_length(), 0.0);  // the one they attack
  const Eigen::Vector2d to_goal = (goal - ball).normalized();
  std::vector<model::MotionCommand> out;
  for (int r : robots) {
    const sim::RobotState s = world.robot(r);
    const Eigen::Vector2d p = s.pose.position();
    // The spot behind the ball, kept inside the field: a ball in a corner or at a wall has its
    // spot behind the wall, where no robot can stand; then the rusher goes straight at the ball
    // and knocks it out along the wall.
    const Eigen::Vector2d wanted = ball - config.behind_ball * to_goal;
    const double reach_x = world.config().field.half_length() - 0.3;
    const double reach_y = world.config().field.half_width() - 0.3;
    const Eigen::Vector2d spot(std::clamp(wanted.x(), -reach_x, reach_x),
                               std::clamp(wanted.y(), -reach_y, reach_y));
    const bool spot_unreachable = (spot - wanted).norm() > 0.1;
    // Behind the ball (on the far side from the goal) and roughly on the line: run through the
    // ball towards the goal. Otherwise run for the spot, swinging wide of the ball on the way.
    const Eigen::Vector2d from_ball = p - ball;
    const double along = from_ball.dot(to_goal);  // < 0: behind the ball
    const double lateral = std::abs(from_ball.x() * to_goal.y() - from_ball.y() * to_goal.x());
    Eigen::Vector2d target = spot;
    if ((along < 0.0 && lateral < 0.2) || spot_unreachable) {
      target = spot_unreachable ? ball + 0.5 * (ball - p).normalized() : ball + 0.5 * to_goal;
    } else if (along > -0.1 && from_ball.norm() < 0.6) {
      // On the wrong side and close: step sideways around the ball first.
      const Eigen::Vector2d side(-to_goal.y(), to_goal.x());
      const double sign = from_ball.dot(side) >= 0.0 ? 1.0 : -1.0;
      target = ball + sign * 0.6 * side - 0.2 * to_goal;
    }
    Eigen::Vector2d v = config.gain * (target - p);
    if (v.norm() > config.speed) v *= config.speed / v.norm();
    // Face the goal (the kicker is at the front).
    const double want = std::atan2(to_goal.y(), to_goal.x());
    const double heading_error = model::normalize_angle(want - s.pose.theta);
    model::MotionCommand c;
    const double cth = std::cos(s.pose.theta), sth = std::sin(s.pose.theta);
    c.v = cth * v.x() + sth * v.y();  // into the robot frame
    c.vy = -sth * v.x() + cth * v.y();
    c.omega = std::clamp(config.turn_gain * heading_error, -3.0, 3.0);
    const double goal_bearing =
        model::normalize_angle(std::atan2(goal.y() - p.y(), goal.x() - p.x()) - s.pose.theta);
    const Eigen::Vector2d local = s.pose.to_local(ball);
    const bool in_mouth = local.x() > 0.2 && local.x() < 0.42 && std::abs(local.y()) < 0.15;
    if (in_mouth && std::abs(goal_bearing) < config.kick_angle) c.kick = model::Kick::strong;
    out.push_back(c);
  }
  return out;
}

}  // namespace csf::match
