#include "parameter_table.hpp"

#include <csf/error.hpp>

#include <string>
#include <vector>

namespace csf::global_integration {
namespace {

using perception::FusionConfig;

struct RealParameter {
  const char* name;  // component parameter
  const char* key;   // as validate() names it
  const char* unit;
  double lo, hi;
  const char* description;
  double& (*field)(FusionConfig&);
};

#define CSF_REAL(name, key, member, unit, lo, hi, description)                                \
  RealParameter {                                                                             \
    name, key, unit, lo, hi, description, [](FusionConfig& c) -> double& { return c.member; } \
  }

const std::vector<RealParameter>& table() {
  static const std::vector<RealParameter> t{
      // Ball observation, eqs. 7–8 (for `configured` covariances and re-initialised tracks).
      CSF_REAL("observation_sigma_range", "ball_filter.observation.sigma_range",
               ball_filter.observation.sigma_range, "m/sqrt(m)", 1e-4, 10,
               "sigma_rb of eq. 7: range variance r * sigma^2"),
      CSF_REAL("observation_sigma_bearing", "ball_filter.observation.sigma_bearing",
               ball_filter.observation.sigma_bearing, "rad", 1e-5, 1, "sigma_phib of eq. 7"),
      CSF_REAL("observation_sigma_theta", "ball_filter.observation.sigma_theta",
               ball_filter.observation.sigma_theta, "rad", 1e-3, 100,
               "sigma of a sighting's heading (uninformative)"),
      CSF_REAL("observation_sigma_speed", "ball_filter.observation.sigma_speed",
               ball_filter.observation.sigma_speed, "m/s", 1e-3, 1000,
               "sigma of a sighting's speed (uninformative)"),
      CSF_REAL("observation_sigma_turn_rate", "ball_filter.observation.sigma_turn_rate",
               ball_filter.observation.sigma_turn_rate, "rad/s", 1e-3, 1000,
               "sigma of a sighting's turn rate (uninformative)"),
      CSF_REAL("observation_min_range", "ball_filter.observation.min_range",
               ball_filter.observation.min_range, "m", 1e-3, 1, "r is clamped to this in eq. 7"),
      // Ball Kalman filter, eqs. 10–11.
      CSF_REAL("kalman_deceleration", "ball_filter.kalman.deceleration",
               ball_filter.kalman.deceleration, "m/s^2", 1e-3, 20, "a_b of eq. 10"),
      CSF_REAL("kalman_sigma_x", "ball_filter.kalman.sigma_x", ball_filter.kalman.sigma_x,
               "m/sqrt(s)", 0, 10, "Sigma'_a of eq. 11, x"),
      CSF_REAL("kalman_sigma_y", "ball_filter.kalman.sigma_y", ball_filter.kalman.sigma_y,
               "m/sqrt(s)", 0, 10, "Sigma'_a of eq. 11, y"),
      CSF_REAL("kalman_sigma_theta", "ball_filter.kalman.sigma_theta",
               ball_filter.kalman.sigma_theta, "rad/sqrt(s)", 0, 100, "Sigma'_a, heading"),
      CSF_REAL("kalman_sigma_speed", "ball_filter.kalman.sigma_speed",
               ball_filter.kalman.sigma_speed, "(m/s)/sqrt(s)", 0, 100, "Sigma'_a, speed"),
      CSF_REAL("kalman_sigma_turn_rate", "ball_filter.kalman.sigma_turn_rate",
               ball_filter.kalman.sigma_turn_rate, "(rad/s)/sqrt(s)", 0, 100,
               "Sigma'_a, turn rate"),
      // Markov grid, eqs. 12–15.
      CSF_REAL("grid_cell_size", "ball_filter.grid.cell_size", ball_filter.grid.cell_size, "m",
               0.005, 1, "side of a grid cell"),
      CSF_REAL("grid_sigma_v", "ball_filter.grid.sigma_v", ball_filter.grid.sigma_v, "m/s", 0, 20,
               "sigma_v of eq. 13"),
      CSF_REAL("grid_kernel_sigmas", "ball_filter.grid.kernel_sigmas",
               ball_filter.grid.kernel_sigmas, "", 1, 10, "convolution kernel truncation"),
      CSF_REAL("grid_min_sigma_cells", "ball_filter.grid.min_sigma_cells",
               ball_filter.grid.min_sigma_cells, "", 0, 1,
               "smallest sigma (in cells) worth a convolution"),
      CSF_REAL("grid_floor_rate", "ball_filter.grid.floor_rate", ball_filter.grid.floor_rate, "1/s",
               0, 10, "rate of the uniform floor"),
      CSF_REAL("grid_outlier_probability", "ball_filter.grid.outlier_probability",
               ball_filter.grid.outlier_probability, "", 0, 0.999,
               "alpha of the robust sensor model"),
      // Grid area and the outlier logic of III-E.
      CSF_REAL("field_length", "ball_filter.field_length", ball_filter.field_length, "m", 1, 50,
               "grid area: field length"),
      CSF_REAL("field_width", "ball_filter.field_width", ball_filter.field_width, "m", 1, 50,
               "grid area: field width"),
      CSF_REAL("margin", "ball_filter.margin", ball_filter.margin, "m", 0, 10,
               "grid area: margin around the field"),
      CSF_REAL("ball_gate_distance", "ball_filter.gate_distance", ball_filter.gate_distance, "m",
               0.01, 20, "outlier gate around the grid's most likely cell"),
      CSF_REAL("ball_reinit_distance", "ball_filter.reinit_distance", ball_filter.reinit_distance,
               "m", 0.01, 20, "track to most-likely-cell distance that re-initialises the track"),
      CSF_REAL("ball_reinit_radius", "ball_filter.reinit_radius", ball_filter.reinit_radius, "m", 0,
               5, "disc of the re-initialisation moments"),
      CSF_REAL("ball_track_timeout", "ball_filter.track_timeout", ball_filter.track_timeout, "s",
               0.01, 600, "ball track dropped without an accepted sighting for this long"),
      // Player tracker (III-C).
      CSF_REAL("player_gate_distance", "player_tracker.gate_distance", player_tracker.gate_distance,
               "m", 0.01, 20, "association gate"),
      CSF_REAL("player_track_timeout", "player_tracker.track_timeout", player_tracker.track_timeout,
               "s", 0.01, 600, "player track deleted without an observation for this long"),
      CSF_REAL("motion_sigma_x", "player_tracker.motion.sigma_x", player_tracker.motion.sigma_x,
               "m/sqrt(s)", 0, 10, "Sigma_a of eq. 4, x"),
      CSF_REAL("motion_sigma_y", "player_tracker.motion.sigma_y", player_tracker.motion.sigma_y,
               "m/sqrt(s)", 0, 10, "Sigma_a of eq. 4, y"),
      CSF_REAL("motion_sigma_theta", "player_tracker.motion.sigma_theta",
               player_tracker.motion.sigma_theta, "rad/sqrt(s)", 0, 100, "Sigma_a, heading"),
      CSF_REAL("motion_sigma_speed", "player_tracker.motion.sigma_speed",
               player_tracker.motion.sigma_speed, "(m/s)/sqrt(s)", 0, 100, "Sigma_a, speed"),
      CSF_REAL("motion_sigma_turn_rate", "player_tracker.motion.sigma_turn_rate",
               player_tracker.motion.sigma_turn_rate, "(rad/s)/sqrt(s)", 0, 100,
               "Sigma_a, turn rate"),
      // Sigma_s of player observations (for `configured` covariances).
      CSF_REAL("own_sigma_xy", "player_tracker.observation.own_sigma_xy",
               player_tracker.observation.own_sigma_xy, "m", 1e-4, 10, "own pose, position"),
      CSF_REAL("own_sigma_theta", "player_tracker.observation.own_sigma_theta",
               player_tracker.observation.own_sigma_theta, "rad", 1e-4, 10, "own pose, heading"),
      CSF_REAL("own_sigma_speed", "player_tracker.observation.own_sigma_speed",
               player_tracker.observation.own_sigma_speed, "m/s", 1e-4, 100, "own speed"),
      CSF_REAL("own_sigma_turn_rate", "player_tracker.observation.own_sigma_turn_rate",
               player_tracker.observation.own_sigma_turn_rate, "rad/s", 1e-4, 100, "own turn rate"),
      CSF_REAL("seen_sigma_xy", "player_tracker.observation.seen_sigma_xy",
               player_tracker.observation.seen_sigma_xy, "m", 1e-4, 10, "seen player, position"),
      CSF_REAL("seen_sigma_theta", "player_tracker.observation.seen_sigma_theta",
               player_tracker.observation.seen_sigma_theta, "rad", 1e-4, 10,
               "seen player, differentiated heading"),
      CSF_REAL("seen_sigma_speed", "player_tracker.observation.seen_sigma_speed",
               player_tracker.observation.seen_sigma_speed, "m/s", 1e-4, 100,
               "seen player, differentiated speed"),
      CSF_REAL("seen_sigma_turn_rate", "player_tracker.observation.seen_sigma_turn_rate",
               player_tracker.observation.seen_sigma_turn_rate, "rad/s", 1e-4, 100,
               "seen player, differentiated turn rate"),
      CSF_REAL("unknown_sigma_theta", "player_tracker.observation.unknown_sigma_theta",
               player_tracker.observation.unknown_sigma_theta, "rad", 1e-4, 100,
               "no heading known"),
      CSF_REAL("unknown_sigma_speed", "player_tracker.observation.unknown_sigma_speed",
               player_tracker.observation.unknown_sigma_speed, "m/s", 1e-4, 1000, "no speed known"),
      CSF_REAL("unknown_sigma_turn_rate", "player_tracker.observation.unknown_sigma_turn_rate",
               player_tracker.observation.unknown_sigma_turn_rate, "rad/s", 1e-4, 1000,
               "no turn rate known"),
  };
  return t;
}

#undef CSF_REAL

}  // namespace

void declare_parameters(ComponentSpec& spec) {
  using P = ParameterSpec;
  FusionConfig defaults;
  spec.parameter(P::real("send_period", 0.1, "s", "time between two global-model messages")
                     .range(0.001, 60))
      .parameter(P::enumeration("covariance", "reported", {"reported", "configured"},
                                "observation covariances: as the robots sent them, or "
                                "recomputed here from positions as `csf fuse` does"))
      .parameter(P::integer("max_player", 11, "senders 1..max_player are accepted").range(1, 255))
      .parameter(P::integer("team", -1, "only messages of this team (-1: any)").range(-1, 255))
      .parameter(P::boolean("kalman_linearise_stop_as_rolling",
                            defaults.ball_filter.kalman.linearise_stop_as_rolling,
                            "propagate a stopped ball's covariance as if rolling"));
  for (const auto& r : table())
    spec.parameter(P::real(r.name, r.field(defaults), r.unit, r.description).range(r.lo, r.hi));
}

IntegrationSettings read_parameters(const Parameters& p) {
  IntegrationSettings s;
  for (const auto& r : table()) r.field(s.fusion) = p.real(r.name);
  s.fusion.ball_filter.kalman.linearise_stop_as_rolling =
      p.boolean("kalman_linearise_stop_as_rolling");
  s.send_period =
      std::chrono::duration_cast<Duration>(std::chrono::duration<double>(p.real("send_period")));
  s.covariance = p.string("covariance") == "configured" ? CovarianceSource::configured
                                                        : CovarianceSource::reported;
  s.max_player = static_cast<int>(p.integer("max_player"));
  s.team = static_cast<int>(p.integer("team"));
  try {
    s.fusion.validate();
  } catch (const Error& e) {
    const std::string message = e.what();
    std::string name = "?";
    for (const auto& r : table()) {
      if (message.rfind(std::string(r.key) + " ", 0) == 0) name = r.name;
    }
    throw Error(ErrorCode::parameter_range,
                "GlobalIntegration: parameter '" + name + "' is invalid: " + message);
  }
  return s;
}

}  // namespace csf::global_integration
