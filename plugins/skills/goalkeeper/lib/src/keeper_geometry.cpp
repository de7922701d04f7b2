// The own goal as the goalkeeper's tactics see it (csf/goalkeeper/keeper_geometry.hpp).
#include "csf/goalkeeper/keeper_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <csf/sim/sensors.hpp>

namespace csf::goalkeeper {

namespace {

// Directions with a smaller x component than this count as parallel to the goal line: their
// crossing would be kilometres away and means nothing to the keeper.
constexpr double kParallel = 1e-6;

}  // namespace

KeeperGeometry keeper_geometry(const sim::Field& field, double line_distance,
                               const skills::Body& body) {
  const sim::Goal goal = field.goal(sim::End::own);
  KeeperGeometry g;
  g.goal_line_x = goal.centre.x();
  g.goal_half_width = field.goal_width / 2;
  g.line_x = g.goal_line_x + line_distance;
  // Heading along the line, the body reaches length/2 to either side of its centre.
  g.y_limit = std::max(0.0, g.goal_half_width - body.length / 2 + body.ball_radius);
  g.left_post = goal.left_post;
  g.right_post = goal.right_post;
  return g;
}

double line_heading() {
  return model::normalize_angle(-sim::kGoalkeeperMount.theta);
}

double sensor_direction(double heading) {
  return model::normalize_angle(heading + sim::kGoalkeeperMount.theta);
}

double clamp_to_line(const KeeperGeometry& geometry, double y) {
  return std::clamp(y, -geometry.y_limit, geometry.y_limit);
}

std::optional<double> crossing_y(const KeeperGeometry& geometry, const Eigen::Vector2d& origin,
                                 const Eigen::Vector2d& direction) {
  if (!origin.allFinite() || !direction.allFinite()) return std::nullopt;
  if (origin.x() <= geometry.line_x || direction.x() > -kParallel * direction.norm() ||
      direction.norm() == 0.0) {
    return std::nullopt;
  }
  const double s = (geometry.line_x - origin.x()) / direction.x();  // > 0
  return origin.y() + s * direction.y();
}

double block_y(const KeeperGeometry& geometry, const Eigen::Vector2d& ball) {
  if (ball.x() <= geometry.line_x) return clamp_to_line(geometry, ball.y());
  // In front of the line, both posts lie towards −x: the bisector of the unit vectors to them
  // points at the goal and crosses the line.
  const Eigen::Vector2d bisector =
      (geometry.left_post - ball).normalized() + (geometry.right_post - ball).normalized();
  const auto y = crossing_y(geometry, ball, bisector);
  return clamp_to_line(geometry, y.value_or(ball.y()));
}

double room_y(const KeeperGeometry& geometry, double target_y, double keeper_y,
              const std::vector<Eigen::Vector2d>& teammates, double teammate_radius, double margin,
              const skills::Body& body) {
  // Heading along the line, the keeper's body reaches width/2 across it and length/2 along it.
  const double reach = teammate_radius + margin;
  double y = target_y;
  for (const Eigen::Vector2d& mate : teammates) {
    if (!mate.allFinite()) continue;
    const double across = std::max(0.0, std::abs(mate.x() - geometry.line_x) - body.width / 2);
    if (across >= reach) continue;
    const double half = body.length / 2 + std::sqrt(reach * reach - across * across);
    if (std::abs(y - mate.y()) >= half) continue;
    const double side = keeper_y >= mate.y() ? 1.0 : -1.0;
    y = mate.y() + side * half;
  }
  return clamp_to_line(geometry, y);
}

Eigen::Vector2d ball_velocity(const model::TrackedObject& ball) {
  const double theta = ball.state(2), v = ball.state(3);
  return {v * std::cos(theta), v * std::sin(theta)};
}

double speed_to_goal(const Eigen::Vector2d& velocity) {
  return -velocity.x();
}

std::optional<double> ball_crossing_y(const KeeperGeometry& geometry,
                                      const Eigen::Vector2d& position,
                                      const Eigen::Vector2d& velocity, double deceleration) {
  const auto y = crossing_y(geometry, position, velocity);
  if (!y) return std::nullopt;
  // A ball slowing at a_b stops after v²/(2 a_b) (the ball filter's and the simulator's model);
  // one that stops short of the line does not need intercepting.
  const double speed = velocity.norm();
  const double path = std::hypot(geometry.line_x - position.x(), *y - position.y());
  const double stop = deceleration > 0.0 ? speed * speed / (2.0 * deceleration)
                                         : std::numeric_limits<double>::infinity();
  if (stop < path) return std::nullopt;
  return y;
}

double intercept_weight(double speed_towards_goal, double start, double full) {
  if (!std::isfinite(speed_towards_goal)) return 0.0;
  return std::clamp((speed_towards_goal - start) / (full - start), 0.0, 1.0);
}

const model::PlayerEstimate* opponent_nearest(const model::WorldModel& world,
                                              const Eigen::Vector2d& ball) {
  const model::PlayerEstimate* nearest = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : world.opponents) {
    const double d = (o.track.position() - ball).norm();
    if (d < best) {  // a non-finite estimate never compares less: it is skipped
      best = d;
      nearest = &o;
    }
  }
  return nearest;
}

CornerStance corner_stance(const KeeperGeometry& geometry, const Eigen::Vector2d& ball,
                           double max_turn) {
  const double side = ball.y() >= 0.0 ? 1.0 : -1.0;
  CornerStance stance;
  stance.y = side * geometry.y_limit;
  // The bearing from the post stance, not from where the keeper stands now: the heading it
  // turns to does not then move with it on the way there.
  const Eigen::Vector2d from = ball - Eigen::Vector2d(geometry.line_x, stance.y);
  const double bearing = std::atan2(from.y(), from.x());
  // Sensors looking along +x at the line heading: the turn is the bearing's angle from +x,
  // restricted to the ball's side (a ball beside the goal never needs a turn the other way).
  const double turn = side * std::clamp(side * bearing, 0.0, max_turn);
  stance.heading = model::normalize_angle(line_heading() + turn);
  return stance;
}

}  // namespace csf::goalkeeper
