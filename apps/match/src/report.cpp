// csf report's figures (csf/match/report.hpp).
#include "csf/match/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include <csf/error.hpp>
#include <csf/model/geometry.hpp>

#include "csf/match/match_log.hpp"

namespace csf::match {

using nlohmann::json;

MatchLogData read_match_log(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(ErrorCode::io, "cannot read the match log " + file.string());
  MatchLogData out;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  if (lines.empty()) throw Error(ErrorCode::config_invalid, file.string() + ": empty log");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    json j = json::parse(lines[i], nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
      if (i + 1 == lines.size() && i > 0) {  // killed while writing the last line
        out.truncated = true;
        break;
      }
      throw Error(ErrorCode::config_invalid,
                  fmt::format("{}:{}: not a JSON object: a csf match log has one per line",
                              file.string(), i + 1));
    }
    if (i == 0) {
      if (j.value("format", "") != kLogFormat) {
        throw Error(ErrorCode::config_invalid,
                    fmt::format("{}:1: not a csf match log (no \"format\": \"{}\")", file.string(),
                                kLogFormat));
      }
      if (j.value("version", 0) != kLogVersion) {
        throw Error(ErrorCode::config_invalid,
                    fmt::format("{}:1: log version {} (this csf reads version {})", file.string(),
                                j.value("version", 0), kLogVersion));
      }
      out.header = std::move(j);
    } else if (j.contains("summary")) {
      out.summary = std::move(j);
    } else {
      out.cycles.push_back(std::move(j));
    }
  }
  return out;
}

