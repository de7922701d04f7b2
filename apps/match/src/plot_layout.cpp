// Chart layouts (csf/match/plot_layout.hpp): fixed sizes in pixels, chosen so that the labels in
// a 13 px sans font fit beside the bars and a whole match still reads on a 1200 px wide screen.
#include "csf/match/plot_layout.hpp"

#include <algorithm>
#include <array>
#include <string_view>
#include <utility>

namespace csf::match {

double TimelineLayout::x_at(double t) const {
  return plot_left + (t - t_begin) / (t_end - t_begin) * (plot_right - plot_left);
}

TimelineLayout timeline_layout(double t_begin, double t_end, std::vector<int> players) {
  TimelineLayout l;
  l.width = 1200;
  l.plot_left = 110.0;  // room for "player 10" left of the rows
  l.plot_right = 1180.0;
  l.t_begin = t_begin;
  l.t_end = t_end > t_begin ? t_end : t_begin + 1.0;
  l.events_top = 40.0;
  l.events_bottom = 58.0;
  l.players = std::move(players);
  l.rows_top = 70.0;
  l.row_height = 26.0;
  l.row_pitch = 34.0;
  l.axis_y = l.rows_top + static_cast<double>(l.players.size()) * l.row_pitch;
  l.legend_top = l.axis_y + 32.0;                          // under the tick labels
  l.height = static_cast<int>(l.legend_top) + 2 * 20 + 8;  // roles, then events
  return l;
}

namespace {

int role_rank(std::string_view role) {
  static constexpr std::array<std::string_view, 5> order = {"active", "strategic", "support",
                                                            "goalkeeper", "none"};
  const auto it = std::find(order.begin(), order.end(), role);
  return static_cast<int>(it - order.begin());  // others after the known ones
}

}  // namespace

SkillChartLayout skill_chart_layout(
    const std::map<std::string, std::map<std::string, double>>& skills) {
  SkillChartLayout l;
  l.width = 900;
  l.bars_left = 230.0;                           // module names right-aligned left of this
  l.bar_scale = (900.0 - 230.0 - 70.0) / 100.0;  // and "100 %" still fits after a full bar
  std::vector<std::string> roles;
  for (const auto& [role, modules] : skills) roles.push_back(role);
  std::stable_sort(roles.begin(), roles.end(), [](const std::string& a, const std::string& b) {
    return role_rank(a) < role_rank(b);  // std::map order (by name) among equal ranks
  });
  double y = 44.0;
  for (const std::string& role : roles) {
    l.headings.push_back({role, y + 16.0});
    y += 24.0;
    std::vector<std::pair<std::string, double>> modules(skills.at(role).begin(),
                                                        skills.at(role).end());
    std::stable_sort(modules.begin(), modules.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    for (const auto& [module, percent] : modules) {
      const double p = std::clamp(percent, 0.0, 100.0);
      l.bars.push_back(
          {role, module, percent, l.bars_left, y, l.bars_left + p * l.bar_scale, y + 16.0});
      y += 22.0;
    }
    y += 10.0;
  }
  l.height = static_cast<int>(y) + 10;
  return l;
}

}  // namespace csf::match
