#pragma once
// Where things are drawn in the two charts of `csf report --plots` (csf/match/report_plots.hpp),
// in pixels from the top left: computed before drawing, so that the painter and the tests that
// read a chart back agree on where a role bar or a module's share is.
#include <map>
#include <string>
#include <vector>

namespace csf::match {

/// The role timeline: x is the time, one row per field player, an event strip above the rows, a
/// time axis under them and the legend at the bottom.
struct TimelineLayout {
  int width = 0, height = 0;
  double plot_left = 0.0, plot_right = 0.0;  // px, where t_begin and t_end are
  double t_begin = 0.0, t_end = 0.0;         // s
  double events_top = 0.0, events_bottom = 0.0;
  std::vector<int> players;  // shirt numbers, one row each, top to bottom
  double rows_top = 0.0;     // top of the first row
  double row_height = 0.0;   // the coloured bar
  double row_pitch = 0.0;    // from one row's top to the next's
  double axis_y = 0.0;       // the time axis line
  double legend_top = 0.0;

  double x_at(double t) const;
  double row_top(std::size_t row) const { return rows_top + static_cast<double>(row) * row_pitch; }
  double row_middle(std::size_t row) const { return row_top(row) + row_height / 2.0; }
};

/// t_end > t_begin (else one second is shown); players in the order of the rows.
TimelineLayout timeline_layout(double t_begin, double t_end, std::vector<int> players);

/// The skill shares: per role a heading, then one horizontal bar per module, longest first.
struct SkillBar {
  std::string role, module;
  double percent = 0.0;
  double left = 0.0, top = 0.0, right = 0.0, bottom = 0.0;  // px, the bar itself
};
struct SkillHeading {
  std::string role;
  double baseline = 0.0;  // px
};
struct SkillChartLayout {
  int width = 0, height = 0;
  double bars_left = 0.0;  // px where 0 % is
  double bar_scale = 0.0;  // px per percent
  std::vector<SkillHeading> headings;
  std::vector<SkillBar> bars;
};

/// Roles in the order active, strategic, support, goalkeeper, none, then any other by name;
/// within a role, modules by share (largest first), ties by name.
SkillChartLayout skill_chart_layout(
    const std::map<std::string, std::map<std::string, double>>& skills);

}  // namespace csf::match