namespace {

// The counts behind Table I, Table II and the localization error of the team whose player
// records are under `key` in every cycle; `goalkeeper` is the shirt number that holds no field
// role.
TeamTally team_tally(const std::vector<json>& cycles, const char* key, int goalkeeper) {
  TeamTally r;
  for (const char* role : {"active", "strategic", "support"}) r.roles[role];
  // Per field player: its role in the previous cycle and since when it held it.
  struct Holding {
    std::string role;
    int cycles = 0;
  };
  std::map<int, Holding> holding;
  const auto end_holding = [&](const Holding& h) {
    TeamTally::Role& f = r.roles[h.role];
    ++f.holdings;
    f.held_cycles += h.cycles;
  };
  for (const json& c : cycles) {
    std::map<std::string, int> holders;
    for (const json& p : c.at(key)) {
      const int number = p.at("number").get<int>();
      const std::string role = p.at("role").get<std::string>();
      const std::string module = p.at("module").get<std::string>();
      ++r.module_cycles[role][module.empty() ? "(none)" : module];
      if (number != goalkeeper) {
        ++holders[role];
        Holding& h = holding[number];
        if (h.cycles > 0 && h.role != role) {
          end_holding(h);
          ++r.roles[h.role].changes;
          ++r.roles[role].changes;
          h.cycles = 0;
        }
        h.role = role;
        ++h.cycles;
      }
      if (p.at("localized").get<bool>()) {
        const auto& t = p.at("truth");
        const auto& b = p.at("pose");
        r.error_sum_m += std::hypot(t.at(0).get<double>() - b.at(0).get<double>(),
                                    t.at(1).get<double>() - b.at(1).get<double>());
        r.error_sum_rad +=
            std::abs(model::normalize_angle(t.at(2).get<double>() - b.at(2).get<double>()));
        ++r.localized_records;
      }
    }
    for (const auto& [role, n] : holders) {
      if (n > 1) ++r.roles[role].duplicated_cycles;
    }
  }
  for (const auto& [number, h] : holding) {
    if (h.cycles > 0) end_holding(h);
  }
  return r;
}

// A log of a match against a second CS Freiburg team records its players; one without the key
// (older logs, rushers, none) or with only empty lists has no second team to report.
bool has_opponent_players(const std::vector<json>& cycles) {
  return std::any_of(cycles.begin(), cycles.end(), [](const json& c) {
    const auto it = c.find("opponent_players");
    return it != c.end() && it->is_array() && !it->empty();
  });
}

json roles_json(const std::map<std::string, RoleFigures>& roles) {
  json out = json::object();
  for (const auto& [role, f] : roles) {
    out[role] = {{"kept_mean_s", f.kept_mean_s},
                 {"not_unique_per_change_s", f.not_unique_per_change_s},
                 {"changes", f.changes}};
  }
  return out;
}

std::string tables_text(const std::map<std::string, RoleFigures>& roles,
                        const std::map<std::string, std::map<std::string, double>>& skills) {
  std::string out =
      "\nTable I — roles (paper, RoboCup 2001: kept 5.4 / 5.7 / 8.1 s, not unique 0.106 / "
      "0.076 / 0.075 s for active / strategic / support)\n";
  out += fmt::format("  {:<10} {:>12} {:>26} {:>8}\n", "role", "kept (s)",
                     "not unique per change (s)", "changes");
  for (const char* role : {"active", "strategic", "support"}) {
    const auto it = roles.find(role);
    if (it == roles.end()) continue;
    out += fmt::format("  {:<10} {:>12.1f} {:>26.2f} {:>8}\n", role, it->second.kept_mean_s,
                       it->second.not_unique_per_change_s, it->second.changes);
  }
  out += "\nTable II — share of time per module and role (%)\n";
  for (const auto& [role, modules] : skills) {
    out += fmt::format("  {}:", role);
    std::vector<std::pair<double, std::string>> sorted;
    for (const auto& [m, p] : modules) sorted.emplace_back(-p, m);
    std::sort(sorted.begin(), sorted.end());
    for (const auto& [p, m] : sorted) out += fmt::format(" {} {:.0f}", m, -p);
    out += "\n";
  }
  return out;
}

std::string localization_text(double error_m, double error_deg) {
  return fmt::format("localization error: {:.3f} m, {:.2f}° (mean over localized players)\n",
                     error_m, error_deg);
}

// The opponent as the header describes it (docs/match.md); older logs name it only. A key of
// the wrong type counts as missing: the description is for people, not worth refusing a log.
std::string opponent_description(const json& header) {
  const auto text = [](const json& j, const char* key, const std::string& fallback) {
    const auto it = j.find(key);
    return it != j.end() && it->is_string() ? it->get<std::string>() : fallback;
  };
  const auto number = [](const json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
  };
  const std::string name = text(header, "opponent", "opponent");
  const auto rushers = header.find("rushers");
  if (name != "rushers" || rushers == header.end() || !rushers->is_object()) return name;
  const std::string perception = text(*rushers, "perception", "?");
  const double speed = number(*rushers, "speed");
  // Charging rushers are a different opponent; logs from before the key was written were
  // played by them, but say nothing (docs/match.md).
  const auto charge = rushers->find("charge");
  const char* charging =
      charge != rushers->end() && charge->is_boolean() && charge->get<bool>() ? ", charging" : "";
  if (perception != "camera") {
    return fmt::format("rushers ({}; {:g} m/s{})", perception, speed, charging);
  }
  return fmt::format("rushers (camera {:g}°, {:g} m; {:g} m/s{})",
                     number(*rushers, "camera_fov_deg"), number(*rushers, "camera_range"), speed,
                     charging);
}

void set_own_figures(Report& r, TeamFigures own) {
  r.roles = std::move(own.roles);
  r.skills = std::move(own.skills);
  r.mean_error_m = own.mean_error_m;
  r.mean_error_deg = own.mean_error_deg;
  r.tally = std::move(own.tally);
}

}  // namespace

void TeamTally::add(const TeamTally& other) {
  for (const auto& [role, o] : other.roles) {
    Role& f = roles[role];
    f.holdings += o.holdings;
    f.held_cycles += o.held_cycles;
    f.duplicated_cycles += o.duplicated_cycles;
    f.changes += o.changes;
  }
  for (const auto& [role, modules] : other.module_cycles) {
    for (const auto& [module, n] : modules) module_cycles[role][module] += n;
  }
  error_sum_m += other.error_sum_m;
  error_sum_rad += other.error_sum_rad;
  localized_records += other.localized_records;
}

