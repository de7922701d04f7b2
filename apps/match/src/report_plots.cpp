// csf report --plots (csf/match/report_plots.hpp): the entry point, the colours and the trace
// pictures. The traces are csf::sim's run trace (true paths of the own players and the ball,
// like Fig. 18 of the paper) with the global model's ball and the opponents drawn under them.
#include "csf/match/report_plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <system_error>

#include <csf/error.hpp>
#include <csf/sim/field.hpp>

#include "plot_charts.hpp"
#include "plot_data.hpp"

namespace csf::match {

namespace fs = std::filesystem;

sim::Colour role_colour(std::string_view role) {
  if (role == "active") return {0.9, 0.3, 0.15};
  if (role == "strategic") return {0.2, 0.45, 0.85};
  if (role == "support") return {0.25, 0.65, 0.3};
  if (role == "goalkeeper") return {0.85, 0.65, 0.1};
  if (role == "none") return {0.78, 0.78, 0.78};
  return {0.5, 0.5, 0.5};
}

sim::Colour event_colour(std::string_view kind, std::string_view team) {
  if (kind == "goal") return team == "own" ? plot_colours::own_goal : plot_colours::opponent_goal;
  if (kind == "kick_off") return {0.45, 0.45, 0.45};
  if (kind == "half_time" || kind == "full_time") return {0.0, 0.0, 0.0};
  if (kind == "penalty_area_violation") return {0.95, 0.55, 0.0};
  if (kind == "dropped_ball") return {0.55, 0.35, 0.15};
  if (kind == "ball_out") return {0.1, 0.6, 0.6};
  return {0.25, 0.25, 0.25};
}

namespace detail {

std::string clock(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

namespace {

// As csf::sim's trace does for its paths: a step faster than anything moves (8 m/s) and at
// least 0.25 m is a thing put somewhere (by the referee), or an estimate that jumped; no line.
bool jumped(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double dt) {
  return (b - a).norm() > std::max(0.25, 8.0 * dt);
}

// One window of cycles: [first, last) of data.cycles.
struct Window {
  std::size_t first = 0, last = 0;
  int half = 1;
  double start_s = 0.0;  // since the half began
};

std::vector<Window> windows_of(const PlotData& data, double window_s) {
  std::vector<Window> out;
  double half_start = 0.0;
  long index = -1;
  for (std::size_t i = 0; i < data.cycles.size(); ++i) {
    const PlotCycle& c = data.cycles[i];
    const bool new_half = out.empty() || c.half != out.back().half;
    if (new_half) half_start = c.t;
    // The small slack keeps a cycle at exactly 60.0 s (60.000000001 after sums) in its window.
    const long k =
        window_s > 0.0 ? static_cast<long>(std::floor((c.t - half_start) / window_s + 1e-9)) : 0;
    if (new_half || k != index) {
      out.push_back({i, i, c.half, static_cast<double>(k) * window_s});
      index = k;
    }
    out.back().last = i + 1;
  }
  // A half rarely ends on a window's edge (the last cycle of a 600 s half is at 601.8 s when
  // half time was called in the middle of play): a last window shorter than a quarter of the
  // window length joins the one before it rather than making a picture of a few cycles.
  const auto length = [&](const Window& w) {
    return data.cycles[w.last - 1].t + data.period_s - data.cycles[w.first].t;
  };
  for (std::size_t k = out.size(); k-- > 1;) {
    const bool last_of_half = k + 1 == out.size() || out[k + 1].half != out[k].half;
    if (last_of_half && out[k - 1].half == out[k].half && length(out[k]) < 0.25 * window_s) {
      out[k - 1].last = out[k].last;
      out.erase(out.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }
  return out;
}

sim::Layer opponents_layer(const PlotData& data, const Window& w) {
  sim::Layer layer;
  layer.name = "opponents";
  layer.colour = plot_colours::opponent_trace;
  layer.line_width_m = 0.015;
  for (std::size_t i = w.first + 1; i < w.last; ++i) {
    const PlotCycle& a = data.cycles[i - 1];
    const PlotCycle& b = data.cycles[i];
    for (std::size_t k = 0; k < std::min(a.opponents.size(), b.opponents.size()); ++k) {
      const Eigen::Vector2d p = a.opponents[k].position(), q = b.opponents[k].position();
      if (!jumped(p, q, b.t - a.t)) layer.segments.push_back({p, q});
    }
  }
  return layer;
}

sim::Layer global_ball_layer(const PlotData& data, const Window& w) {
  sim::Layer layer;
  layer.name = "global ball";
  layer.colour = plot_colours::global_ball;
  // Wider than the true ball's path (2 px and its casing): where the estimate is right, the
  // band shows on both sides of the orange line; where it is wrong, the band strays from it.
  layer.line_width_m = 0.1;
  layer.point_radius_m = 0.05;
  for (std::size_t i = w.first; i < w.last; ++i) {
    const PlotCycle& b = data.cycles[i];
    if (!b.global_ball) continue;
    layer.points.push_back(*b.global_ball);  // also shows a lone estimate between gaps
    if (i == w.first) continue;
    const PlotCycle& a = data.cycles[i - 1];
    if (a.global_ball && !jumped(*a.global_ball, *b.global_ball, b.t - a.t)) {
      layer.segments.push_back({*a.global_ball, *b.global_ball});
    }
  }
  return layer;
}

void write_trace(const PlotData& data, const sim::Field& field, const Window& w,
                 const fs::path& file) {
  // The own players of this window, by shirt number; the goalkeeper first as on the field.
  std::map<int, model::Pose2D> last_pose;  // a player missing in a cycle stays where it was
  for (std::size_t i = w.first; i < w.last; ++i) {
    for (const PlotPlayer& p : data.cycles[i].players) last_pose.try_emplace(p.number, p.truth);
  }
  sim::Scene scene;
  scene.field = field;
  for (const auto& [number, pose] : last_pose) {
    sim::RobotLook look;
    look.name =
        number == data.goalkeeper ? fmt::format("{} (keeper)", number) : fmt::format("{}", number);
    scene.robots.push_back(look);
  }
  std::vector<sim::Snapshot> run;
  run.reserve(w.last - w.first);
  for (std::size_t i = w.first; i < w.last; ++i) {
    const PlotCycle& c = data.cycles[i];
    for (const PlotPlayer& p : c.players) last_pose[p.number] = p.truth;
    sim::Snapshot s;
    s.t = c.t;
    s.ball.x = c.ball.x();
    s.ball.y = c.ball.y();
    for (const auto& [number, pose] : last_pose) s.robots.push_back(pose);
    run.push_back(std::move(s));
  }
  const double from = data.cycles[w.first].t;
  const double to = data.cycles[w.last - 1].t + data.period_s;
  sim::RenderOptions options;
  options.title = fmt::format(
      "half {}, {}–{}: ball true (orange) and global model (violet); CS Freiburg; {} (pale)",
      w.half, clock(from), clock(to), data.opponent.empty() ? "opponents" : data.opponent);
  sim::render_trace_png(scene, run, {opponents_layer(data, w), global_ball_layer(data, w)}, file,
                        options);
}

}  // namespace

void write_traces(const PlotData& data, const fs::path& dir, double window_s,
                  std::vector<fs::path>& written) {
  const sim::Field field = sim::Field::of_rules(data.field);
  for (const Window& w : windows_of(data, window_s)) {
    const fs::path file =
        dir / fmt::format("traces_h{}_{:04}s.png", w.half, std::lround(w.start_s));
    write_trace(data, field, w, file);
    written.push_back(file);
  }
}

}  // namespace detail

std::vector<fs::path> write_plots(const MatchLogData& log, const fs::path& dir,
                                  const PlotOptions& options) {
  const double window = options.trace_seconds;
  if (!(std::isfinite(window) && (window == 0.0 || window >= 1.0))) {
    throw Error(
        ErrorCode::config_invalid,
        fmt::format("trace window = {} s: must be 0 (one picture per half) or at least 1", window));
  }
  const detail::PlotData data = detail::plot_data(log);
  if (data.cycles.empty()) {
    throw Error(ErrorCode::config_invalid,
                "the log has no cycles (the match stopped before its first): nothing to plot");
  }
  Report report;
  try {
    report = compute_report(log);
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorCode::config_invalid, fmt::format("the log cannot be read: {}", e.what()));
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw Error(ErrorCode::io, fmt::format("{}: cannot create the plot directory: {}", dir.string(),
                                           ec ? ec.message() : "not a directory"));
  }
  std::vector<fs::path> written;
  detail::write_traces(data, dir, window, written);
  written.push_back(dir / "roles.png");
  detail::write_role_timeline(data, written.back());
  written.push_back(dir / "skills.png");
  detail::write_skill_shares(report, data, written.back());
  return written;
}

}  // namespace csf::match
