// The chart canvas (chart_canvas.hpp). Same inputs, same bytes: no hinting, grey antialiasing,
// as csf::sim's renderer does it.
#include "chart_canvas.hpp"

#include <fmt/format.h>

#include <csf/error.hpp>

namespace csf::match::detail {

namespace {

[[noreturn]] void cannot_write(const std::filesystem::path& file, cairo_status_t status) {
  throw Error(ErrorCode::io, fmt::format("{}: cannot write picture: {}", file.string(),
                                         cairo_status_to_string(status)));
}

}  // namespace

Canvas::Canvas(int width, int height)
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height)) {
  if (auto st = cairo_surface_status(surface_.get()); st != CAIRO_STATUS_SUCCESS) {
    throw Error(ErrorCode::io, fmt::format("cannot make a {} × {} picture: {}", width, height,
                                           cairo_status_to_string(st)));
  }
  cr_.reset(cairo_create(surface_.get()));
  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr_.get(), fo);
  cairo_font_options_destroy(fo);
  colour(sim::colours::background);
  cairo_paint(cr_.get());
}

void Canvas::colour(const sim::Colour& c) {
  cairo_set_source_rgba(cr_.get(), c.r, c.g, c.b, c.a);
}

void Canvas::font(double size_px, bool bold) {
  cairo_select_font_face(cr_.get(), "sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_.get(), size_px);
}

void Canvas::fill_rect(double x0, double y0, double x1, double y1, const sim::Colour& c) {
  cairo_rectangle(cr_.get(), x0, y0, x1 - x0, y1 - y0);
  colour(c);
  cairo_fill(cr_.get());
}

void Canvas::outline_rect(double x0, double y0, double x1, double y1, const sim::Colour& c,
                          double width) {
  cairo_rectangle(cr_.get(), x0, y0, x1 - x0, y1 - y0);
  colour(c);
  cairo_set_line_width(cr_.get(), width);
  cairo_stroke(cr_.get());
}

void Canvas::line(double x0, double y0, double x1, double y1, const sim::Colour& c, double width) {
  cairo_move_to(cr_.get(), x0, y0);
  cairo_line_to(cr_.get(), x1, y1);
  colour(c);
  cairo_set_line_width(cr_.get(), width);
  cairo_stroke(cr_.get());
}

double Canvas::text_width(const std::string& s, double size_px, bool bold) {
  font(size_px, bold);
  cairo_text_extents_t ext;
  cairo_text_extents(cr_.get(), s.c_str(), &ext);
  return ext.x_advance;
}

void Canvas::text(const std::string& s, double x, double y, double size_px, const sim::Colour& c,
                  Align align, bool bold) {
  if (s.empty()) return;
  const double w = text_width(s, size_px, bold);
  const double left = align == Align::left ? x : align == Align::right ? x - w : x - w / 2.0;
  cairo_move_to(cr_.get(), left, y);
  colour(c);
  cairo_show_text(cr_.get(), s.c_str());
  cairo_new_path(cr_.get());
}

void Canvas::write_png(const std::filesystem::path& file) {
  if (auto st = cairo_status(cr_.get()); st != CAIRO_STATUS_SUCCESS) cannot_write(file, st);
  cairo_surface_flush(surface_.get());
  if (auto st = cairo_surface_write_to_png(surface_.get(), file.string().c_str());
      st != CAIRO_STATUS_SUCCESS) {
    cannot_write(file, st);
  }
}

}  // namespace csf::match::detail
