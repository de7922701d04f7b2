#pragma once
// The free angular intervals of a goal seen from a point (paper IV-D, shooting; the preferred
// pose of the active player): which parts of the goal mouth a straight shot from the viewer can
// reach past the robots, as bearings and as points on the goal line.
#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "csf/fields/geometry.hpp"

namespace csf::fields {

/// The goal mouth: the segment between the posts, named as csf::sim::Goal names them (seen from
/// the field, looking into the goal). The field lies to the left of right_post → left_post, so
/// for the opponent goal at +x, right_post = (4.5, −1) and left_post = (4.5, 1).
struct GoalMouth {
  Eigen::Vector2d right_post = Eigen::Vector2d::Zero();
  Eigen::Vector2d left_post = Eigen::Vector2d::Zero();
};

/// One free part of the mouth. Bearings are global directions from the viewer (rad, (−π, π]);
/// the interval runs counter-clockwise from start to end, which from the field is from the right
/// post's side to the left post's side.
struct FreeInterval {
  double start_bearing = 0.0;
  double end_bearing = 0.0;
  double width = 0.0;  // rad, > 0: end_bearing = start_bearing + width, wrapped
  Eigen::Vector2d start_point = Eigen::Vector2d::Zero();  // where the bearing meets the goal line
  Eigen::Vector2d end_point = Eigen::Vector2d::Zero();
  double centre_bearing = 0.0;  // the bisector: the safest straight shot through this interval
  Eigen::Vector2d centre_point = Eigen::Vector2d::Zero();  // bisector ∩ goal line
};

struct GoalView {
  enum class Viewer {
    in_front,          // on the field side of the goal line: the mouth is seen
    on_goal_line,      // exactly on the line through the posts: the mouth is seen edge-on
    behind_goal_line,  // behind the line through the posts: the mouth is not seen from here
    inside_obstacle,   // inside or on the rim of a (grown) disc: everything is blocked
  };
  Viewer viewer = Viewer::in_front;
  double mouth_width = 0.0;            // rad subtended by the whole mouth, 0 on or behind the line
  std::vector<FreeInterval> free;      // counter-clockwise; empty if nothing is free
  double free_width = 0.0;             // rad, sum of the free widths
  std::optional<FreeInterval> widest;  // the widest free interval (ties: the first)
};

/// The free intervals of the mouth seen from viewer, with each disc grown by `inflate` (the
/// ball's radius for a shot, so the ball's whole body passes). A disc shadows the directions in
/// which the straight segment from the viewer to the goal line meets it; a disc behind the goal
/// line shadows only what it reaches in front of it, a disc wholly behind it nothing. Posts
/// closer than 1e-9 m or a non-finite input is csf::Error. No discs: the whole mouth is free.
GoalView free_goal_intervals(const Eigen::Vector2d& viewer, const GoalMouth& goal,
                             std::span<const Disc> discs, double inflate = 0.0);

}  // namespace csf::fields
