// Exit points of the penalty areas (exit_point.hpp).
#include "exit_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace csf::skills::leave_penalty_area {

namespace {

constexpr double kSampleStep = 0.05;  // m, between candidate points along the area's outline

// Points every kSampleStep along the outline of `area` grown by `clearance` on every side.
std::vector<Eigen::Vector2d> outline(const sim::Rect& area, double clearance) {
  const sim::Rect grown{area.x_min - clearance, area.y_min - clearance, area.x_max + clearance,
                        area.y_max + clearance};
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> sides{
      {{grown.x_min, grown.y_min}, {grown.x_max, grown.y_min}},
      {{grown.x_max, grown.y_min}, {grown.x_max, grown.y_max}},
      {{grown.x_max, grown.y_max}, {grown.x_min, grown.y_max}},
      {{grown.x_min, grown.y_max}, {grown.x_min, grown.y_min}}};
  std::vector<Eigen::Vector2d> points;
  for (const auto& [a, b] : sides) {
    const double length = (b - a).norm();
    const int steps = static_cast<int>(std::ceil(length / kSampleStep));
    for (int i = 0; i < steps; ++i)
      points.push_back(a + (b - a) * (i / static_cast<double>(steps)));
  }
  return points;
}

}  // namespace

std::optional<sim::End> penalty_area_at(const sim::Field& field, const Eigen::Vector2d& position,
                                        double reach) {
  for (const sim::End end : {sim::End::own, sim::End::opponent}) {
    if (field.penalty_area(end).contains(position, reach)) return end;
  }
  return std::nullopt;
}

std::optional<Eigen::Vector2d> exit_point(const sim::Field& field, const sim::Rect& area,
                                          double clearance, const Eigen::Vector2d& position,
                                          const planning::PathPlanner& planner,
                                          const planning::Scene& scene) {
  const sim::Rect playing = field.playing_area();
  std::optional<Eigen::Vector2d> best_free, best_any;
  double free_distance = std::numeric_limits<double>::infinity();
  double any_distance = free_distance;
  for (const Eigen::Vector2d& p : outline(area, clearance)) {
    // The goal-line side leads off the field or into the goal: not a way out.
    if (!playing.contains(p)) continue;
    const double distance = (p - position).norm();
    if (distance < any_distance) best_any = p, any_distance = distance;
    if (distance < free_distance && planner.point_free(scene, p)) {
      best_free = p;
      free_distance = distance;
    }
  }
  return best_free ? best_free : best_any;
}

namespace {

// Half the extent of the body along x and y, turned to `theta`.
Eigen::Vector2d half_extent(double theta, const Body& body) {
  const double c = std::abs(std::cos(theta)), s = std::abs(std::sin(theta));
  return {body.length / 2 * c + body.width / 2 * s, body.length / 2 * s + body.width / 2 * c};
}

double clearance_of(const sim::Rect& playing, const Eigen::Vector2d& p,
                    const Eigen::Vector2d& half) {
  return std::min({p.x() - playing.x_min - half.x(), playing.x_max - p.x() - half.x(),
                   p.y() - playing.y_min - half.y(), playing.y_max - p.y() - half.y()});
}

}  // namespace

double wall_clearance(const sim::Field& field, const model::Pose2D& pose, const Body& body) {
  return clearance_of(field.playing_area(), pose.position(), half_extent(pose.theta, body));
}

double least_wall_clearance(const sim::Field& field, const model::Pose2D& start, const Body& body) {
  return std::min(kWallGap, wall_clearance(field, start, body)) - 1e-9;
}

std::optional<double> straight_exit_distance(const sim::Field& field, const sim::Rect& area,
                                             const model::Pose2D& pose, double direction,
                                             double reach, double range, const Body& body) {
  constexpr double kStep = 0.02;  // m
  const Eigen::Vector2d axis(direction * std::cos(pose.theta), direction * std::sin(pose.theta));
  const sim::Rect playing = field.playing_area();
  const Eigen::Vector2d half = half_extent(pose.theta, body);  // the heading does not change
  const double least = least_wall_clearance(field, pose, body);
  for (double s = 0.0; s <= range; s += kStep) {
    const Eigen::Vector2d p = pose.position() + s * axis;
    if (clearance_of(playing, p, half) < least) return std::nullopt;
    if (!area.contains(p, reach)) return s;
  }
  return std::nullopt;
}

}  // namespace csf::skills::leave_penalty_area
