// The role timeline of `csf report --plots` (roles.png): per field player a row over the match
// time, coloured by the role it held each cycle; above the rows a strip with every referee
// event; goals as lines across all rows; a time axis and a legend. Where each thing goes is
// timeline_layout's (csf/match/plot_layout.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "chart_canvas.hpp"
#include "csf/match/plot_layout.hpp"
#include "csf/match/report_plots.hpp"
#include "plot_charts.hpp"

namespace csf::match::detail {

namespace {

constexpr sim::Colour ink{0.1, 0.1, 0.1};
constexpr sim::Colour track{0.93, 0.93, 0.93};  // a row where the player is not in the log

// Tick spacing: the smallest of these giving at most 12 ticks.
double tick_step(double span_s) {
  static constexpr std::array<double, 12> steps = {1,  2,   5,   10,  15,   30,
                                                   60, 120, 300, 600, 1200, 3600};
  for (double s : steps) {
    if (span_s / s <= 12.0) return s;
  }
  return steps.back();
}

std::string spaced(std::string s) {
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

void rows(Canvas& canvas, const PlotData& data, const TimelineLayout& l) {
  for (std::size_t row = 0; row < l.players.size(); ++row) {
    const int number = l.players[row];
    const double top = l.row_top(row), bottom = top + l.row_height;
    canvas.text(fmt::format("player {}", number), l.plot_left - 8, l.row_middle(row) + 4.5, 13, ink,
                Align::right);
    canvas.fill_rect(l.plot_left, top, l.plot_right, bottom, track);
    // Runs of one role: drawn as one rectangle each, so that a long match has few shapes.
    std::string role;
    double from = 0.0, to = 0.0;
    bool open = false;
    const auto flush = [&] {
      if (open) canvas.fill_rect(l.x_at(from), top, l.x_at(to), bottom, role_colour(role));
      open = false;
    };
    for (const PlotCycle& c : data.cycles) {
      const auto it = std::find_if(c.players.begin(), c.players.end(),
                                   [&](const PlotPlayer& p) { return p.number == number; });
      if (it == c.players.end()) {
        flush();
        continue;
      }
      if (!open || it->role != role || c.t > to + 0.5 * data.period_s) {
        flush();
        role = it->role;
        from = c.t;
        open = true;
      }
      to = c.t + data.period_s;
    }
    flush();
  }
}

void events(Canvas& canvas, const PlotData& data, const TimelineLayout& l) {
  canvas.text("events", l.plot_left - 8, l.events_bottom - 4, 12, ink, Align::right);
  canvas.outline_rect(l.plot_left, l.events_top, l.plot_right, l.events_bottom, track, 1.0);
  for (const PlotCycle& c : data.cycles) {
    for (const PlotEvent& e : c.events) {
      if (e.t < l.t_begin || e.t > l.t_end) continue;  // a hand-edited log; not over the labels
      const double x = l.x_at(e.t);
      canvas.line(x, l.events_top, x, l.events_bottom, event_colour(e.kind, e.team), 2.0);
      if (e.kind == "goal") {  // across every row: who scored, and what roles were held then
        canvas.line(x, l.events_bottom, x, l.axis_y, event_colour(e.kind, e.team), 2.0);
      }
    }
  }
}

void axis(Canvas& canvas, const TimelineLayout& l) {
  canvas.line(l.plot_left, l.axis_y, l.plot_right, l.axis_y, ink, 1.0);
  const double step = tick_step(l.t_end - l.t_begin);
  for (double t = std::ceil(l.t_begin / step - 1e-9) * step; t <= l.t_end + 1e-9; t += step) {
    const double x = l.x_at(t);
    canvas.line(x, l.axis_y, x, l.axis_y + 5, ink, 1.0);
    canvas.text(clock(t), x, l.axis_y + 18, 11, ink, Align::centre);
  }
}

// A line of legend items (swatch, name) from the left; items that do not fit are cut off.
void legend_line(Canvas& canvas, double y, const std::string& heading,
                 const std::vector<std::pair<std::string, sim::Colour>>& items, double width) {
  double x = 12;
  canvas.text(heading, x, y + 12, 12, ink, Align::left, true);
  x += canvas.text_width(heading, 12, true) + 10;
  for (const auto& [name, colour] : items) {
    const double w = 14 + 5 + canvas.text_width(name, 12) + 16;
    if (x + w > width) break;
    canvas.fill_rect(x, y + 1, x + 14, y + 15, colour);
    canvas.text(name, x + 19, y + 12, 12, ink);
    x += w;
  }
}

void legend(Canvas& canvas, const PlotData& data, const TimelineLayout& l) {
  std::set<std::string> seen;
  for (const PlotCycle& c : data.cycles) {
    for (const PlotPlayer& p : c.players) {
      if (p.number != data.goalkeeper) seen.insert(p.role);
    }
  }
  std::vector<std::pair<std::string, sim::Colour>> roles;
  for (const char* known : {"active", "strategic", "support", "goalkeeper", "none"}) {
    if (seen.erase(known) > 0) roles.emplace_back(known, role_colour(known));
  }
  for (const std::string& other : seen) {
    roles.emplace_back(other.empty() ? "(no role)" : other, role_colour(other));
  }
  legend_line(canvas, l.legend_top, "roles:", roles, l.width);

  std::vector<std::pair<std::string, sim::Colour>> kinds = {
      {"goal CS Freiburg", plot_colours::own_goal}, {"goal opponent", plot_colours::opponent_goal}};
  std::set<std::string> shown;
  for (const PlotCycle& c : data.cycles) {
    for (const PlotEvent& e : c.events) {
      if (e.kind != "goal" && shown.insert(e.kind).second) {
        kinds.emplace_back(spaced(e.kind), event_colour(e.kind));
      }
    }
  }
  legend_line(canvas, l.legend_top + 20, "events:", kinds, l.width);
}

}  // namespace

void write_role_timeline(const PlotData& data, const std::filesystem::path& file) {
  const double t_begin = data.cycles.front().t;
  const double t_end = data.cycles.back().t + data.period_s;
  const TimelineLayout l = timeline_layout(t_begin, t_end, data.field_players);
  Canvas canvas(l.width, l.height);
  canvas.text(fmt::format("Roles of the field players, {}–{} ({} cycles)", clock(t_begin),
                          clock(t_end), data.cycles.size()),
              12, 24, 15, ink, Align::left, true);
  rows(canvas, data, l);
  events(canvas, data, l);
  axis(canvas, l);
  legend(canvas, data, l);
  canvas.write_png(file);
}

}  // namespace csf::match::detail
