// The skill shares of `csf report --plots` (skills.png): Table II of the paper as bars — per
// role, the percent of that role's cycles in which each module was selected, from
// compute_report. Where each bar goes is skill_chart_layout's (csf/match/plot_layout.hpp).
#include <fmt/format.h>

#include "chart_canvas.hpp"
#include "csf/match/plot_layout.hpp"
#include "csf/match/report_plots.hpp"
#include "plot_charts.hpp"

namespace csf::match::detail {

namespace {

constexpr sim::Colour ink{0.1, 0.1, 0.1};
constexpr sim::Colour track{0.93, 0.93, 0.93};  // 0 to 100 %, behind each bar
constexpr sim::Colour grid{0.8, 0.8, 0.8};

}  // namespace

void write_skill_shares(const Report& report, const PlotData& data,
                        const std::filesystem::path& file) {
  const SkillChartLayout l = skill_chart_layout(report.skills);
  Canvas canvas(l.width, l.height);
  canvas.text(
      fmt::format("Share of time per module and role (Table II): % of the role's cycles, "
                  "{}–{}",
                  clock(data.cycles.front().t), clock(data.cycles.back().t + data.period_s)),
      12, 24, 15, ink, Align::left, true);
  for (const SkillHeading& h : l.headings) {
    canvas.text(h.role, 12, h.baseline, 14, ink, Align::left, true);
  }
  for (const SkillBar& b : l.bars) {
    const double full = l.bars_left + 100.0 * l.bar_scale;
    canvas.fill_rect(l.bars_left, b.top, full, b.bottom, track);
    for (double p : {25.0, 50.0, 75.0}) {  // quarter marks, so shares can be read off
      const double x = l.bars_left + p * l.bar_scale;
      canvas.line(x, b.top, x, b.bottom, grid, 1.0);
    }
    canvas.fill_rect(b.left, b.top, b.right, b.bottom, role_colour(b.role));
    canvas.text(b.module, l.bars_left - 8, b.bottom - 3.5, 12, ink, Align::right);
    canvas.text(fmt::format("{:.1f} %", b.percent), b.right + 6, b.bottom - 3.5, 12, ink);
  }
  canvas.write_png(file);
}

}  // namespace csf::match::detail
