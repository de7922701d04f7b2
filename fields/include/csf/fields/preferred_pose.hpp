#pragma once
// The preferred pose of a role (paper IV-A): the best cell of a grid over the playing area minus
// a margin, refined locally; the current pose kept if the best is not better by more than the
// persistence bonus; the orientation towards the opponent goal or the ball. And the tolerances
// for having reached it, which grow with the turning the pose needs.
//
//   csf::fields::FieldEvaluator field(fields.strategic, situation);
//   csf::fields::PreferredPose p = csf::fields::preferred_pose(field);
#include <vector>

#include "csf/fields/role_fields.hpp"

namespace csf::fields {

struct PreferredPose {
  model::Pose2D pose;
  double value = 0.0;         // the field's value there, in [0, 1]
  bool kept_current = false;  // the persistence bonus kept the current position
};

PreferredPose preferred_pose(const FieldEvaluator& field);

/// A player's preferred poses for the three field-player roles, all from its own perspective
/// (paper IV-B: they feed its role utilities).
struct RolePoses {
  PreferredPose active, strategic, support;
};
RolePoses preferred_poses(const RoleFields& fields, const Situation& situation);

/// The orientation of a pose at `at` under the definition's facing.
double target_orientation(const FieldDefinition& definition, const Situation& situation,
                          const Eigen::Vector2d& at);

/// The field sampled at the centres of a grid over the search area (for heat maps): cell (ix, iy)
/// covers [x_min + ix·cell, +cell) × [y_min + iy·cell, +cell), values row-major.
struct FieldGrid {
  double x_min = 0.0, y_min = 0.0, cell = 0.1;
  int columns = 0, rows = 0;
  std::vector<double> values;
};
FieldGrid sample_field(const FieldEvaluator& field, double cell);

/// How far from a target pose a player may be and still count as there.
struct ReachTolerance {
  double position = 0.0;  // m
  double angle = 0.0;     // rad
};
/// The turning a player at `current` needs for `target`: to face the target position (the
/// paper's u_tr) when it has to drive, else to turn into the target's orientation; in [0, π].
/// The player drives when the target is farther than `drive_threshold` (m).
double required_turning(const model::Pose2D& current, const model::Pose2D& target,
                        double drive_threshold);
/// Large tolerances for large turns, small for small ones: a player only sets off for a new pose
/// that differs considerably from where it stands, and approaches it accurately once moving.
ReachTolerance reach_tolerance(const Tolerance& tolerance, const model::Pose2D& current,
                               const model::Pose2D& target);
bool reached(const Tolerance& tolerance, const model::Pose2D& current, const model::Pose2D& target);

}  // namespace csf::fields
