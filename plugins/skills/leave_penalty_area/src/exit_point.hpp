#pragma once
// Where LeavePenaltyArea goes: the nearest point clearly outside the penalty area the robot is
// in, on the field side (not through the goal line), where the robot may stand.
#include <Eigen/Core>
#include <optional>

#include <csf/model/geometry.hpp>
#include <csf/planning/planner.hpp>
#include <csf/planning/scene.hpp>
#include <csf/sim/field.hpp>

namespace csf::skills::leave_penalty_area {

/// The penalty area any part of a robot at `position` with circumscribed radius `reach` is in.
std::optional<sim::End> penalty_area_at(const sim::Field& field, const Eigen::Vector2d& position,
                                        double reach);

/// The free point nearest to `position` whose distance from `area` is `clearance` (so a robot
/// with that reach plus margin stands clearly outside it), with its centre on the playing area.
/// If every such point is taken by robots, the nearest of them all: the robot must leave even
/// if it has to push (the 10-seconds rule). None only if no such point is on the playing area.
std::optional<Eigen::Vector2d> exit_point(const sim::Field& field, const sim::Rect& area,
                                          double clearance, const Eigen::Vector2d& position,
                                          const planning::PathPlanner& planner,
                                          const planning::Scene& scene);

/// How far a robot at `pose` with circumscribed radius `reach` drives straight along its axis
/// (`direction` +1 forwards, -1 backwards) until its circle is out of `area`, its centre then
/// at least `reach` inside the playing area; none if that takes more than `range` or the way
/// first leaves the playing area (into a wall or the goal).
std::optional<double> straight_exit_distance(const sim::Field& field, const sim::Rect& area,
                                             const model::Pose2D& pose, double direction,
                                             double reach, double range);

}  // namespace csf::skills::leave_penalty_area
