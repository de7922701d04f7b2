#pragma once
// The field as the skills with the ball see it: the goal mouths for csf::fields'
// free_goal_intervals, the border a robot and a rolling ball cannot cross (for the room ahead
// and a robot's distance to the border), and the walls a shot can rebound from (2001 only).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include <csf/fields/geometry.hpp>
#include <csf/fields/geometry_goal.hpp>
#include <csf/sim/field.hpp>

namespace csf::skills::ball_play {

/// The goal mouth as csf::fields names its posts (the field lies left of right → left).
fields::GoalMouth goal_mouth(const sim::Field& field, sim::End end);

/// The lines nothing crosses, both rules variants alike: the side lines, the end lines beside
/// the goals and each goal's side and back walls (in 2002 the poles stand on those lines, so a
/// robot keeps off them as it keeps off walls).
std::vector<fields::Segment> border(const sim::Field& field);

/// The walls a ball rebounds from: the side walls and the end walls beside the goals of the
/// walled 2001 field; none on the 2002 field (the ball rolls off between the poles).
std::vector<fields::Segment> rebound_walls(const sim::Field& field);

/// Distance from p to the nearest border line.
double border_distance(const sim::Field& field, const Eigen::Vector2d& p);

/// The nearest point of the border to p.
Eigen::Vector2d nearest_border_point(const sim::Field& field, const Eigen::Vector2d& p);

/// Where the ray from origin along `direction` crosses the goal mouth (posts included), if it
/// does.
std::optional<Eigen::Vector2d> mouth_crossing(const fields::GoalMouth& goal,
                                              const Eigen::Vector2d& origin,
                                              const Eigen::Vector2d& direction);

}  // namespace csf::skills::ball_play
