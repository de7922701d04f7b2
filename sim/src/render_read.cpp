// Reading pictures back (PNG into un-premultiplied colours): for tests and tools that check
// what a picture shows where to_pixel says it is.
#include <cairo.h>

#include <cstdint>
#include <cstring>

#include "cairo_handles.hpp"
#include "csf/sim/render.hpp"

namespace csf::sim {

using detail::SurfacePtr;

std::optional<Colour> Picture::at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width || y >= height) return std::nullopt;
  return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(x)];
}

std::optional<Picture> read_png(const std::filesystem::path& png) {
  SurfacePtr surface(cairo_image_surface_create_from_png(png.string().c_str()));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) return std::nullopt;
  const cairo_format_t format = cairo_image_surface_get_format(surface.get());
  if (format != CAIRO_FORMAT_ARGB32 && format != CAIRO_FORMAT_RGB24) return std::nullopt;
  cairo_surface_flush(surface.get());
  Picture out;
  out.width = cairo_image_surface_get_width(surface.get());
  out.height = cairo_image_surface_get_height(surface.get());
  out.pixels.reserve(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < out.height; ++y) {
    const unsigned char* row = data + static_cast<std::ptrdiff_t>(y) * stride;
    for (int x = 0; x < out.width; ++x) {
      std::uint32_t v = 0;  // native-endian 0xAARRGGBB, premultiplied
      std::memcpy(&v, row + static_cast<std::ptrdiff_t>(x) * 4, sizeof v);
      const double a = format == CAIRO_FORMAT_ARGB32 ? ((v >> 24) & 0xffu) / 255.0 : 1.0;
      if (a <= 0.0) {
        out.pixels.push_back({0.0, 0.0, 0.0, 0.0});
        continue;
      }
      const auto channel = [&](int shift) { return ((v >> shift) & 0xffu) / 255.0 / a; };
      out.pixels.push_back({channel(16), channel(8), channel(0), a});
    }
  }
  return out;
}

std::optional<Colour> pixel_at(const std::filesystem::path& png, int x, int y) {
  const std::optional<Picture> picture = read_png(png);
  if (!picture) return std::nullopt;
  return picture->at(x, y);
}

}  // namespace csf::sim
