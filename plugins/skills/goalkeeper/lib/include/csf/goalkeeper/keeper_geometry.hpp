#pragma once
// The own goal as the goalkeeper's tactics see it (paper V-A, Fig. 13): the keeper's line in
// front of the goal line, the posts, and the points on that line each tactic aims for — the
// block point (b), where a rolling ball crosses the line (c), where a straight line from an
// opponent crosses it (e, f), the stance at the near post (d).
//
// The keeper's laser and camera are mounted 90° to its left (csf::sim::kGoalkeeperMount), so it
// drives along the goal line with its heading parallel to it and looks into the field sideways.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include <csf/model/tracked_object.hpp>
#include <csf/model/world_model.hpp>
#include <csf/sim/field.hpp>
#include <csf/skills/body.hpp>

namespace csf::goalkeeper {

struct KeeperGeometry {
  double goal_line_x = 0.0;      // m, the own goal line: −field.half_length()
  double goal_half_width = 0.0;  // m, centre to post
  double line_x = 0.0;           // m, the keeper's line: where its centre stays
  // m, |y| of the keeper's centre at most: its body (heading along the line) then still covers
  // the post by a ball radius, so no ball passes between the keeper and the near post.
  double y_limit = 0.0;
  Eigen::Vector2d left_post = Eigen::Vector2d::Zero();   // as csf::sim::Goal names them: seen
  Eigen::Vector2d right_post = Eigen::Vector2d::Zero();  // from the field (own goal: left is −y)
};

/// The geometry of the own goal of `field` with the keeper's line `line_distance` in front of
/// the goal line.
KeeperGeometry keeper_geometry(const sim::Field& field, double line_distance,
                               const skills::Body& body = {});

/// The heading along the goal line at which the side-mounted sensors look straight into the
/// field (+x): −π/2 with the sensors on the left. The keeper keeps this heading while it moves.
double line_heading();
/// Where the side-mounted sensors look when the robot has heading `heading`.
double sensor_direction(double heading);

/// `y` limited to the keeper's stretch of line, [−y_limit, y_limit].
double clamp_to_line(const KeeperGeometry& geometry, double y);

/// Where the ray from `origin` along `direction` crosses the keeper's line, heading for the
/// goal line; nullopt if it runs parallel or away from the goal, or starts behind the line.
/// Not clamped.
std::optional<double> crossing_y(const KeeperGeometry& geometry, const Eigen::Vector2d& origin,
                                 const Eigen::Vector2d& direction);

/// (b) Minimising the area of attack: the bisector of the angle the posts subtend at the ball,
/// on the keeper's line, clamped. Both open parts of the goal, seen from the ball, are then
/// equal. A ball level with or behind the line: its own y, clamped (the nearest the keeper can
/// get).
double block_y(const KeeperGeometry& geometry, const Eigen::Vector2d& ball);

/// The ball's velocity from its track (θ the direction of motion, v the speed; a negative v is
/// the opposite direction).
Eigen::Vector2d ball_velocity(const model::TrackedObject& ball);
/// The velocity component towards the own goal line (the feature ball.speed_to_own_goal).
double speed_to_goal(const Eigen::Vector2d& velocity);

/// (c) Where a ball rolling straight from `position` with `velocity`, slowing at `deceleration`
/// (m/s², 0: never), crosses the keeper's line; nullopt if it moves away, stops short, or is
/// already behind the line. Not clamped.
std::optional<double> ball_crossing_y(const KeeperGeometry& geometry,
                                      const Eigen::Vector2d& position,
                                      const Eigen::Vector2d& velocity, double deceleration);

/// The paper's "smooth" interpolation between block and intercept: 0 at or below `start`
/// (m/s towards the goal), 1 at or above `full`, linear between. Needs start < full.
double intercept_weight(double speed_towards_goal, double start, double full);

/// The opponent nearest the ball (the one the network's opponent.* features describe), or null.
const model::PlayerEstimate* opponent_nearest(const model::WorldModel& world,
                                              const Eigen::Vector2d& ball);

/// Where on its line the keeper stands instead of `target_y` to leave room for teammates near
/// it (their centres `teammates`, circumscribed radius `teammate_radius`): a teammate in the
/// goal area that has to leave its penalty area within the 10-seconds rule can only turn on the
/// spot where its circle clears the keeper's body by `margin`. A target that would take that
/// room moves to the nearest y that leaves it, on the keeper's own side of the teammate (it
/// does not drive through it); clamped to the line. Match logs: field players pinned between
/// their keeper and an opponent could neither turn nor drive for 5-7 s.
double room_y(const KeeperGeometry& geometry, double target_y, double keeper_y,
              const std::vector<Eigen::Vector2d>& teammates, double teammate_radius, double margin,
              const skills::Body& body = {});

/// (d) At the near post, turned so that the sensors look at the ball, by at most `max_turn`
/// (rad) from the line heading and only towards the ball's side of the goal.
struct CornerStance {
  double y = 0.0;        // m, on the keeper's line
  double heading = 0.0;  // rad
};
CornerStance corner_stance(const KeeperGeometry& geometry, const Eigen::Vector2d& ball,
                           double max_turn);

}  // namespace csf::goalkeeper
