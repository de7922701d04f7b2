#pragma once
// Pictures of the simulated world (Cairo; no Cairo type in this header): one state as PNG or SVG
// — field, walls or poles, lines, coloured goals, robots with names and heading ticks in team
// colours, the ball, and optional extra layers (laser beams, percepts) — and a whole run as a
// trace of robot and ball paths, like Fig. 18 of the paper. People debug by looking.
//
//   auto scene = csf::sim::scene_of(world.config());
//   csf::sim::render_state_png(scene, csf::sim::snapshot(world), {}, "state.png");
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "csf/sim/config.hpp"
#include "csf/sim/field.hpp"
#include "csf/sim/scenario.hpp"

namespace csf::sim {

struct Colour {
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;  // each in [0, 1]
};

/// A scalar field over a grid of square cells (a position probability grid, Fig. 8), drawn as a
/// heat map in the layer's colour: each cell's opacity is its value over the largest value, times
/// the colour's alpha, raised to `gamma` (below 1 lifts faint cells: a probability grid's second
/// mode can be a thousand times below its peak and still matter). Cell (ix, iy) covers [x_min +
/// ix·cell, +cell) × [y_min + iy·cell, +cell); values are row-major (iy · columns + ix). Drawn over
/// the field, under the robots.
struct Heatmap {
  double x_min = 0.0, y_min = 0.0;  // m, corner of cell (0, 0)
  double cell = 0.1;                // m
  int columns = 0, rows = 0;
  std::vector<double> values;  // columns × rows, ≥ 0
  double gamma = 1.0;          // > 0
};

/// Extra things to draw over a state, in world coordinates: segments (laser beams, a line
/// detection) and points (percepts, particles). Drawn in order, after the robots and the ball.
struct Layer {
  std::string name;  // for the SVG reader and the legend; not drawn
  Colour colour{1.0, 0.0, 0.0, 0.8};
  double line_width_m = 0.01;    // of segments
  double point_radius_m = 0.05;  // of points
  std::vector<Segment> segments;
  std::vector<Eigen::Vector2d> points;
  std::optional<Heatmap> heatmap;  // a wrong size (values ≠ columns × rows) is csf::Error
};

/// What does not change during a run: the field, the ball size and the robots' looks.
struct RobotLook {
  std::string name;
  Team team = Team::own;
  double length = 0.45, width = 0.42;  // m
};
struct Scene {
  Field field;
  double ball_radius = 0.11;
  std::vector<RobotLook> robots;  // index i draws Snapshot::robots[i]
};
Scene scene_of(const WorldConfig& config);

struct RenderOptions {
  // The 9 × 5 m field with walls spans 10.4 × 5.4 m (goals and walls included); with the 0.3 m
  // margin all round that is 880 × 480 px. The 2002 variant (1 m runoff, hall barrier): 960 × 640.
  double pixels_per_metre = 80.0;  // in (0, 1000]; otherwise csf::Error(config_invalid)
  bool labels = true;              // robot names next to the robots
  std::string title;               // top left, e.g. the scenario and the time; empty: none
  bool ball = true;                // draw Snapshot::ball (off for pictures of estimates)
};

/// The state colours, fixed so that tests and people can find things by colour.
namespace colours {
inline constexpr Colour ball{1.0, 0.45, 0.0};
inline constexpr Colour own{0.0, 0.75, 0.95};       // cyan markers (own team)
inline constexpr Colour opponent{0.95, 0.15, 0.6};  // magenta markers (opponents)
inline constexpr Colour carpet{0.12, 0.5, 0.2};
inline constexpr Colour line{1.0, 1.0, 1.0};          // white markings
inline constexpr Colour yellow_goal{1.0, 0.85, 0.1};  // inside of the yellow goal
inline constexpr Colour blue_goal{0.15, 0.35, 0.9};   // inside of the blue goal
inline constexpr Colour wall{0.82, 0.82, 0.8};        // boundary walls and the hall barrier
inline constexpr Colour pole{0.12, 0.12, 0.12};       // the 2002 boundary poles
inline constexpr Colour background{1.0, 1.0, 1.0};    // outside the walls or the hall
}  // namespace colours

/// The margin around the field in a picture, in metres (scaled with pixels_per_metre).
inline constexpr double picture_margin_m = 0.3;

/// Pixel size of a picture of `field`: everything drawn of it (playing area, goals, walls or
/// poles, the 2002 hall barrier) plus picture_margin_m all round. The centre spot is the middle.
struct PixelSize {
  int width = 0, height = 0;
};
PixelSize picture_size(const Field& field, const RenderOptions& options = {});
/// Where a world point lands in the picture, in pixels from the top left.
Eigen::Vector2d to_pixel(const Field& field, const Eigen::Vector2d& p,
                         const RenderOptions& options = {});

/// Throw csf::Error(io) "<file>: cannot write picture: <reason>" if the file cannot be written,
/// csf::Error(config_invalid) on a bad pixels_per_metre. Same inputs, same bytes (SVG included:
/// Cairo's process-wide surface numbers are renumbered). Robots beyond Scene::robots are drawn
/// as own robots of the default size named "robot <index>".
void render_state_png(const Scene& scene, const Snapshot& state, const std::vector<Layer>& layers,
                      const std::filesystem::path& file, const RenderOptions& options = {});
void render_state_svg(const Scene& scene, const Snapshot& state, const std::vector<Layer>& layers,
                      const std::filesystem::path& file, const RenderOptions& options = {});
/// The run: each robot's path as a polyline in its own shade of the team colour, from a hollow
/// circle at the start to its box at the end, and the ball's path with a dot every second (at
/// the first state and whenever a new whole second of Snapshot::t begins), the ball where it
/// ended. A path is cut where a thing jumps (faster than 8 m/s, ≥ 0.25 m: put somewhere by the
/// referee), so no line crosses the field there. The field is faded so that the paths stand out.
void render_trace_png(const Scene& scene, const std::vector<Snapshot>& run,
                      const std::filesystem::path& file, const RenderOptions& options = {});
void render_trace_svg(const Scene& scene, const std::vector<Snapshot>& run,
                      const std::filesystem::path& file, const RenderOptions& options = {});
/// As above, with layers drawn over the faded field and under every path: what the paths are
/// compared with (an estimate of the ball, other robots' faint traces). A wrong heatmap size is
/// csf::Error(config_invalid), before the file is created.
void render_trace_png(const Scene& scene, const std::vector<Snapshot>& run,
                      const std::vector<Layer>& underlays, const std::filesystem::path& file,
                      const RenderOptions& options = {});

/// The shade of robot `robot`'s trace: the first robot of a team (in Scene::robots order) gets
/// the team colour itself, its team mates other shades of it (darker, lighter, a little bluer or
/// greener), distinct for the first six of a team. Robots beyond Scene::robots count as own.
Colour trace_colour(const Scene& scene, int robot);

/// A PNG read back (for tests and tools): colours not premultiplied, row by row from the top left.
struct Picture {
  int width = 0, height = 0;
  std::vector<Colour> pixels;  // width × height
  /// The colour of pixel (x, y), counted from the top left; empty outside the picture.
  std::optional<Colour> at(int x, int y) const;
};
/// Empty if the file cannot be read as a PNG.
std::optional<Picture> read_png(const std::filesystem::path& png);
/// One pixel of a PNG: read_png(png)->at(x, y). Empty if the file cannot be read or (x, y) is
/// outside it. Reads the whole file each time; for many pixels, use read_png once.
std::optional<Colour> pixel_at(const std::filesystem::path& png, int x, int y);

}  // namespace csf::sim
