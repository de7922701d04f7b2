#include "field_maps.hpp"

#include <csf/sim/field_outline.hpp>

namespace csf::localization {

std::vector<perception::ModelLine> line_model(const sim::Field& field) {
  const auto segments = field.boundary == sim::Boundary::walls ? sim::visible_wall_faces(field)
                                                               : sim::pole_outline(field);
  std::vector<perception::ModelLine> lines;
  lines.reserve(segments.size());
  for (const auto& s : segments) lines.push_back({s.a, s.b});
  return lines;
}

std::shared_ptr<const perception::LikelihoodField> likelihood_map(
    const sim::Field& field, const perception::LikelihoodFieldConfig& config) {
  std::vector<perception::StaticSegment> segments;
  for (const auto& s : sim::visible_wall_faces(field)) segments.push_back({s.a, s.b});
  std::vector<perception::StaticCircle> circles;
  for (const auto& p : field.all_poles()) circles.push_back({p.centre, p.radius});
  return std::make_shared<const perception::LikelihoodField>(segments, circles, config);
}

}  // namespace csf::localization
