// Pictures of the simulated world with Cairo: a state (field, robots, ball, layers) or a run's
// trace, as PNG or SVG. Everything is drawn in pixel coordinates computed by to_pixel, so the
// PNG and the SVG show the same thing and tests can find things where to_pixel says they are.
// Deterministic: no clock, no randomness, fixed font options (no hinting), fixed drawing order.
#include "csf/sim/render.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <string_view>

#include <csf/error.hpp>

#include "cairo_handles.hpp"
#include "picture_files.hpp"
#include "render_heatmap.hpp"

namespace csf::sim {
namespace {

namespace fs = std::filesystem;
using csf::model::Pose2D;
using detail::FontOptionsDeleter;
using detail::write_png;
using detail::write_svg;
using Eigen::Vector2d;

// ---------------------------------------------------------------------------------------------
// Colours

constexpr Colour outline{0.1, 0.1, 0.1};
constexpr Colour text_colour{0.05, 0.05, 0.05};

Colour mix(const Colour& a, const Colour& b, double t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t,
          a.a + (b.a - a.a) * t};
}
Colour scaled(const Colour& c, double f) {
  return {c.r * f, c.g * f, c.b * f, c.a};
}
Colour with_alpha(Colour c, double a) {
  c.a = a;
  return c;
}

// Rotates the hue of c by `degrees` (HSV), keeping saturation and value.
Colour rotate_hue(const Colour& c, double degrees) {
  const double mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b});
  const double delta = mx - mn;
  if (delta <= 0.0) return c;
  double h = 0.0;
  if (mx == c.r) {
    h = std::fmod((c.g - c.b) / delta, 6.0);
  } else if (mx == c.g) {
    h = (c.b - c.r) / delta + 2.0;
  } else {
    h = (c.r - c.g) / delta + 4.0;
  }
  h = std::fmod(h * 60.0 + degrees + 720.0, 360.0) / 60.0;
  const double s = delta / mx, v = mx;
  const double chroma = v * s, x = chroma * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0));
  const double m = v - chroma;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h) % 6) {
    case 0:
      r = chroma, g = x;
      break;
    case 1:
      r = x, g = chroma;
      break;
    case 2:
      g = chroma, b = x;
      break;
    case 3:
      g = x, b = chroma;
      break;
    case 4:
      r = x, b = chroma;
      break;
    default:
      r = chroma, b = x;
      break;
  }
  return {r + m, g + m, b + m, c.a};
}

Colour team_colour(Team team) {
  return team == Team::own ? colours::own : colours::opponent;
}
Colour goal_colour(GoalColour c) {
  return c == GoalColour::yellow ? colours::yellow_goal : colours::blue_goal;
}

// ---------------------------------------------------------------------------------------------
// Geometry of the picture

// Half the size of what is drawn of the field: the playing area, the walls and the poles.
Vector2d drawn_half_extent(const Field& field) {
  double hx = field.half_length(), hy = field.half_width();
  for (const Rect& r : field.wall_blocks()) {
    hx = std::max({hx, std::abs(r.x_min), std::abs(r.x_max)});
    hy = std::max({hy, std::abs(r.y_min), std::abs(r.y_max)});
  }
  for (const Pole& p : field.poles()) {
    hx = std::max(hx, std::abs(p.centre.x()) + p.radius);
    hy = std::max(hy, std::abs(p.centre.y()) + p.radius);
  }
  return {hx, hy};
}

void check_options(const RenderOptions& options) {
  const double ppm = options.pixels_per_metre;
  if (!(std::isfinite(ppm) && ppm > 0.0 && ppm <= 1000.0)) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("render: pixels_per_metre = {} must lie in (0, 1000]", ppm));
  }
}

RobotLook look_of(const Scene& scene, std::size_t robot) {
  if (robot < scene.robots.size()) return scene.robots[robot];
  RobotLook look;
  look.name = fmt::format("robot {}", robot);
  return look;
}

