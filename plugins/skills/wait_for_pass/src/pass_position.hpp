#pragma once
// Where a supporter waits for a pass (paper V-B, WaitForPass: "a position from where it should
// be able to score a goal directly"): the point of a grid in front of the opponent goal that
// sees the widest free part of the goal past the robots, with a free line for the pass from the
// ball, not too far from where the player stands.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include <csf/fields/geometry.hpp>
#include <csf/sim/field.hpp>

namespace csf::skills::wait_for_pass {

struct PassPositionConfig {
  double min_goal_distance = 1.2;  // m, in front of the goal line
  double max_goal_distance = 2.5;  // m
  double max_lateral = 1.5;        // m, |y| of the candidates
  double grid = 0.25;              // m, between candidates
  double travel_weight = 0.05;     // rad of free goal angle worth one metre of travel
  double robot_radius = 0.31;      // m, of the robots blocking views and lines
  double ball_radius = 0.11;       // m
};

struct PassPosition {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  double free_goal_angle = 0.0;  // rad, the widest free opening of the goal from there
  double score = 0.0;
};

/// One spot `p`: nothing if a robot stands there, no part of the goal is free from it, or the
/// pass line from the ball is blocked.
std::optional<PassPosition> evaluate_pass_position(const sim::Field& field,
                                                   const Eigen::Vector2d& p,
                                                   const Eigen::Vector2d& self,
                                                   const Eigen::Vector2d& ball,
                                                   const std::vector<fields::Disc>& robots,
                                                   const PassPositionConfig& config = {});

/// The best candidate, or nothing if no candidate has both a free goal view and a free pass
/// line. `robots` are every other robot (teammates and opponents), `ball` the ball.
std::optional<PassPosition> best_pass_position(const sim::Field& field, const Eigen::Vector2d& self,
                                               const Eigen::Vector2d& ball,
                                               const std::vector<fields::Disc>& robots,
                                               const PassPositionConfig& config = {});

}  // namespace csf::skills::wait_for_pass
