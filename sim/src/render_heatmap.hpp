#pragma once
// Heat maps of layers (render.hpp's Heatmap): a grid of values painted as one scaled image, so a
// 5 cm grid of the whole field costs one Cairo paint, not 20 000 rectangles. Internal to csf_sim.
#include <cairo.h>

#include "csf/sim/render.hpp"

namespace csf::sim::detail {

/// Throws csf::Error(config_invalid) naming the layer if the heat map is malformed (no cells,
/// values ≠ columns × rows, a negative or non-finite value or cell size).
void check_heatmap(const Layer& layer);
/// Paints the layer's heat map (if any) in the layer's colour over what is drawn so far.
void paint_heatmap(cairo_t* cr, const Field& field, const RenderOptions& options,
                   const Layer& layer);

}  // namespace csf::sim::detail
