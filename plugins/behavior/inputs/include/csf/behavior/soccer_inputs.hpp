#pragma once
// The propositions and features CS Freiburg's networks read (networks/common.ebn,
// goalkeeper.ebn), computed from one player's world model, role and motion: the ball relative
// to the robot, the goals, obstacles, the stall and penalty-area timers, the goalkeeper's
// angles, the referee's kick-offs. Every name of csf::FeatureRegistry::builtin() and
// builtin_propositions() is written every cycle, so a network may use any of them (docs/behavior.md
// lists the definitions). No kernel plumbing: the SoccerInputs component and the tests drive it.
#include <cstdint>
#include <optional>

#include <csf/model/behavior.hpp>
#include <csf/model/game_state.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/role.hpp>
#include <csf/model/sensors.hpp>
#include <csf/model/team_message.hpp>
#include <csf/model/world_model.hpp>
#include <csf/sim/field.hpp>
#include <csf/skills/body.hpp>
#include <csf/time.hpp>

namespace csf::behavior {

struct SoccerInputsConfig {
  sim::Field field = sim::Field::rules_2001();
  skills::Body body;
  double robot_radius = 0.31;         // m, of the other robots (obstacle.distance, free angle)
  double have_ball_tolerance = 0.03;  // m, around the mouth (the ball estimate is noisy)
  double ball_lost_after = 3.0;       // s without an observation: ball_seen is 0
  double far = 20.0;                  // m, the distance reported when there is nothing
  // Stalled: the wheels were commanded at least this fast (m/s) or this fast turning (rad/s)...
  double stall_min_speed = 0.1;
  double stall_min_omega = 0.5;
  // ... and the robot moved at less than this share of the command.
  double stall_progress = 0.25;
  double pass_request_timeout = 0.5;  // s: a teammate's pass request older than this is over
  bool bump_defense = true;           // bump_defense_enabled
  bool opponent_heading_tactics = true;
  int goalkeeper_number = 1;  // the teammate that is the keeper (not a pass target)
  // A kick-off is on from the whistle until the ball (as the world model has it) has left this
  // circle around the centre spot, or this long at most (the ball was never seen to move).
  double kick_off_radius = 0.5;  // m
  double kick_off_time = 5.0;    // s
  /// Throws csf::Error(parameter_range) naming the member.
  void validate() const;
};

/// One player's inputs over time (the stall, penalty-area and pass-request timers persist).
class SoccerInputs {
 public:
  explicit SoccerInputs(SoccerInputsConfig config = {});

  /// The messages of this cycle (pass requests of teammates).
  void receive(const model::TeamMessage& message, TimePoint arrived);

  /// What the referee has decided (csf/model/game_state.hpp), for this cycle and the next ones.
  void referee(const model::GameState& game) { game_ = game; }

  /// Writes every input for `now`. `odometry` and `applied` may be absent (no stall detection).
  void update(const model::WorldModel& world, const model::RoleState& role,
              const model::Odometry* odometry, const model::AppliedCommand* applied, TimePoint now,
              model::BehaviorInputs& out);

  const SoccerInputsConfig& config() const { return config_; }

 private:
  void ball_inputs(const model::WorldModel& world, TimePoint now, model::BehaviorInputs& out);
  void goal_inputs(const model::WorldModel& world, model::BehaviorInputs& out) const;
  void obstacle_inputs(const model::WorldModel& world, model::BehaviorInputs& out) const;
  void timers(const model::WorldModel& world, const model::Odometry* odometry,
              const model::AppliedCommand* applied, TimePoint now, model::BehaviorInputs& out);
  void game_inputs(const model::WorldModel& world, TimePoint now, model::BehaviorInputs& out);

  SoccerInputsConfig config_;
  std::optional<TimePoint> last_update_;
  double stall_time_ = 0.0;
  double penalty_area_time_ = 0.0;
  std::optional<TimePoint> last_pass_request_;
  model::GameState game_;
  std::optional<TimePoint> kick_off_played_;  // the whistle of the kick-off whose ball has moved
};

}  // namespace csf::behavior