std::array<Vector2d, 4> footprint(const Pose2D& pose, double length, double width) {
  const double l = length / 2, w = width / 2;
  const std::array<Vector2d, 4> local = {Vector2d{l, w}, Vector2d{-l, w}, Vector2d{-l, -w},
                                         Vector2d{l, -w}};
  std::array<Vector2d, 4> out;
  for (std::size_t i = 0; i < 4; ++i) {
    const Pose2D p = pose * Pose2D{local[i].x(), local[i].y(), 0.0};
    out[i] = {p.x, p.y};
  }
  return out;
}

// Whether a wall block belongs to a goal (its side or back walls) rather than the boundary.
bool is_goal_wall(const Field& field, const Rect& r) {
  constexpr double eps = 1e-9;
  const double L = field.half_length(), g = field.goal_width / 2 + field.wall_thickness;
  const bool behind_line = r.x_min >= L - eps || r.x_max <= -L + eps;
  const bool beside_goal = r.y_min >= -g - eps && r.y_max <= g + eps;
  const bool in_goal_depth = std::max(std::abs(r.x_min), std::abs(r.x_max)) <=
                             L + field.goal_depth + field.wall_thickness + eps;
  return behind_line && beside_goal && in_goal_depth;
}

// ---------------------------------------------------------------------------------------------
// The painter: world things onto a Cairo context, in pixels.

