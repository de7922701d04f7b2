#pragma once
// Writing a picture as PNG or SVG (picture_files.cpp): the caller draws on the Cairo context it
// is handed; errors are csf::Error(io) "<file>: cannot write picture: <reason>". Internal to
// csf_sim.
#include <cairo.h>

#include <filesystem>
#include <functional>

#include "csf/sim/render.hpp"

namespace csf::sim::detail {

using Draw = std::function<void(cairo_t*)>;

/// A picture of `field` at the options' scale (picture_size), drawn by `draw`.
void write_png(const Field& field, const std::filesystem::path& file, const RenderOptions& options,
               const Draw& draw);
/// The same as SVG; Cairo's surface ids are renumbered so equal pictures give equal bytes.
void write_svg(const Field& field, const std::filesystem::path& file, const RenderOptions& options,
               const Draw& draw);

}  // namespace csf::sim::detail
