#include "world_model_parameters.hpp"

#include <numbers>

#include "config_errors.hpp"

namespace csf::world_model {
namespace {
using P = ParameterSpec;
}  // namespace

void declare_ball_observation_parameters(ComponentSpec& spec) {
  const perception::BallObservationConfig d;
  spec.parameter(P::real("observation_sigma_range", d.sigma_range, "m/sqrt(m)",
                         "sigma_rb of eq. 7: range variance r * sigma^2")
                     .range(1e-4, 10.0))
      .parameter(P::real("observation_sigma_bearing", d.sigma_bearing, "rad",
                         "sigma_phib of eq. 7: bearing standard deviation")
                     .range(1e-5, 1.0))
      .parameter(P::real("observation_sigma_theta", d.sigma_theta, "rad",
                         "sigma of the ball's heading (the percept has none)")
                     .range(1e-3, 100.0))
      .parameter(P::real("observation_sigma_speed", d.sigma_speed, "m/s",
                         "sigma of the ball's speed (the percept has none)")
                     .range(1e-3, 1000.0))
      .parameter(P::real("observation_sigma_turn_rate", d.sigma_turn_rate, "rad/s",
                         "sigma of the ball's turn rate (the percept has none)")
                     .range(1e-3, 1000.0))
      .parameter(P::real("observation_min_range", d.min_range, "m",
                         "ranges below this count as this in eq. 7")
                     .range(1e-3, 1.0));
}

perception::BallObservationConfig read_ball_observation_parameters(const std::string& component,
                                                                   const Parameters& p) {
  perception::BallObservationConfig c;
  c.sigma_range = p.real("observation_sigma_range");
  c.sigma_bearing = p.real("observation_sigma_bearing");
  c.sigma_theta = p.real("observation_sigma_theta");
  c.sigma_speed = p.real("observation_sigma_speed");
  c.sigma_turn_rate = p.real("observation_sigma_turn_rate");
  c.min_range = p.real("observation_min_range");
  validate_as_parameters(component, "ball_filter.", [&] { c.validate(); });
  return c;
}

void declare_local_world_model_parameters(ComponentSpec& spec) {
  const LocalWorldModelSettings d;
  const perception::BallKalmanConfig k;
  const perception::ObjectDifferentiatorConfig o;
  spec.parameter(P::integer("player", 0,
                            "own shirt number (0: unknown, the own global track is "
                            "then recognised by self_gate only)")
                     .range(0, 255))
      .parameter(P::real("stale_after", d.ball.stale_after, "s",
                         "a locally observed object not seen for this long is dropped")
                     .range(0.01, 60.0))
      .parameter(P::real("global_stale_after", d.global.stale_after, "s",
                         "a global model sent longer ago than this is dropped")
                     .range(0.01, 60.0))
      .parameter(P::boolean("predict_global", d.global.predict,
                            "move global entries on from their stamp to now (eqs. 2-4, 10-11)"))
      .parameter(P::real("identity_gate", d.identity_gate, "m",
                         "a local and a global player closer than this are the same object")
                     .range(0.01, 5.0))
      .parameter(P::real("self_gate", d.self_gate, "m",
                         "a global track this close to the own pose is this robot")
                     .range(0.0, 2.0))
      .parameter(P::real("own_sigma_speed", d.own_sigma_speed, "m/s",
                         "sigma of the own speed from odometry")
                     .range(1e-4, 10.0))
      .parameter(P::real("own_sigma_turn_rate", d.own_sigma_turn_rate, "rad/s",
                         "sigma of the own turn rate from odometry")
                     .range(1e-4, 10.0))
      .parameter(P::real("ball_jump_distance", d.ball.jump_distance, "m",
                         "a sighting farther from the local ball track restarts it")
                     .range(0.01, 20.0))
      .parameter(P::real("kalman_deceleration", k.deceleration, "m/s^2", "a_b of eq. 10")
                     .range(1e-3, 20.0))
      .parameter(P::real("kalman_sigma_x", k.sigma_x, "m/sqrt(s)", "Sigma'_a of eq. 11, x")
                     .range(0.0, 10.0))
      .parameter(P::real("kalman_sigma_y", k.sigma_y, "m/sqrt(s)", "Sigma'_a of eq. 11, y")
                     .range(0.0, 10.0))
      .parameter(
          P::real("kalman_sigma_theta", k.sigma_theta, "rad/sqrt(s)", "Sigma'_a of eq. 11, heading")
              .range(0.0, 100.0))
      .parameter(
          P::real("kalman_sigma_speed", k.sigma_speed, "(m/s)/sqrt(s)", "Sigma'_a of eq. 11, speed")
              .range(0.0, 100.0))
      .parameter(P::real("kalman_sigma_turn_rate", k.sigma_turn_rate, "(rad/s)/sqrt(s)",
                         "Sigma'_a of eq. 11, turn rate")
                     .range(0.0, 100.0))
      .parameter(P::integer("differentiation_history", o.history,
                            "observations per object in the velocity fit")
                     .range(2, 100))
      .parameter(P::real("differentiation_gate_distance", o.gate_distance, "m",
                         "frame-to-frame association gate of the differentiation")
                     .range(0.01, 5.0))
      .parameter(P::real("differentiation_heading_min_speed", o.heading_min_speed, "m/s",
                         "below this fitted speed the heading is unknown")
                     .range(0.0, 10.0))
      .parameter(
          P::real("player_sigma_xy", d.players.sigma_xy, "m", "sigma of a seen player's position")
              .range(1e-4, 10.0))
      .parameter(P::real("player_sigma_theta", d.players.sigma_theta, "rad",
                         "sigma of a differentiated heading")
                     .range(1e-4, 10.0))
      .parameter(P::real("player_sigma_speed", d.players.sigma_speed, "m/s",
                         "sigma of a differentiated speed")
                     .range(1e-4, 100.0))
      .parameter(P::real("player_sigma_turn_rate", d.players.sigma_turn_rate, "rad/s",
                         "sigma of a differentiated turn rate")
                     .range(1e-4, 100.0))
      .parameter(P::real("ball_memory_s", d.memory.hold_s, "s",
                         "a ball nobody sees is remembered this long while it may be hidden "
                         "(0: forgotten at once)")
                     .range(0.0, 60.0))
      .parameter(P::real("ball_memory_after", d.memory_after, "s",
                         "a ball estimate not sighted for this long gives way to the memory")
                     .range(0.1, 60.0))
      .parameter(P::real("ball_carry_distance", d.memory.carry_distance, "m",
                         "an opponent this close to a lost ball carries the remembered ball")
                     .range(0.0, 5.0))
      .parameter(P::real("occluder_radius", d.memory.occluder_radius, "m",
                         "a player this close to the line of sight hides the ball")
                     .range(0.0, 1.0))
      .parameter(P::integer("ball_disprove_cycles", d.memory.disprove_cycles,
                            "cycles a remembered ball may be in plain view unseen")
                     .range(1, 100))
      .parameter(P::real("camera_fov", d.memory.camera_fov, "rad",
                         "full width of the camera's view (for the ball memory)")
                     .range(0.01, 2 * std::numbers::pi))
      .parameter(P::real("camera_range", d.memory.camera_range, "m",
                         "balls farther than this are not found (for the ball memory)")
                     .range(0.1, 50.0))
      .parameter(P::real("camera_mount", d.memory.camera_mount, "rad",
                         "the camera's heading in the robot frame (the goalkeeper's: pi/2)")
                     .range(-std::numbers::pi, std::numbers::pi));
  declare_ball_observation_parameters(spec);
}

LocalWorldModelSettings read_local_world_model_parameters(const Parameters& p) {
  const std::string component = "LocalWorldModel";
  LocalWorldModelSettings s;
  s.player = static_cast<std::uint8_t>(p.integer("player"));
  s.identity_gate = p.real("identity_gate");
  s.self_gate = p.real("self_gate");
  s.own_sigma_speed = p.real("own_sigma_speed");
  s.own_sigma_turn_rate = p.real("own_sigma_turn_rate");

  s.ball.observation = read_ball_observation_parameters(component, p);
  auto& k = s.ball.kalman;
  k.deceleration = p.real("kalman_deceleration");
  k.sigma_x = p.real("kalman_sigma_x");
  k.sigma_y = p.real("kalman_sigma_y");
  k.sigma_theta = p.real("kalman_sigma_theta");
  k.sigma_speed = p.real("kalman_sigma_speed");
  k.sigma_turn_rate = p.real("kalman_sigma_turn_rate");
  validate_as_parameters(component, "ball_filter.", [&] { k.validate(); });
  s.ball.jump_distance = p.real("ball_jump_distance");
  s.ball.stale_after = p.real("stale_after");

  auto& o = s.players.differentiation;
  o.history = static_cast<int>(p.integer("differentiation_history"));
  o.gate_distance = p.real("differentiation_gate_distance");
  o.heading_min_speed = p.real("differentiation_heading_min_speed");
  validate_as_parameters(component, "player_extraction.", [&] { o.validate(); });
  s.players.stale_after = p.real("stale_after");
  s.players.sigma_xy = p.real("player_sigma_xy");
  s.players.sigma_theta = p.real("player_sigma_theta");
  s.players.sigma_speed = p.real("player_sigma_speed");
  s.players.sigma_turn_rate = p.real("player_sigma_turn_rate");

  s.global.ball_motion = k;
  s.global.stale_after = p.real("global_stale_after");
  s.global.predict = p.boolean("predict_global");

  auto& m = s.memory;
  s.memory_after = p.real("ball_memory_after");
  m.hold_s = p.real("ball_memory_s");
  m.carry_distance = p.real("ball_carry_distance");
  m.occluder_radius = p.real("occluder_radius");
  m.disprove_cycles = static_cast<int>(p.integer("ball_disprove_cycles"));
  m.camera_fov = p.real("camera_fov");
  m.camera_range = p.real("camera_range");
  m.camera_mount = p.real("camera_mount");
  // The declared ranges are what BallMemoryConfig::validate() requires.
  return s;
}

}  // namespace csf::world_model