TeamFigures figures_of(const TeamTally& tally, double period_s) {
  TeamFigures r;
  r.tally = tally;
  for (const auto& [role, t] : tally.roles) {
    RoleFigures& f = r.roles[role];
    f.changes = static_cast<int>(t.changes);
    if (t.holdings > 0) {
      f.kept_mean_s =
          static_cast<double>(t.held_cycles) / static_cast<double>(t.holdings) * period_s;
    }
    if (t.changes > 0) {
      f.not_unique_per_change_s =
          static_cast<double>(t.duplicated_cycles) * period_s / static_cast<double>(t.changes);
    }
  }
  for (const auto& [role, modules] : tally.module_cycles) {
    std::int64_t in_role = 0;
    for (const auto& [module, n] : modules) in_role += n;
    for (const auto& [module, n] : modules) {
      r.skills[role][module] =
          100.0 * static_cast<double>(n) / static_cast<double>(std::max<std::int64_t>(1, in_role));
    }
  }
  if (tally.localized_records > 0) {
    const auto n = static_cast<double>(tally.localized_records);
    r.mean_error_m = tally.error_sum_m / n;
    r.mean_error_deg = tally.error_sum_rad / n * 180.0 / std::numbers::pi;
  }
  return r;
}

Report compute_report(const MatchLogData& log) {
  Report r;
  r.truncated = log.truncated;
  r.against = opponent_description(log.header);
  const double period = log.header.value("period_s", 0.1);
  // Both CS Freiburg teams give their goalkeeper shirt 1 (docs/match.md).
  const int goalkeeper = log.header.value("goalkeeper", 1);
  r.period_s = period;
  if (const auto it = log.header.find("seed"); it != log.header.end() && it->is_number_integer()) {
    r.seed = it->get<std::int64_t>();
  }
  set_own_figures(r, figures_of(team_tally(log.cycles, "players", goalkeeper), period));
  if (has_opponent_players(log.cycles)) {
    r.opponent = figures_of(team_tally(log.cycles, "opponent_players", goalkeeper), period);
  }
  for (const json& c : log.cycles) {
    for (const json& e : c.at("events")) {
      if (e.value("kind", "") != "penalty_area_violation") continue;
      const std::string team = e.value("team", "");
      if (team == "own") ++r.own_penalty_violations;
      if (team == "opponent") ++r.opponent_penalty_violations;
    }
    r.failures += c.at("failures").size();
  }
  if (!log.cycles.empty()) {
    const json& last = log.cycles.back();
    r.own = last.at("score")[0].get<int>();
    r.opp = last.at("score")[1].get<int>();
    r.ball_observations = last.at("ball_filter").at("observations").get<std::uint64_t>();
    r.ball_rejected = last.at("ball_filter").at("rejected").get<std::uint64_t>();
    r.duration_s = last.at("t").get<double>() + period;
    r.wall_s = last.at("wall_s").get<double>();
  }
  if (log.summary) {
    r.own = log.summary->at("score")[0].get<int>();
    r.opp = log.summary->at("score")[1].get<int>();
    r.wall_s = log.summary->at("wall_s").get<double>();
  }
  r.realtime_factor = r.wall_s > 0.0 ? r.duration_s / r.wall_s : 0.0;
  return r;
}

json to_json(const Report& r) {
  const double rejected_percent =
      r.ball_observations > 0
          ? 100.0 * static_cast<double>(r.ball_rejected) / static_cast<double>(r.ball_observations)
          : 0.0;
  json out{
      {"score", {{"own", r.own}, {"opp", r.opp}}},
      {"against", r.against},
      {"roles", roles_json(r.roles)},
      {"skills", r.skills},
      {"ball_filter",
       {{"observations", r.ball_observations},
        {"rejected", r.ball_rejected},
        {"rejected_percent", rejected_percent}}},
      {"localization", {{"mean_error_m", r.mean_error_m}, {"mean_error_deg", r.mean_error_deg}}},
      {"duration_s", r.duration_s},
      {"realtime_factor", r.realtime_factor},
      {"failures", r.failures},
      {"own_penalty_area_violations", r.own_penalty_violations},
      {"opponent_penalty_area_violations", r.opponent_penalty_violations},
      {"truncated", r.truncated}};
  if (r.opponent) {
    out["opponent"] = {{"roles", roles_json(r.opponent->roles)},
                       {"skills", r.opponent->skills},
                       {"localization",
                        {{"mean_error_m", r.opponent->mean_error_m},
                         {"mean_error_deg", r.opponent->mean_error_deg}}}};
  }
  return out;
}

