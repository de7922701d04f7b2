#pragma once
// What the skills plan around, built from the field (walls, goal walls, poles of the rules
// variant) and the player's world model (the other robots as discs). Shared by every skill that
// follows a path (GoToPos, GoToBall, LeavePenaltyArea, ...).
#include <array>
#include <csf/model/world_model.hpp>
#include <csf/planning/scene.hpp>
#include <csf/sim/field.hpp>
#include <csf/skills/body.hpp>
#include <set>

namespace csf::skills {

struct SceneOptions {
  double robot_radius = 0.31;  // m, of every other robot (a 0.45 × 0.42 m robot's circle)
  // Teammates left out of the scene by player number: those whose shared path the path
  // coordination handles (csf::skills::Navigator), so that both do not plan detours around
  // where the other stands now.
  std::set<std::uint8_t> skip_teammates;
};

/// The field's bounds, wall blocks and standing poles.
planning::Scene field_scene(const sim::Field& field);

/// field_scene() plus every opponent and every teammate not skipped, at its estimated position.
planning::Scene world_scene(const sim::Field& field, const model::WorldModel& world,
                            const SceneOptions& options = {});

/// The gap field players keep between their circle and the own penalty area's front (m). At the
/// very edge the least push by an opponent puts the body in, and the 10 seconds start (match
/// logs: most violations began at a player standing on the front edge, pushed in from the
/// field). The sides keep no gap: beside the area the field is only 1 m wide.
inline constexpr double kOwnPenaltyAreaGap = 0.15;

/// A rectangle of the field as a planning block.
planning::Block block_of(const sim::Rect& r);

/// A penalty area with its front (the side facing the field's centre) moved `front_margin`
/// towards the centre.
sim::Rect penalty_area_keep_out(const sim::Field& field, sim::End end, double front_margin);

/// What field players keep out of, the keeper's: the own penalty area with kOwnPenaltyAreaGap
/// in front (GoToPos and GoToBall through NavigationRequest::keep_out, GetBall and
/// BumpShootDefense by their own geometry).
sim::Rect own_keep_out_area(const sim::Field& field);

/// The corners of `body` standing at `pose` (its length along the heading).
std::array<Eigen::Vector2d, 4> body_corners(const model::Pose2D& pose, const Body& body);

/// Whether `body` at `pose` overlaps `area`, as the referee judges a robot in a penalty area:
/// any part of the rectangle (csf::sim::Referee; the flippers do not count).
bool body_overlaps(const model::Pose2D& pose, const Body& body, const sim::Rect& area);

}  // namespace csf::skills