class Painter {
 public:
  Painter(cairo_t* cr, const Field& field, const RenderOptions& options)
      : cr_(cr), field_(field), options_(options), size_(picture_size(field, options)) {
    std::unique_ptr<cairo_font_options_t, FontOptionsDeleter> fo(cairo_font_options_create());
    cairo_font_options_set_antialias(fo.get(), CAIRO_ANTIALIAS_GRAY);
    cairo_font_options_set_hint_style(fo.get(), CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(fo.get(), CAIRO_HINT_METRICS_OFF);
    cairo_set_font_options(cr_, fo.get());
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  }

  // A length in metres as pixels, at least `min_px`.
  double px(double metres, double min_px = 0.0) const {
    return std::max(metres * options_.pixels_per_metre, min_px);
  }
  // As to_pixel, without working out the picture size again for every point.
  Vector2d at(const Vector2d& p) const {
    const double ppm = options_.pixels_per_metre;
    return {size_.width / 2.0 + p.x() * ppm, size_.height / 2.0 - p.y() * ppm};
  }

  void colour(const Colour& c) { cairo_set_source_rgba(cr_, c.r, c.g, c.b, c.a); }
  void move(const Vector2d& p) {
    const Vector2d q = at(p);
    cairo_move_to(cr_, q.x(), q.y());
  }
  void line(const Vector2d& p) {
    const Vector2d q = at(p);
    cairo_line_to(cr_, q.x(), q.y());
  }
  void rect(const Rect& r) {
    const Vector2d a = at({r.x_min, r.y_max}), b = at({r.x_max, r.y_min});
    cairo_rectangle(cr_, a.x(), a.y(), b.x() - a.x(), b.y() - a.y());
  }
  void circle(const Vector2d& centre, double radius_px) {
    const Vector2d c = at(centre);
    cairo_new_sub_path(cr_);
    cairo_arc(cr_, c.x(), c.y(), radius_px, 0.0, 2.0 * std::numbers::pi);
    cairo_close_path(cr_);
  }
  void fill(const Colour& c) {
    colour(c);
    cairo_fill(cr_);
  }
  void stroke(const Colour& c, double width_px, bool preserve = false) {
    colour(c);
    cairo_set_line_width(cr_, width_px);
    preserve ? cairo_stroke_preserve(cr_) : cairo_stroke(cr_);
  }
  void cap(cairo_line_cap_t c) { cairo_set_line_cap(cr_, c); }

  // Text at a pixel position (baseline start), with a light halo so it reads on any background.
  void text(const std::string& s, const Vector2d& pixel, double size_px, bool bold = false) {
    if (s.empty()) return;
    cairo_select_font_face(cr_, "sans", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size_px);
    cairo_move_to(cr_, pixel.x(), pixel.y());
    cairo_text_path(cr_, s.c_str());
    stroke(Colour{1.0, 1.0, 1.0, 0.85}, size_px * 0.28);
    colour(text_colour);
    cairo_move_to(cr_, pixel.x(), pixel.y());
    cairo_show_text(cr_, s.c_str());
    cairo_new_path(cr_);
  }

  void field() {
    const Field& f = field_;
    colour(colours::background);
    cairo_paint(cr_);

    // The carpet: where a ball or robot can be.
    if (f.boundary == Boundary::poles) {
      rect(f.outer_bounds());
    } else {
      rect(f.playing_area());
      rect(f.goal(End::own).inside);
      rect(f.goal(End::opponent).inside);
    }
    fill(colours::carpet);

    // Goal insides in their colours, under the goal line.
    for (End end : {End::own, End::opponent}) {
      const Goal g = f.goal(end);
      rect(g.inside);
      fill(goal_colour(g.colour));
    }

    // White lines, the centre circle and the centre spot.
    const double line_px = px(0.04, 1.5);
    cap(CAIRO_LINE_CAP_SQUARE);
    for (const Segment& s : f.line_markings()) {
      move(s.a);
      line(s.b);
    }
    stroke(colours::line, line_px);
    circle({0.0, 0.0}, px(f.centre_circle_radius));
    stroke(colours::line, line_px);
    circle({0.0, 0.0}, px(0.05, 2.0));
    fill(colours::line);

    // Walls: a dark outline of their union (stroke everything, then fill everything over the
    // inner half of each stroke), boundary walls in grey, goal walls in the goal's colour.
    const std::vector<Rect> blocks = f.wall_blocks();
    for (const Rect& r : blocks) rect(r);
    stroke(outline, px(0.025, 2.0));
    for (const Rect& r : blocks) {
      if (!is_goal_wall(f, r)) rect(r);
    }
    fill(colours::wall);
    for (End end : {End::own, End::opponent}) {
      const double s = end == End::opponent ? 1.0 : -1.0;
      for (const Rect& r : blocks) {
        if (is_goal_wall(f, r) && r.centre().x() * s > 0) rect(r);
      }
      fill(scaled(goal_colour(f.goal_colour(end)), 0.8));
    }

    // Poles (2002).
    for (const Pole& p : f.poles()) circle(p.centre, px(p.radius, 1.5));
    colour(colours::pole);
    cairo_fill_preserve(cr_);
    stroke(Colour{1.0, 1.0, 1.0, 0.6}, px(0.008, 0.6));
  }

  void robot(const Pose2D& pose, const RobotLook& look, const Colour& body) {
    const auto corners = footprint(pose, look.length, look.width);
    const auto polygon = [&](const std::array<Vector2d, 4>& c) {
      move(c[0]);
      for (std::size_t i = 1; i < 4; ++i) line(c[i]);
      cairo_close_path(cr_);
    };
    polygon(corners);
    fill(body);
    // The front: a darker band where the kicking plate and the flippers are.
    const double band = std::min(0.08, look.length / 3);
    const Pose2D front = pose * Pose2D{(look.length - band) / 2, 0.0, 0.0};
    polygon(footprint(front, band, look.width));
    fill(scaled(body, 0.6));
    polygon(corners);
    stroke(outline, px(0.015, 1.2));
    // The heading tick, from the centre out through the front.
    cap(CAIRO_LINE_CAP_ROUND);
    const Pose2D tip = pose * Pose2D{look.length / 2 + 0.12, 0.0, 0.0};
    move(pose.position());
    line(tip.position());
    stroke(outline, px(0.035, 2.0));
  }

  // The robot's name beside it: above right if there is room, else in another corner, so that
  // labels stay inside the picture and off each other where they can.
  void label(const Pose2D& pose, const RobotLook& look) {
    if (!options_.labels || look.name.empty()) return;
    const double size_px = px(0.17, 9.0);
    cairo_select_font_face(cr_, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr_, size_px);
    cairo_text_extents_t ext;
    cairo_text_extents(cr_, look.name.c_str(), &ext);
    const double r = px(std::hypot(look.length, look.width) / 2) * 0.8;
    const Vector2d c = at(pose.position());
    const double w = ext.x_advance, h = size_px * 0.75;  // cap height, about
    const double left = c.x() - r - w, right = c.x() + r, above = c.y() - r, below = c.y() + r + h;
    const std::array<Vector2d, 4> candidates = {Vector2d{right, above}, Vector2d{left, above},
                                                Vector2d{right, below}, Vector2d{left, below}};
    const auto box_of = [&](const Vector2d& at) {
      return Rect{at.x(), at.y() - h, at.x() + w, at.y()};
    };
    const auto inside = [&](const Rect& b) {
      return b.x_min >= 2 && b.y_min >= 2 && b.x_max <= size_.width - 2 &&
             b.y_max <= size_.height - 2;
    };
    const auto overlaps = [&](const Rect& b) {
      return std::any_of(placed_.begin(), placed_.end(), [&](const Rect& o) {
        return b.x_min < o.x_max && o.x_min < b.x_max && b.y_min < o.y_max && o.y_min < b.y_max;
      });
    };
    std::size_t pick = candidates.size();
    for (std::size_t i = 0; i < candidates.size() && pick == candidates.size(); ++i) {
      const Rect b = box_of(candidates[i]);
      if (inside(b) && !overlaps(b)) pick = i;
    }
    for (std::size_t i = 0; i < candidates.size() && pick == candidates.size(); ++i) {
      if (inside(box_of(candidates[i]))) pick = i;
    }
    if (pick == candidates.size()) pick = 0;
    placed_.push_back(box_of(candidates[pick]));
    text(look.name, candidates[pick], size_px, true);
  }

  void ball(const Vector2d& p, double radius) {
    circle(p, px(radius, 2.5));
    colour(colours::ball);
    cairo_fill_preserve(cr_);
    stroke(outline, px(0.012, 1.0));
  }

  void layer(const Layer& l) {
    cap(CAIRO_LINE_CAP_ROUND);
    for (const Segment& s : l.segments) {
      move(s.a);
      line(s.b);
      stroke(l.colour, px(l.line_width_m, 1.0));
    }
    for (const Vector2d& p : l.points) {
      circle(p, px(l.point_radius_m, 1.0));
      fill(l.colour);
    }
  }

  void title() {
    const double m = px(picture_margin_m);
    text(options_.title, {m, m * 0.74}, std::min(px(0.2, 9.0), m * 0.9));
  }

  // A polyline with a dark casing under it, so that it reads on the carpet and the lines.
  void path(const std::vector<Vector2d>& points, const Colour& c, double width_px) {
    if (points.empty()) return;
    cap(CAIRO_LINE_CAP_ROUND);
    for (int pass = 0; pass < 2; ++pass) {
      move(points.front());
      for (const Vector2d& p : points) line(p);
      if (pass == 0) {
        stroke(with_alpha(outline, 0.55), width_px + 2.0);
      } else {
        stroke(c, width_px);
      }
    }
  }

  void hollow_circle(const Vector2d& centre, double radius_m, const Colour& c, double width_px) {
    circle(centre, px(radius_m, 3.0));
    stroke(with_alpha(outline, 0.55), width_px + 2.0, true);
    stroke(c, width_px);
  }

  void fade(double amount) {
    cairo_set_source_rgba(cr_, 1.0, 1.0, 1.0, amount);
    cairo_paint(cr_);
  }

 private:
  cairo_t* cr_;
  const Field& field_;
  const RenderOptions& options_;
  PixelSize size_;
  std::vector<Rect> placed_;  // label boxes so far, in pixels
};

// ---------------------------------------------------------------------------------------------
// The two pictures

void draw_state(cairo_t* cr, const Scene& scene, const Snapshot& state,
                const std::vector<Layer>& layers, const RenderOptions& options) {
  Painter p(cr, scene.field, options);
  p.field();
  for (const Layer& l : layers) detail::paint_heatmap(cr, scene.field, options, l);
  for (std::size_t i = 0; i < state.robots.size(); ++i) {
    const RobotLook look = look_of(scene, i);
    p.robot(state.robots[i], look, team_colour(look.team));
  }
  if (options.ball) p.ball({state.ball.x, state.ball.y}, scene.ball_radius);
  for (std::size_t i = 0; i < state.robots.size(); ++i) p.label(state.robots[i], look_of(scene, i));
  for (const Layer& l : layers) p.layer(l);
  p.title();
}

struct TimedPoint {
  double t;
  Vector2d p;
};

// A path cut where something was put somewhere (the referee placing the ball or the robots for a
// kick-off): a step faster than anything moves (8 m/s), and at least 0.25 m. No line across.
std::vector<std::vector<Vector2d>> split_at_jumps(const std::vector<TimedPoint>& points) {
  constexpr double fastest = 8.0, least = 0.25;  // m/s, m
  std::vector<std::vector<Vector2d>> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool jump = i > 0 && (points[i].p - points[i - 1].p).norm() >
                                   std::max(least, fastest * (points[i].t - points[i - 1].t));
    if (i == 0 || jump) out.emplace_back();
    out.back().push_back(points[i].p);
  }
  return out;
}

