#include "scenario_sections.hpp"

#include <numbers>

namespace csf::sim::detail {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

void read_laser(TomlReader& r, const toml::table& t, LaserConfig& laser) {
  const std::string where = "sensors.laser.";
  r.allow(t, where, {"beams", "fov_deg", "max_range", "range_sigma"});
  if (auto v = r.integer(t, "beams", where, 2, 100000)) laser.beams = static_cast<int>(*v);
  if (auto v = r.number(t, "fov_deg", where, 0.001, 360.0)) laser.fov = *v * kDegree;
  if (auto v = r.number(t, "max_range", where, 0.01, 1000.0)) laser.max_range = *v;
  if (auto v = r.number(t, "range_sigma", where, 0.0, 10.0)) laser.range_sigma = *v;
}

void read_ball(TomlReader& r, const toml::table& t, BallSensorConfig& ball) {
  const std::string where = "sensors.ball.";
  r.allow(t, where,
          {"fov_deg", "max_range", "heading_sigma_deg", "range_variance_base",
           "range_variance_per_m", "range_variance_per_m2", "miss_probability"});
  if (auto v = r.number(t, "fov_deg", where, 0.001, 360.0)) ball.fov = *v * kDegree;
  if (auto v = r.number(t, "max_range", where, 0.01, 1000.0)) ball.max_range = *v;
  if (auto v = r.number(t, "heading_sigma_deg", where, 0.0, 180.0))
    ball.heading_sigma = *v * kDegree;
  if (auto v = r.number(t, "range_variance_base", where, 0.0, 100.0)) ball.range_variance_base = *v;
  if (auto v = r.number(t, "range_variance_per_m", where, 0.0, 100.0))
    ball.range_variance_per_m = *v;
  if (auto v = r.number(t, "range_variance_per_m2", where, 0.0, 100.0))
    ball.range_variance_per_m2 = *v;
  if (auto v = r.number(t, "miss_probability", where, 0.0, 1.0)) ball.miss_probability = *v;
}

void read_odometry(TomlReader& r, const toml::table& t, OdometryConfig& odometry) {
  const std::string where = "sensors.odometry.";
  r.allow(t, where, {"translation_sigma", "rotation_sigma", "heading_drift", "start_at_origin"});
  if (auto v = r.number(t, "translation_sigma", where, 0.0, 10.0)) odometry.translation_sigma = *v;
  if (auto v = r.number(t, "rotation_sigma", where, 0.0, 10.0)) odometry.rotation_sigma = *v;
  if (auto v = r.number(t, "heading_drift", where, -10.0, 10.0)) odometry.heading_drift = *v;
  if (auto v = r.value<bool>(t, "start_at_origin", where, "true or false"))
    odometry.start_at_origin = *v;
}

// The goal sensor's bearing noise is in degrees like the ball's; its field of view is the ball
// camera's ([sensors.ball] fov_deg), so it has no fov key of its own.
void read_goals(TomlReader& r, const toml::table& t, GoalSensorConfig& goals) {
  const std::string where = "sensors.goals.";
  r.allow(t, where, {"heading_sigma_deg", "miss_probability"});
  if (auto v = r.number(t, "heading_sigma_deg", where, 0.0, 180.0))
    goals.heading_sigma = *v * kDegree;
  if (auto v = r.number(t, "miss_probability", where, 0.0, 1.0)) goals.miss_probability = *v;
}

}  // namespace

void read_sensors(TomlReader& reader, const toml::table& table, SensorConfig& sensors) {
  reader.allow(table, "sensors.", {"laser", "ball", "odometry", "goals"});
  if (auto* t = reader.table(table, "laser", "sensors.")) read_laser(reader, *t, sensors.laser);
  if (auto* t = reader.table(table, "ball", "sensors.")) read_ball(reader, *t, sensors.ball);
  if (auto* t = reader.table(table, "odometry", "sensors."))
    read_odometry(reader, *t, sensors.odometry);
  if (auto* t = reader.table(table, "goals", "sensors.")) read_goals(reader, *t, sensors.goals);
}

void read_referee(TomlReader& r, const toml::table& t, RefereeSetup& setup) {
  const std::string where = "referee.";
  r.allow(t, where,
          {"start", "half_duration_s", "halves", "restart_pause_s", "half_time_break_s",
           "penalty_area_limit_s", "penalty_areas", "consequence", "stuck_time_s", "stuck_speed",
           "stuck_contact_margin", "stuck_needs_both_teams", "stuck_counts_walls", "idle_time_s",
           "dropped_ball_clearance", "ball_out_inset"});
  RefereeConfig& c = setup.config;
  if (auto v = r.choice(t, "start", where, {"in_place", "kick_off_own", "kick_off_opponent"}))
    setup.start = static_cast<RefereeSetup::Start>(*v);
  // Loose bounds here (types, finiteness); the Referee checks its own ranges and says why.
  constexpr double kBig = 1e9;
  const std::pair<const char*, double*> numbers[] = {
      {"half_duration_s", &c.half_duration_s},
      {"restart_pause_s", &c.restart_pause_s},
      {"half_time_break_s", &c.half_time_break_s},
      {"penalty_area_limit_s", &c.penalty_area_limit_s},
      {"stuck_time_s", &c.stuck_time_s},
      {"stuck_speed", &c.stuck_speed},
      {"stuck_contact_margin", &c.stuck_contact_margin},
      {"dropped_ball_clearance", &c.dropped_ball_clearance},
      {"ball_out_inset", &c.ball_out_inset}};
  for (const auto& [key, target] : numbers) {
    if (auto v = r.number(t, key, where, -kBig, kBig)) *target = *v;
  }
  if (auto v = r.integer(t, "halves", where, 1, 10)) c.halves = static_cast<int>(*v);
  if (auto v = r.choice(t, "penalty_areas", where, {"both", "own_only"}))
    c.penalty_areas = static_cast<RefereeConfig::PenaltyAreas>(*v);
  if (auto v = r.choice(t, "consequence", where, {"record", "remove_from_area"}))
    c.consequence = static_cast<RefereeConfig::PenaltyAreaConsequence>(*v);
  if (auto v = r.value<bool>(t, "stuck_needs_both_teams", where, "true or false"))
    c.stuck_needs_both_teams = *v;
  if (auto v = r.value<bool>(t, "stuck_counts_walls", where, "true or false"))
    c.stuck_counts_walls = *v;
  if (auto v = r.number(t, "idle_time_s", where, 0.0, 1e6)) c.idle_time_s = *v;
}

}  // namespace csf::sim::detail
