// Reading the pictures' data out of a match log (plot_data.hpp).
#include "plot_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include <csf/error.hpp>

namespace csf::match::detail {

namespace {

using nlohmann::json;

Eigen::Vector2d point(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>()};
}
model::Pose2D pose(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

PlotCycle cycle_of(const json& c) {
  PlotCycle out;
  out.t = c.at("t").get<double>();
  out.half = c.value("half", 1);
  out.ball = point(c.at("ball"));
  if (const auto it = c.find("global_ball"); it != c.end() && !it->is_null()) {
    out.global_ball = point(*it);
  }
  for (const json& o : c.value("opponents", json::array())) out.opponents.push_back(pose(o));
  for (const json& p : c.at("players")) {
    out.players.push_back(
        {p.at("number").get<int>(), pose(p.at("truth")), p.at("role").get<std::string>()});
  }
  for (const json& e : c.value("events", json::array())) {
    out.events.push_back(
        {e.value("t", out.t), e.at("kind").get<std::string>(), e.value("team", std::string())});
  }
  return out;
}

bool finite(const Eigen::Vector2d& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}

}  // namespace

PlotData plot_data(const MatchLogData& log) {
  PlotData out;
  try {
    out.field = log.header.value("field", std::string("2001"));
    out.opponent = log.header.value("opponent", std::string());
    out.period_s = log.header.value("period_s", 0.1);
    out.goalkeeper = log.header.value("goalkeeper", 1);
  } catch (const json::exception& e) {
    throw Error(ErrorCode::config_invalid, fmt::format("the log's header: {}", e.what()));
  }
  if (!(std::isfinite(out.period_s) && out.period_s > 0.0)) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("the log's header: period_s = {} must be positive", out.period_s));
  }
  std::set<int> numbers;
  out.cycles.reserve(log.cycles.size());
  for (std::size_t i = 0; i < log.cycles.size(); ++i) {
    const json& c = log.cycles[i];
    // Cycle lines start on line 2 of the log; the number is the cycle's own if it has one.
    const auto which = [&] {
      return c.contains("cycle") && c["cycle"].is_number_integer()
                 ? fmt::format("cycle {}", c["cycle"].get<long>())
                 : fmt::format("the cycle on line {}", i + 2);
    };
    try {
      out.cycles.push_back(cycle_of(c));
    } catch (const json::exception& e) {
      throw Error(ErrorCode::config_invalid,
                  fmt::format("{} of the log cannot be drawn: {}", which(), e.what()));
    }
    const PlotCycle& pc = out.cycles.back();
    bool ok = std::isfinite(pc.t) && finite(pc.ball);
    for (const PlotPlayer& p : pc.players) ok = ok && finite(p.truth.position());
    if (!ok) {
      throw Error(
          ErrorCode::config_invalid,
          fmt::format("{} of the log cannot be drawn: a time or position is not finite", which()));
    }
    for (const PlotPlayer& p : pc.players) {
      if (p.number != out.goalkeeper) numbers.insert(p.number);
    }
  }
  out.field_players.assign(numbers.begin(), numbers.end());
  return out;
}

}  // namespace csf::match::detail
