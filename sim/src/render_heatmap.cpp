// Heat maps: values → an ARGB32 image (premultiplied alpha, as Cairo wants it), one pixel per
// cell, scaled onto the field with nearest-neighbour filtering so cells stay crisp squares.
#include "render_heatmap.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <csf/error.hpp>

#include "cairo_handles.hpp"

namespace csf::sim::detail {

void check_heatmap(const Layer& layer) {
  if (!layer.heatmap) return;
  const Heatmap& h = *layer.heatmap;
  const auto bad = [&](const std::string& what) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("render: layer '{}': heat map {}", layer.name, what));
  };
  if (h.columns <= 0 || h.rows <= 0) bad(fmt::format("has {} × {} cells", h.columns, h.rows));
  if (!(std::isfinite(h.cell) && h.cell > 0.0)) bad(fmt::format("cell = {} must be > 0", h.cell));
  if (!(std::isfinite(h.gamma) && h.gamma > 0.0)) {
    bad(fmt::format("gamma = {} must be > 0", h.gamma));
  }
  if (!std::isfinite(h.x_min) || !std::isfinite(h.y_min)) bad("corner is not finite");
  const auto cells = static_cast<std::size_t>(h.columns) * static_cast<std::size_t>(h.rows);
  if (h.values.size() != cells) {
    bad(fmt::format("has {} values for {} × {} cells", h.values.size(), h.columns, h.rows));
  }
  for (std::size_t i = 0; i < cells; ++i) {
    if (!(std::isfinite(h.values[i]) && h.values[i] >= 0.0)) {
      bad(fmt::format("value {} at cell {} must be finite and ≥ 0", h.values[i], i));
    }
  }
}

void paint_heatmap(cairo_t* cr, const Field& field, const RenderOptions& options,
                   const Layer& layer) {
  if (!layer.heatmap) return;
  const Heatmap& h = *layer.heatmap;
  const double peak = *std::max_element(h.values.begin(), h.values.end());
  if (peak <= 0.0) return;  // nothing to show

  SurfacePtr image(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, h.columns, h.rows));
  if (cairo_surface_status(image.get()) != CAIRO_STATUS_SUCCESS) {
    throw Error(ErrorCode::io, fmt::format("render: layer '{}': cannot create a {} × {} image",
                                           layer.name, h.columns, h.rows));
  }
  cairo_surface_flush(image.get());
  unsigned char* data = cairo_image_surface_get_data(image.get());
  const int stride = cairo_image_surface_get_stride(image.get());
  const auto byte = [](double v) {
    return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
  };
  const Colour& c = layer.colour;
  for (int iy = 0; iy < h.rows; ++iy) {
    // Image rows run top-down, cell rows bottom-up (y points up on the field).
    auto* row = reinterpret_cast<std::uint32_t*>(
        data + static_cast<std::ptrdiff_t>(h.rows - 1 - iy) * stride);
    for (int ix = 0; ix < h.columns; ++ix) {
      const std::size_t i = static_cast<std::size_t>(iy) * static_cast<std::size_t>(h.columns) +
                            static_cast<std::size_t>(ix);
      const double a = c.a * std::pow(h.values[i] / peak, h.gamma);
      row[ix] = byte(a) << 24 | byte(a * c.r) << 16 | byte(a * c.g) << 8 | byte(a * c.b);
    }
  }
  cairo_surface_mark_dirty(image.get());

  // The image's top-left corner is the cells' top-left corner on the field.
  const Eigen::Vector2d top_left = to_pixel(field, {h.x_min, h.y_min + h.rows * h.cell}, options);
  const double scale = h.cell * options.pixels_per_metre;
  cairo_save(cr);
  cairo_translate(cr, top_left.x(), top_left.y());
  cairo_scale(cr, scale, scale);
  cairo_set_source_surface(cr, image.get(), 0.0, 0.0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_paint(cr);
  cairo_restore(cr);
}

}  // namespace csf::sim::detail
