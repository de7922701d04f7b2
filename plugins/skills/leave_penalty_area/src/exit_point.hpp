#pragma once
// Where LeavePenaltyArea goes: the nearest point clearly outside the penalty area the robot is
// in, on the field side (not through the goal line), where the robot may stand.
#include <Eigen/Core>
#include <optional>

#include <csf/model/geometry.hpp>
#include <csf/planning/planner.hpp>
#include <csf/planning/scene.hpp>
#include <csf/sim/field.hpp>
#include <csf/skills/body.hpp>

namespace csf::skills::leave_penalty_area {

/// The gap a straight way out keeps between the body and the walls.
constexpr double kWallGap = 0.02;  // m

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

/// How far a robot at `pose` drives straight along its axis (`direction` +1 forwards, -1
/// backwards) until a circle of radius `reach` round its centre is out of `area`; none if that
/// takes more than `range` or the way first takes its body (turned along the way) within
/// kWallGap of the playing area's border (a wall or the goal) - closer than it already is.
/// The body, not its circle: driving along the end wall a robot stays half its width from it
/// (match logs: in the corner by the opponent goal line, with the way out along the wall free,
/// no line out was found and it stood 5 s).
std::optional<double> straight_exit_distance(const sim::Field& field, const sim::Rect& area,
                                             const model::Pose2D& pose, double direction,
                                             double reach, double range, const Body& body = {});

/// How far the body at `pose` is inside the playing area's border (negative: over it), to the
/// nearest side.
double wall_clearance(const sim::Field& field, const model::Pose2D& pose, const Body& body = {});

/// The least wall clearance a way from `start` may come to: kWallGap, or what the body has at
/// `start` if that is less (pressed against a wall, it may still move along or away from it).
double least_wall_clearance(const sim::Field& field, const model::Pose2D& start,
                            const Body& body = {});

}  // namespace csf::skills::leave_penalty_area
