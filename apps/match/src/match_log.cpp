// MatchLog (csf/match/match_log.hpp).
#include "csf/match/match_log.hpp"

#include <nlohmann/json.hpp>

#include <csf/error.hpp>
#include <csf/version.hpp>

namespace csf::match {

namespace {

using nlohmann::json;

json pose(const model::Pose2D& p) {
  return json::array({p.x, p.y, p.theta});
}
json point(const Eigen::Vector2d& p) {
  return json::array({p.x(), p.y()});
}

json events(const std::vector<sim::RefereeEvent>& list) {
  json out = json::array();
  for (const auto& e : list) {
    json j{{"t", e.t_s}, {"kind", sim::to_string(e.kind)}, {"text", e.text}};
    if (e.team) j["team"] = *e.team == sim::Team::own ? "own" : "opponent";
    if (e.robot >= 0) j["robot"] = e.robot;
    out.push_back(std::move(j));
  }
  return out;
}

// One record per player of a CS Freiburg team; the views are already in the world's frame.
json player_records(const std::vector<PlayerView>& views) {
  json out = json::array();
  for (const PlayerView& v : views) {
    out.push_back({{"number", v.number},
                   {"truth", pose(v.truth)},
                   {"pose", pose(v.believed)},
                   {"localized", v.localized},
                   {"ball", v.ball ? point(*v.ball) : json(nullptr)},
                   {"role", v.role},
                   {"utility", v.utility},
                   {"module", v.module},
                   {"activation", v.activation}});
  }
  return out;
}

}  // namespace

MatchLog::MatchLog(const std::filesystem::path& file, const Match& match)
    : file_(file), out_(file, std::ios::trunc) {
  if (!out_) throw Error(ErrorCode::io, "cannot write the match log " + file.string());
  const MatchOptions& o = match.options();
  json header{{"format", kLogFormat},
              {"version", kLogVersion},
              {"csf", CSF_VERSION},
              {"seed", o.seed},
              {"field", o.field},
              {"opponent", o.opponent},
              {"half_seconds", o.half_seconds},
              {"halves", o.halves},
              {"localization", o.localization},
              {"period_s", 0.1},
              {"players", json::array({1, 2, 3, 4})},
              {"goalkeeper", 1},
              // What decides the play besides the seed: a log says what it was played with.
              {"bump_defense", o.bump_defense_on()},
              {"opponent_heading_tactics", o.heading_tactics()},
              {"plan_iterations", o.plan_iterations}};
  if (o.opponent == "rushers") {
    header["rushers"] = {{"speed", o.rusher_speed},
                         {"perception", o.rusher_perception},
                         {"camera_fov_deg", o.rusher_camera_fov_deg},
                         {"camera_range", o.rusher_camera_range},
                         {"charge", o.rusher_charge}};
  }
  line(header.dump());
}

void MatchLog::cycle(const Match& match, double wall_s) {
  json players = player_records(match.players());
  json opponents = json::array();
  for (const auto& p : match.true_opponents()) opponents.push_back(pose(p));
  const auto global = match.global_ball();
  const auto filter = match.ball_filter();
  const sim::Score s = match.score();
  json record{
      {"cycle", match.cycle() - 1},
      {"t", csf::seconds(match.last_cycle().time)},
      {"wall_s", wall_s},
      {"half", match.half()},
      {"score", {s.own, s.opponent}},
      {"ball", point(match.true_ball())},
      {"opponents", opponents},
      {"players", players},
      {"global_ball", global ? point(*global) : json(nullptr)},
      {"ball_filter", {{"observations", filter.observations}, {"rejected", filter.rejected}}},
      {"failures", match.last_cycle().failures()},
      {"events", events(match.new_events())}};
  // Only a second CS Freiburg team has players to record. Leaving the key out otherwise keeps
  // a rushers' log as it was, and the addition purely additive: old readers ignore it (version 1).
  if (!match.opponent_players().empty()) {
    record["opponent_players"] = player_records(match.opponent_players());
  }
  line(record.dump());
}

void MatchLog::finish(const Match& match, double wall_s) {
  const sim::Score s = match.score();
  line(json{{"summary", true},
            {"score", {s.own, s.opponent}},
            {"duration_s", match.time()},
            {"wall_s", wall_s},
            {"failures", match.failures()}}
           .dump());
}

void MatchLog::line(const std::string& text) {
  out_ << text << '\n';
  out_.flush();  // a killed match keeps every whole line
  if (!out_) throw Error(ErrorCode::io, "cannot write the match log " + file_.string());
}

}  // namespace csf::match