std::string to_text(const Report& r) {
  std::string out = fmt::format("score {}:{} (CS Freiburg : {}) after {:.1f} s", r.own, r.opp,
                                r.against, r.duration_s);
  if (r.truncated) out += " (the log ends early: the last line was cut off)";
  out += fmt::format("\nsimulated {:.1f} s in {:.1f} s wall time: {:.1f}× real time\n",
                     r.duration_s, r.wall_s, r.realtime_factor);
  out += tables_text(r.roles, r.skills);
  const double rejected = r.ball_observations > 0 ? 100.0 * static_cast<double>(r.ball_rejected) /
                                                        static_cast<double>(r.ball_observations)
                                                  : 0.0;
  out += fmt::format(
      "\nball observations: {}, rejected by the Markov filter: {} ({:.2f} %; paper 0.8 %)\n",
      r.ball_observations, r.ball_rejected, rejected);
  out += localization_text(r.mean_error_m, r.mean_error_deg);
  out += fmt::format(
      "component failures: {}; 10-second violations by CS Freiburg: {}, by the opponent: {}\n",
      r.failures, r.own_penalty_violations, r.opponent_penalty_violations);
  if (r.opponent) {
    out += "\nThe opponent, a second CS Freiburg team:\n";
    out += tables_text(r.opponent->roles, r.opponent->skills);
    out += "\n" + localization_text(r.opponent->mean_error_m, r.opponent->mean_error_deg);
  }
  return out;
}

Report combine_reports(const std::vector<Report>& reports) {
  if (reports.empty()) throw Error(ErrorCode::config_invalid, "no match reports to combine");
  Report total;
  total.period_s = reports.front().period_s;
  total.against = reports.front().against;
  std::optional<TeamTally> second;
  for (const Report& r : reports) {
    if (std::abs(r.period_s - total.period_s) > 1e-9) {
      throw Error(ErrorCode::config_invalid,
                  fmt::format("the logs have different cycle periods ({} s and {} s): their "
                              "tables cannot be pooled",
                              total.period_s, r.period_s));
    }
    if (r.against != total.against) total.against = "various opponents";
    total.own += r.own;
    total.opp += r.opp;
    total.ball_observations += r.ball_observations;
    total.ball_rejected += r.ball_rejected;
    total.duration_s += r.duration_s;
    total.wall_s += r.wall_s;
    total.failures += r.failures;
    total.own_penalty_violations += r.own_penalty_violations;
    total.opponent_penalty_violations += r.opponent_penalty_violations;
    total.truncated = total.truncated || r.truncated;
    total.tally.add(r.tally);
    if (r.opponent) {
      if (!second) second.emplace();
      second->add(r.opponent->tally);
    }
  }
  set_own_figures(total, figures_of(total.tally, total.period_s));
  if (second) total.opponent = figures_of(*second, total.period_s);
  total.realtime_factor = total.wall_s > 0.0 ? total.duration_s / total.wall_s : 0.0;
  return total;
}

json series_json(const std::vector<SeriesMatch>& matches, const Report& total,
                 const std::vector<SeriesProblem>& left_out) {
  json out = to_json(total);
  out["matches"] = json::array();
  for (const SeriesMatch& m : matches) {
    const Report& r = m.report;
    out["matches"].push_back({{"log", m.log.string()},
                              {"seed", r.seed ? json(*r.seed) : json(nullptr)},
                              {"score", {{"own", r.own}, {"opp", r.opp}}},
                              {"own_penalty_area_violations", r.own_penalty_violations},
                              {"opponent_penalty_area_violations", r.opponent_penalty_violations},
                              {"failures", r.failures},
                              {"duration_s", r.duration_s},
                              {"realtime_factor", r.realtime_factor},
                              {"truncated", r.truncated}});
  }
  if (!left_out.empty()) {
    out["left_out"] = json::array();
    for (const SeriesProblem& p : left_out) {
      out["left_out"].push_back({{"log", p.log.string()}, {"error", p.error}});
    }
  }
  return out;
}

