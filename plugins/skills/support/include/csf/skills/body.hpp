#pragma once
// The robot's body as the skills need it: where the kicking plate and the flippers' mouth are,
// and when the ball counts as between the flippers. The figures are the simulator's defaults
// (csf::sim::RobotConfig, FlipperConfig, BallConfig: a Pioneer 1 with its kicker, a size-5
// ball); a skill, the propositions and the simulator must agree on them.
#include <Eigen/Core>
#include <cmath>

#include <csf/model/geometry.hpp>

namespace csf::skills {

struct Body {
  double length = 0.45;          // m, along the heading, plate included
  double width = 0.42;           // m
  double mouth_width = 0.30;     // m, between the flippers' inner faces
  double flipper_length = 0.15;  // m, in front of the plate
  double capture_depth = 0.15;   // m, a ball centre this far in front of the plate is held
  double ball_radius = 0.11;     // m

  /// The plate's distance in front of the body centre.
  double plate_x() const { return length / 2; }
  /// Where a ball resting against the plate has its centre, in front of the body centre.
  double ball_rest_x() const { return plate_x() + ball_radius; }
  /// How far sideways the ball centre may be and still be in the mouth (as the simulator
  /// counts it: the centre within the mouth's width).
  double mouth_half_width() const { return mouth_width / 2; }
  /// The radius of the body's circumscribed circle.
  double radius() const { return std::hypot(length / 2, width / 2); }
};

/// The ball (field frame) in the robot's frame: x ahead, y to the left.
inline Eigen::Vector2d in_robot_frame(const model::Pose2D& robot, const Eigen::Vector2d& p) {
  return robot.to_local(p);
}

/// Whether the ball centre is between the flippers: in front of the plate, no farther than the
/// capture depth (plus `tolerance`), and within the mouth.
inline bool ball_in_mouth(const Body& body, const model::Pose2D& robot, const Eigen::Vector2d& ball,
                          double tolerance = 0.0) {
  const Eigen::Vector2d b = in_robot_frame(robot, ball);
  return b.x() >= body.plate_x() - tolerance &&
         b.x() <= body.plate_x() + body.capture_depth + tolerance &&
         std::abs(b.y()) <= body.mouth_half_width() + tolerance;
}

}  // namespace csf::skills
