#pragma once
// What the localization components know of the field a priori: the line model the scan lines
// are matched with (the visible wall faces in 2001, the outline through the pole centres in
// 2002) and the likelihood field MCL weighs beams in (wall faces and every pole of the rules —
// a robot does not know which poles were taken away). One place, so both components and their
// tests use the same geometry as the simulator (csf::sim::Field).
#include <memory>
#include <vector>

#include <csf/perception/likelihood_field.hpp>
#include <csf/perception/scan_lines.hpp>
#include <csf/sim/field.hpp>

namespace csf::localization {

std::vector<perception::ModelLine> line_model(const sim::Field& field);
std::shared_ptr<const perception::LikelihoodField> likelihood_map(
    const sim::Field& field, const perception::LikelihoodFieldConfig& config = {});

}  // namespace csf::localization
