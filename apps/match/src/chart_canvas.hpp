#pragma once
// A white Cairo image to draw a chart on in pixels (the role timeline, the skill shares), with
// text in a fixed font setup and PNG writing whose failures are csf::Error(io) naming the file.
// Internal to csf_match: the field pictures come from csf::sim's renderer instead.
#include <cairo.h>

#include <filesystem>
#include <memory>
#include <string>

#include <csf/sim/render.hpp>

namespace csf::match::detail {

enum class Align { left, right, centre };

class Canvas {
 public:
  Canvas(int width, int height);  // throws csf::Error(io) if Cairo cannot make the image

  void fill_rect(double x0, double y0, double x1, double y1, const sim::Colour& c);
  void outline_rect(double x0, double y0, double x1, double y1, const sim::Colour& c, double width);
  void line(double x0, double y0, double x1, double y1, const sim::Colour& c, double width);
  // Text with its baseline at y; x is its left end, right end or middle.
  void text(const std::string& s, double x, double y, double size_px, const sim::Colour& c,
            Align align = Align::left, bool bold = false);
  double text_width(const std::string& s, double size_px, bool bold = false);

  void write_png(const std::filesystem::path& file);

 private:
  struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
  };
  struct ContextDeleter {
    void operator()(cairo_t* c) const { cairo_destroy(c); }
  };
  void colour(const sim::Colour& c);
  void font(double size_px, bool bold);

  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface_;
  std::unique_ptr<cairo_t, ContextDeleter> cr_;
};

}  // namespace csf::match::detail
