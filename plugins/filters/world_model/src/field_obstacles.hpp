#pragma once
// The static obstacles of a field as the player extraction needs them (global frame): the four
// faces of every wall block and the boundary poles, from csf::sim::Field — the one description
// of the field geometry in the tree (tests/perception/player_extraction_test.cpp does the same).
#include <vector>

#include <csf/perception/player_extraction.hpp>
#include <csf/sim/field.hpp>

namespace csf::world_model {

struct FieldObstacles {
  std::vector<perception::StaticSegment> segments;
  std::vector<perception::StaticCircle> circles;
};

FieldObstacles field_obstacles(const sim::Field& field);

}  // namespace csf::world_model
