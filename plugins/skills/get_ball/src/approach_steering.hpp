#pragma once
// GetBall's steering law, apart from the plugin so that it reads as one piece: aim at the ball,
// bend the aim around robots close to the way there (a tangential field: around, not just away,
// so a robot straight ahead is not a dead end), slow down near the ball, and back off straight
// before turning when the ball is so close that a turning corner would hit it.
#include <Eigen/Core>
#include <vector>

#include <csf/model/geometry.hpp>
#include <csf/model/motion.hpp>
#include <csf/skills/body.hpp>

namespace csf::skills::get_ball {

struct SteeringConfig {
  double approach_speed = 0.6;  // m/s, far from the ball
  double avoid_distance = 0.5;  // m, clearance (between robot circles) below which a robot bends
                                // the aim
  double robot_radius = 0.31;   // m, of every robot, this one included
  double max_omega = 3.0;       // rad/s
  double turn_gain = 3.0;       // 1/s, ω = gain · heading error
  Body body;
};

/// The command for this cycle (flippers open; the plugin closes them once the ball is held).
/// `robots` are the other robots' centres, field frame.
model::MotionCommand steer(const SteeringConfig& config, const model::Pose2D& pose,
                           const Eigen::Vector2d& ball, const std::vector<Eigen::Vector2d>& robots);

}  // namespace csf::skills::get_ball