void draw_trace(cairo_t* cr, const Scene& scene, const std::vector<Snapshot>& run,
                const std::vector<Layer>& underlays, const RenderOptions& options) {
  Painter p(cr, scene.field, options);
  p.field();
  p.fade(0.3);  // the field recedes, the paths stand out
  for (const Layer& l : underlays) detail::paint_heatmap(cr, scene.field, options, l);
  for (const Layer& l : underlays) p.layer(l);
  std::size_t robots = 0;
  for (const Snapshot& s : run) robots = std::max(robots, s.robots.size());
  const double robot_px = p.px(0.035, 2.5), ball_px = p.px(0.025, 2.0);

  for (std::size_t i = 0; i < robots; ++i) {
    std::vector<TimedPoint> points;
    for (const Snapshot& s : run) {
      if (i < s.robots.size()) points.push_back({s.t, s.robots[i].position()});
    }
    const Colour c = trace_colour(scene, static_cast<int>(i));
    for (const auto& piece : split_at_jumps(points)) p.path(piece, c, robot_px);
    p.hollow_circle(points.front().p, 0.12, c, robot_px);
  }

  // The ball: its path, and a dot at the first state and whenever a new second begins.
  std::vector<TimedPoint> ball;
  for (const Snapshot& s : run) ball.push_back({s.t, {s.ball.x, s.ball.y}});
  for (const auto& piece : split_at_jumps(ball)) p.path(piece, colours::ball, ball_px);
  double second = -1.0;
  for (const Snapshot& s : run) {
    const double now = std::floor(s.t + 1e-6);
    if (now <= second) continue;
    second = now;
    p.circle({s.ball.x, s.ball.y}, p.px(0.05, 2.5));
    p.fill(colours::ball);
    p.circle({s.ball.x, s.ball.y}, p.px(0.05, 2.5));
    p.stroke(outline, p.px(0.01, 0.8));
  }

  // Where everybody ended up.
  if (!run.empty()) {
    const Snapshot& last = run.back();
    for (std::size_t i = 0; i < last.robots.size(); ++i) {
      p.robot(last.robots[i], look_of(scene, i), trace_colour(scene, static_cast<int>(i)));
    }
    p.ball({last.ball.x, last.ball.y}, scene.ball_radius);
    for (std::size_t i = 0; i < last.robots.size(); ++i) p.label(last.robots[i], look_of(scene, i));
  }
  p.title();
}

}  // namespace

