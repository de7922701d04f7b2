#pragma once
// What the skills plan around, built from the field (walls, goal walls, poles of the rules
// variant) and the player's world model (the other robots as discs). Shared by every skill that
// follows a path (GoToPos, GoToBall, LeavePenaltyArea, ...).
#include <csf/model/world_model.hpp>
#include <csf/planning/scene.hpp>
#include <csf/sim/field.hpp>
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

/// A penalty area as a block to keep out of (NavigationRequest::keep_out).
planning::Block penalty_area_block(const sim::Field& field, sim::End end);

}  // namespace csf::skills
