// Writing pictures to files: a Cairo surface of the picture's size, the drawing, then PNG or
// SVG bytes, each failure an io error naming the file.
#include "picture_files.hpp"

#include <cairo-svg.h>
#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <csf/error.hpp>

#include "cairo_handles.hpp"

namespace csf::sim::detail {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void cannot_write(const fs::path& file, cairo_status_t status) {
  throw Error(ErrorCode::io, fmt::format("{}: cannot write picture: {}", file.string(),
                                         cairo_status_to_string(status)));
}

// Cairo numbers SVG surfaces with a process-wide counter ("surface1933"); renumber them in
// order of appearance so that the same picture gives the same bytes, whatever was drawn before.
std::string renumber_surfaces(const std::string& svg) {
  static constexpr std::string_view key = "surface";
  std::string out;
  out.reserve(svg.size());
  std::vector<std::string> seen;
  std::size_t i = 0;
  while (i < svg.size()) {
    const std::size_t hit = svg.find(key, i);
    if (hit == std::string::npos) break;
    std::size_t end = hit + key.size();
    while (end < svg.size() && svg[end] >= '0' && svg[end] <= '9') ++end;
    out.append(svg, i, hit + key.size() - i);
    if (end > hit + key.size()) {
      const std::string number = svg.substr(hit + key.size(), end - hit - key.size());
      auto it = std::find(seen.begin(), seen.end(), number);
      if (it == seen.end()) it = seen.insert(seen.end(), number);
      out += std::to_string(it - seen.begin() + 1);
    }
    i = end;
  }
  out.append(svg, i, std::string::npos);
  return out;
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

void write_png(const Field& field, const fs::path& file, const RenderOptions& options,
               const Draw& draw) {
  const PixelSize size = picture_size(field, options);
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, size.width, size.height));
  if (auto st = cairo_surface_status(surface.get()); st != CAIRO_STATUS_SUCCESS) {
    cannot_write(file, st);
  }
  {
    ContextPtr cr(cairo_create(surface.get()));
    draw(cr.get());
    if (auto st = cairo_status(cr.get()); st != CAIRO_STATUS_SUCCESS) cannot_write(file, st);
  }
  cairo_surface_flush(surface.get());
  if (auto st = cairo_surface_write_to_png(surface.get(), file.string().c_str());
      st != CAIRO_STATUS_SUCCESS) {
    cannot_write(file, st);
  }
}

void write_svg(const Field& field, const fs::path& file, const RenderOptions& options,
               const Draw& draw) {
  const PixelSize size = picture_size(field, options);
  std::string svg;
  {
    SurfacePtr surface(
        cairo_svg_surface_create_for_stream(append_to_string, &svg, size.width, size.height));
    if (auto st = cairo_surface_status(surface.get()); st != CAIRO_STATUS_SUCCESS) {
      cannot_write(file, st);
    }
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
    {
      ContextPtr cr(cairo_create(surface.get()));
      draw(cr.get());
      if (auto st = cairo_status(cr.get()); st != CAIRO_STATUS_SUCCESS) cannot_write(file, st);
    }
    cairo_surface_finish(surface.get());
    if (auto st = cairo_surface_status(surface.get()); st != CAIRO_STATUS_SUCCESS) {
      cannot_write(file, st);
    }
  }
  svg = renumber_surfaces(svg);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (out) out.write(svg.data(), static_cast<std::streamsize>(svg.size()));
  if (out) out.close();
  if (!out) cannot_write(file, CAIRO_STATUS_WRITE_ERROR);
}

}  // namespace csf::sim::detail