Scene scene_of(const WorldConfig& config) {
  Scene scene;
  scene.field = config.field;
  scene.ball_radius = config.ball.radius;
  for (std::size_t i = 0; i < config.robots.size(); ++i) {
    const RobotConfig& rc = config.robots[i];
    scene.robots.push_back(
        {rc.name.empty() ? fmt::format("robot {}", i) : rc.name, rc.team, rc.length, rc.width});
  }
  return scene;
}

PixelSize picture_size(const Field& field, const RenderOptions& options) {
  check_options(options);
  const Vector2d half = drawn_half_extent(field);
  const double ppm = options.pixels_per_metre;
  const auto pixels = [ppm](double half_m) {
    return std::max(1, static_cast<int>(std::lround(2.0 * (half_m + picture_margin_m) * ppm)));
  };
  return {pixels(half.x()), pixels(half.y())};
}

Eigen::Vector2d to_pixel(const Field& field, const Eigen::Vector2d& p,
                         const RenderOptions& options) {
  // The field is symmetric about the centre spot, which lands on the picture's centre.
  const PixelSize size = picture_size(field, options);
  const double ppm = options.pixels_per_metre;
  return {size.width / 2.0 + p.x() * ppm, size.height / 2.0 - p.y() * ppm};
}

Colour trace_colour(const Scene& scene, int robot) {
  if (robot < 0) robot = 0;
  const auto index = static_cast<std::size_t>(robot);
  const Team team = look_of(scene, index).team;
  std::size_t k = 0;  // the robot's place among its team mates
  for (std::size_t i = 0; i < index; ++i) {
    if (look_of(scene, i).team == team) ++k;
  }
  // Hue shift in degrees and lightness: < 0 darker (towards black), > 0 lighter (towards white).
  struct Shade {
    double hue, light;
  };
  static constexpr std::array<Shade, 6> shades = {
      {{0, 0}, {18, -0.4}, {-18, 0.45}, {0, -0.6}, {10, 0.65}, {-10, -0.2}}};
  const Shade s = shades[k % shades.size()];
  Colour c = team_colour(team);
  if (s.hue != 0) c = rotate_hue(c, s.hue);
  if (s.light < 0) c = scaled(c, 1.0 + s.light);
  if (s.light > 0) c = mix(c, Colour{1.0, 1.0, 1.0, c.a}, s.light);
  return c;
}

