#include "csf/localization/field_maps.hpp"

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
  // Where a beam can end (the robot-reachable space) and the wall blocks: behind a wall face is
  // scored as the unlikely place it is (LikelihoodField, "Behind a surface").
  perception::MapSpace space;
  const auto rect = [](const sim::Rect& r) {
    return perception::MapRect{r.x_min, r.y_min, r.x_max, r.y_max};
  };
  for (const auto& r : sim::reachable_regions(field)) space.free.push_back(rect(r));
  for (const auto& r : field.wall_blocks()) space.solid.push_back(rect(r));
  return std::make_shared<const perception::LikelihoodField>(segments, circles, config,
                                                             std::move(space));
}

}  // namespace csf::localization
