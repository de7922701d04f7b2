#pragma once
// The line GoToBall approaches the ball on: from the opponent goal centre through the ball and
// on behind it. Distances "behind" are measured from the ball centre away from the goal.
#include <Eigen/Core>
#include <cmath>

namespace csf::skills::go_to_ball {

class ApproachLine {
 public:
  ApproachLine(const Eigen::Vector2d& ball, const Eigen::Vector2d& goal_centre) : ball_(ball) {
    const Eigen::Vector2d to_goal = goal_centre - ball;
    // A ball on the goal centre has no line: approach it from the field side (−x).
    towards_goal_ = to_goal.norm() > 1e-6 ? to_goal.normalized() : Eigen::Vector2d{1.0, 0.0};
  }

  const Eigen::Vector2d& ball() const { return ball_; }
  /// The point `distance` behind the ball.
  Eigen::Vector2d spot(double distance) const { return ball_ - distance * towards_goal_; }
  /// The heading along the line, towards the ball and the goal.
  double heading() const { return std::atan2(towards_goal_.y(), towards_goal_.x()); }
  /// How far `p` is behind the ball along the line (negative: in front of it).
  double behind(const Eigen::Vector2d& p) const { return -(p - ball_).dot(towards_goal_); }
  /// How far `p` is off the line, either side.
  double off_line(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - ball_;
    return std::abs(d.x() * towards_goal_.y() - d.y() * towards_goal_.x());
  }

  /// Whether `p` is on the last straight stretch, between the spot (`spot_distance`) and the
  /// staging point (`staging_distance`) with some slack. With hysteresis: once inside
  /// (`was_inside`), it takes a larger deviation to leave, so that a robot a centimetre off the
  /// line does not switch back and forth between the two targets.
  bool in_corridor(const Eigen::Vector2d& p, double spot_distance, double staging_distance,
                   bool was_inside) const {
    const double width = was_inside ? kLeaveOffLine : kEnterOffLine;
    const double slack = was_inside ? kLeaveSlack : kEnterSlack;
    const double b = behind(p);
    return off_line(p) <= width && b >= spot_distance - slack && b <= staging_distance + slack;
  }

 private:
  static constexpr double kEnterOffLine = 0.08;  // m
  static constexpr double kLeaveOffLine = 0.15;  // m
  static constexpr double kEnterSlack = 0.1;     // m, along the line
  static constexpr double kLeaveSlack = 0.3;     // m

  Eigen::Vector2d ball_;
  Eigen::Vector2d towards_goal_;
};

}  // namespace csf::skills::go_to_ball