void render_state_png(const Scene& scene, const Snapshot& state, const std::vector<Layer>& layers,
                      const std::filesystem::path& file, const RenderOptions& options) {
  for (const Layer& l : layers) detail::check_heatmap(l);  // before a file is created
  write_png(scene.field, file, options,
            [&](cairo_t* cr) { draw_state(cr, scene, state, layers, options); });
}

void render_state_svg(const Scene& scene, const Snapshot& state, const std::vector<Layer>& layers,
                      const std::filesystem::path& file, const RenderOptions& options) {
  for (const Layer& l : layers) detail::check_heatmap(l);  // before a file is created
  write_svg(scene.field, file, options,
            [&](cairo_t* cr) { draw_state(cr, scene, state, layers, options); });
}

void render_trace_png(const Scene& scene, const std::vector<Snapshot>& run,
                      const std::filesystem::path& file, const RenderOptions& options) {
  write_png(scene.field, file, options,
            [&](cairo_t* cr) { draw_trace(cr, scene, run, {}, options); });
}

void render_trace_png(const Scene& scene, const std::vector<Snapshot>& run,
                      const std::vector<Layer>& underlays, const std::filesystem::path& file,
                      const RenderOptions& options) {
  for (const Layer& l : underlays) detail::check_heatmap(l);  // before a file is created
  write_png(scene.field, file, options,
            [&](cairo_t* cr) { draw_trace(cr, scene, run, underlays, options); });
}

void render_trace_svg(const Scene& scene, const std::vector<Snapshot>& run,
                      const std::filesystem::path& file, const RenderOptions& options) {
  write_svg(scene.field, file, options,
            [&](cairo_t* cr) { draw_trace(cr, scene, run, {}, options); });
}

}  // namespace csf::sim