std::string series_text(const std::vector<SeriesMatch>& matches, const Report& total,
                        const std::vector<SeriesProblem>& left_out) {
  std::string out;
  for (const SeriesMatch& m : matches) {
    const Report& r = m.report;
    out += fmt::format(
        "{}{}: {}:{}, 10-second violations {} (CS Freiburg) {} (opponent), {} "
        "failures, {:.1f}× real time{}\n",
        m.log.string(), r.seed ? fmt::format(" (seed {})", *r.seed) : "", r.own, r.opp,
        r.own_penalty_violations, r.opponent_penalty_violations, r.failures, r.realtime_factor,
        r.truncated ? ", log cut off" : "");
  }
  for (const SeriesProblem& p : left_out) {
    out += fmt::format("{}: left out: {}\n", p.log.string(), p.error);
  }
  out += fmt::format("\n{} matches{}, pooled:\n", matches.size(),
                     left_out.empty() ? "" : fmt::format(" ({} logs left out)", left_out.size()));
  return out + to_text(total);
}

PairedComparison compare_series(const std::vector<SeriesMatch>& series,
                                const std::vector<SeriesMatch>& baseline) {
  PairedComparison c;
  std::vector<bool> used(baseline.size(), false);
  std::vector<double> deltas;
  for (const SeriesMatch& m : series) {
    std::size_t partner = baseline.size();
    for (std::size_t k = 0; k < baseline.size() && m.report.seed; ++k) {
      if (!used[k] && baseline[k].report.seed == m.report.seed) {
        partner = k;
        break;
      }
    }
    if (partner == baseline.size()) {
      c.unpaired.push_back(m.log);
      continue;
    }
    used[partner] = true;
    const Report& a = m.report;
    const Report& b = baseline[partner].report;
    c.goal_difference += a.own - a.opp;
    c.baseline_goal_difference += b.own - b.opp;
    c.violations += a.own_penalty_violations;
    c.baseline_violations += b.own_penalty_violations;
    deltas.push_back(static_cast<double>((a.own - a.opp) - (b.own - b.opp)));
  }
  for (std::size_t k = 0; k < baseline.size(); ++k) {
    if (!used[k]) c.unpaired.push_back(baseline[k].log);
  }
  c.paired = static_cast<int>(deltas.size());
  if (c.paired == 0) return c;
  const double n = static_cast<double>(c.paired);
  c.goal_difference /= n;
  c.baseline_goal_difference /= n;
  for (const double d : deltas) c.delta += d / n;
  if (c.paired > 1) {
    double squares = 0.0;
    for (const double d : deltas) squares += (d - c.delta) * (d - c.delta);
    c.standard_error = std::sqrt(squares / (n - 1.0)) / std::sqrt(n);
  }
  return c;
}

json to_json(const PairedComparison& c) {
  json unpaired = json::array();
  for (const auto& p : c.unpaired) unpaired.push_back(p.string());
  return {{"paired", c.paired},
          {"goal_difference_per_match", c.goal_difference},
          {"baseline_goal_difference_per_match", c.baseline_goal_difference},
          {"delta_per_match", c.delta},
          {"standard_error", c.standard_error},
          {"own_penalty_area_violations", c.violations},
          {"baseline_own_penalty_area_violations", c.baseline_violations},
          {"unpaired", unpaired}};
}

std::string to_text(const PairedComparison& c, const std::string& baseline_name) {
  std::string out =
      fmt::format("\nAgainst the baseline {}: {} matches paired by seed", baseline_name, c.paired);
  if (!c.unpaired.empty()) out += fmt::format(", {} logs without a partner", c.unpaired.size());
  out += "\n";
  if (c.paired == 0) return out + "  nothing to compare: no seed is in both series\n";
  out += fmt::format(
      "  goal difference per match {:+.2f}, baseline {:+.2f}: change {:+.2f} ± {:.2f} (standard "
      "error of the paired differences)\n",
      c.goal_difference, c.baseline_goal_difference, c.delta, c.standard_error);
  out += fmt::format("  10-second violations by CS Freiburg {}, baseline {}\n", c.violations,
                     c.baseline_violations);
  return out;
}

}  // namespace csf::match
