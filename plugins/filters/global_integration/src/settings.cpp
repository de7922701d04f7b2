#include "settings.hpp"

#include <csf/parameter_binding.hpp>

namespace csf::global_integration {
namespace {

using perception::FusionConfig;

// The parameters of the integration itself; send_period, a Duration given in seconds, is
// declared and read by hand.
const ParameterBindings<IntegrationSettings>& settings_bindings() {
  static const auto b = ParameterBindings<IntegrationSettings>()
                            .enumeration("covariance", &IntegrationSettings::covariance,
                                         {{"reported", CovarianceSource::reported},
                                          {"configured", CovarianceSource::configured}},
                                         "observation covariances: as the robots sent them, or "
                                         "recomputed here from positions as `csf fuse` does")
                            .integer("max_player", &IntegrationSettings::max_player,
                                     "senders 1..max_player are accepted", {1, 255})
                            .integer("team", &IntegrationSettings::team,
                                     "only messages of this team (-1: any)", {-1, 255});
  return b;
}

// The filters' figures, with the keys FusionConfig::validate() names them by.
const ParameterBindings<FusionConfig>& fusion_bindings() {
  static const auto b =
      ParameterBindings<FusionConfig>()
          .boolean(
              "kalman_linearise_stop_as_rolling",
              [](auto& c) -> auto& { return c.ball_filter.kalman.linearise_stop_as_rolling; },
              "propagate a stopped ball's covariance as if rolling")
          // Ball observation, eqs. 7–8 (for `configured` covariances and re-initialised tracks).
          .real(
              "observation_sigma_range",
              [](auto& c) -> auto& { return c.ball_filter.observation.sigma_range; }, "m/sqrt(m)",
              "sigma_rb of eq. 7: range variance r * sigma^2", {1e-4, 10},
              "ball_filter.observation.sigma_range")
          .real(
              "observation_sigma_bearing",
              [](auto& c) -> auto& { return c.ball_filter.observation.sigma_bearing; }, "rad",
              "sigma_phib of eq. 7", {1e-5, 1}, "ball_filter.observation.sigma_bearing")
          .real(
              "observation_sigma_theta",
              [](auto& c) -> auto& { return c.ball_filter.observation.sigma_theta; }, "rad",
              "sigma of a sighting's heading (uninformative)", {1e-3, 100},
              "ball_filter.observation.sigma_theta")
          .real(
              "observation_sigma_speed",
              [](auto& c) -> auto& { return c.ball_filter.observation.sigma_speed; }, "m/s",
              "sigma of a sighting's speed (uninformative)", {1e-3, 1000},
              "ball_filter.observation.sigma_speed")
          .real(
              "observation_sigma_turn_rate",
              [](auto& c) -> auto& { return c.ball_filter.observation.sigma_turn_rate; }, "rad/s",
              "sigma of a sighting's turn rate (uninformative)", {1e-3, 1000},
              "ball_filter.observation.sigma_turn_rate")
          .real(
              "observation_min_range",
              [](auto& c) -> auto& { return c.ball_filter.observation.min_range; }, "m",
              "r is clamped to this in eq. 7", {1e-3, 1}, "ball_filter.observation.min_range")
          // Ball Kalman filter, eqs. 10–11.
          .real(
              "kalman_deceleration",
              [](auto& c) -> auto& { return c.ball_filter.kalman.deceleration; }, "m/s^2",
              "a_b of eq. 10", {1e-3, 20}, "ball_filter.kalman.deceleration")
          .real(
              "kalman_sigma_x", [](auto& c) -> auto& { return c.ball_filter.kalman.sigma_x; },
              "m/sqrt(s)", "Sigma'_a of eq. 11, x", {0, 10}, "ball_filter.kalman.sigma_x")
          .real(
              "kalman_sigma_y", [](auto& c) -> auto& { return c.ball_filter.kalman.sigma_y; },
              "m/sqrt(s)", "Sigma'_a of eq. 11, y", {0, 10}, "ball_filter.kalman.sigma_y")
          .real(
              "kalman_sigma_theta",
              [](auto& c) -> auto& { return c.ball_filter.kalman.sigma_theta; }, "rad/sqrt(s)",
              "Sigma'_a, heading", {0, 100}, "ball_filter.kalman.sigma_theta")
          .real(
              "kalman_sigma_speed",
              [](auto& c) -> auto& { return c.ball_filter.kalman.sigma_speed; }, "(m/s)/sqrt(s)",
              "Sigma'_a, speed", {0, 100}, "ball_filter.kalman.sigma_speed")
          .real(
              "kalman_sigma_turn_rate",
              [](auto& c) -> auto& { return c.ball_filter.kalman.sigma_turn_rate; },
              "(rad/s)/sqrt(s)", "Sigma'_a, turn rate", {0, 100},
              "ball_filter.kalman.sigma_turn_rate")
          // Markov grid, eqs. 12–15.
          .real(
              "grid_cell_size", [](auto& c) -> auto& { return c.ball_filter.grid.cell_size; }, "m",
              "side of a grid cell", {0.005, 1}, "ball_filter.grid.cell_size")
          .real(
              "grid_sigma_v", [](auto& c) -> auto& { return c.ball_filter.grid.sigma_v; }, "m/s",
              "sigma_v of eq. 13", {0, 20}, "ball_filter.grid.sigma_v")
          .real(
              "grid_kernel_sigmas",
              [](auto& c) -> auto& { return c.ball_filter.grid.kernel_sigmas; }, "",
              "convolution kernel truncation", {1, 10}, "ball_filter.grid.kernel_sigmas")
          .real(
              "grid_min_sigma_cells",
              [](auto& c) -> auto& { return c.ball_filter.grid.min_sigma_cells; }, "",
              "smallest sigma (in cells) worth a convolution", {0, 1},
              "ball_filter.grid.min_sigma_cells")
          .real(
              "grid_floor_rate", [](auto& c) -> auto& { return c.ball_filter.grid.floor_rate; },
              "1/s", "rate of the uniform floor", {0, 10}, "ball_filter.grid.floor_rate")
          .real(
              "grid_outlier_probability",
              [](auto& c) -> auto& { return c.ball_filter.grid.outlier_probability; }, "",
              "alpha of the robust sensor model", {0, 0.999},
              "ball_filter.grid.outlier_probability")
          // Grid area and the outlier logic of III-E.
          .real(
              "field_length", [](auto& c) -> auto& { return c.ball_filter.field_length; }, "m",
              "grid area: field length", {1, 50}, "ball_filter.field_length")
          .real(
              "field_width", [](auto& c) -> auto& { return c.ball_filter.field_width; }, "m",
              "grid area: field width", {1, 50}, "ball_filter.field_width")
          .real(
              "margin", [](auto& c) -> auto& { return c.ball_filter.margin; }, "m",
              "grid area: margin around the field", {0, 10}, "ball_filter.margin")
          .real(
              "ball_gate_distance", [](auto& c) -> auto& { return c.ball_filter.gate_distance; },
              "m", "outlier gate around the grid's most likely cell", {0.01, 20},
              "ball_filter.gate_distance")
          .real(
              "ball_reinit_distance",
              [](auto& c) -> auto& { return c.ball_filter.reinit_distance; }, "m",
              "track to most-likely-cell distance that re-initialises the track", {0.01, 20},
              "ball_filter.reinit_distance")
          .real(
              "ball_reinit_radius", [](auto& c) -> auto& { return c.ball_filter.reinit_radius; },
              "m", "disc of the re-initialisation moments", {0, 5}, "ball_filter.reinit_radius")
          .real(
              "ball_track_timeout", [](auto& c) -> auto& { return c.ball_filter.track_timeout; },
              "s", "ball track dropped without an accepted sighting for this long", {0.01, 600},
              "ball_filter.track_timeout")
          // Player tracker (III-C).
          .real(
              "player_gate_distance",
              [](auto& c) -> auto& { return c.player_tracker.gate_distance; }, "m",
              "association gate", {0.01, 20}, "player_tracker.gate_distance")
          .real(
              "player_track_timeout",
              [](auto& c) -> auto& { return c.player_tracker.track_timeout; }, "s",
              "player track deleted without an observation for this long", {0.01, 600},
              "player_tracker.track_timeout")
          .real(
              "motion_sigma_x", [](auto& c) -> auto& { return c.player_tracker.motion.sigma_x; },
              "m/sqrt(s)", "Sigma_a of eq. 4, x", {0, 10}, "player_tracker.motion.sigma_x")
          .real(
              "motion_sigma_y", [](auto& c) -> auto& { return c.player_tracker.motion.sigma_y; },
              "m/sqrt(s)", "Sigma_a of eq. 4, y", {0, 10}, "player_tracker.motion.sigma_y")
          .real(
              "motion_sigma_theta",
              [](auto& c) -> auto& { return c.player_tracker.motion.sigma_theta; }, "rad/sqrt(s)",
              "Sigma_a, heading", {0, 100}, "player_tracker.motion.sigma_theta")
          .real(
              "motion_sigma_speed",
              [](auto& c) -> auto& { return c.player_tracker.motion.sigma_speed; }, "(m/s)/sqrt(s)",
              "Sigma_a, speed", {0, 100}, "player_tracker.motion.sigma_speed")
          .real(
              "motion_sigma_turn_rate",
              [](auto& c) -> auto& { return c.player_tracker.motion.sigma_turn_rate; },
              "(rad/s)/sqrt(s)", "Sigma_a, turn rate", {0, 100},
              "player_tracker.motion.sigma_turn_rate")
          // Sigma_s of player observations (for `configured` covariances).
          .real(
              "own_sigma_xy",
              [](auto& c) -> auto& { return c.player_tracker.observation.own_sigma_xy; }, "m",
              "own pose, position", {1e-4, 10}, "player_tracker.observation.own_sigma_xy")
          .real(
              "own_sigma_theta",
              [](auto& c) -> auto& { return c.player_tracker.observation.own_sigma_theta; }, "rad",
              "own pose, heading", {1e-4, 10}, "player_tracker.observation.own_sigma_theta")
          .real(
              "own_sigma_speed",
              [](auto& c) -> auto& { return c.player_tracker.observation.own_sigma_speed; }, "m/s",
              "own speed", {1e-4, 100}, "player_tracker.observation.own_sigma_speed")
          .real(
              "own_sigma_turn_rate",
              [](auto& c) -> auto& { return c.player_tracker.observation.own_sigma_turn_rate; },
              "rad/s", "own turn rate", {1e-4, 100},
              "player_tracker.observation.own_sigma_turn_rate")
          .real(
              "seen_sigma_xy",
              [](auto& c) -> auto& { return c.player_tracker.observation.seen_sigma_xy; }, "m",
              "seen player, position", {1e-4, 10}, "player_tracker.observation.seen_sigma_xy")
          .real(
              "seen_sigma_theta",
              [](auto& c) -> auto& { return c.player_tracker.observation.seen_sigma_theta; }, "rad",
              "seen player, differentiated heading", {1e-4, 10},
              "player_tracker.observation.seen_sigma_theta")
          .real(
              "seen_sigma_speed",
              [](auto& c) -> auto& { return c.player_tracker.observation.seen_sigma_speed; }, "m/s",
              "seen player, differentiated speed", {1e-4, 100},
              "player_tracker.observation.seen_sigma_speed")
          .real(
              "seen_sigma_turn_rate",
              [](auto& c) -> auto& { return c.player_tracker.observation.seen_sigma_turn_rate; },
              "rad/s", "seen player, differentiated turn rate", {1e-4, 100},
              "player_tracker.observation.seen_sigma_turn_rate")
          .real(
              "unknown_sigma_theta",
              [](auto& c) -> auto& { return c.player_tracker.observation.unknown_sigma_theta; },
              "rad", "no heading known", {1e-4, 100},
              "player_tracker.observation.unknown_sigma_theta")
          .real(
              "unknown_sigma_speed",
              [](auto& c) -> auto& { return c.player_tracker.observation.unknown_sigma_speed; },
              "m/s", "no speed known", {1e-4, 1000},
              "player_tracker.observation.unknown_sigma_speed")
          .real(
              "unknown_sigma_turn_rate",
              [](auto& c) -> auto& { return c.player_tracker.observation.unknown_sigma_turn_rate; },
              "rad/s", "no turn rate known", {1e-4, 1000},
              "player_tracker.observation.unknown_sigma_turn_rate");
  return b;
}

}  // namespace

void declare_parameters(ComponentSpec& spec) {
  const IntegrationSettings defaults;
  spec.parameter(ParameterSpec::real("send_period",
                                     std::chrono::duration<double>(defaults.send_period).count(),
                                     "s", "time between two global-model messages")
                     .range(0.001, 60));
  settings_bindings().declare(spec, defaults);
  fusion_bindings().declare(spec, defaults.fusion);
}

IntegrationSettings read_parameters(const Parameters& p) {
  IntegrationSettings s;
  s.send_period =
      std::chrono::duration_cast<Duration>(std::chrono::duration<double>(p.real("send_period")));
  settings_bindings().read(p, s);
  fusion_bindings().read(p, s.fusion);
  fusion_bindings().validate("GlobalIntegration", [&] { s.fusion.validate(); });
  return s;
}

}  // namespace csf::global_integration
