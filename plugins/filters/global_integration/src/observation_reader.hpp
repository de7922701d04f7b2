#pragma once
// Turns one received TeamMessage into what the filters take: a ball observation for the
// GlobalBallFilter and a RobotReport for the PlayerTracker — or says why it cannot be used.
//
// A message is garbled, and skipped whole, when its sender is not a player number in
// 1..max_player (0 is the integrator itself), its team is not the configured one, it was sent
// after `now` (a clock we cannot order), or any number in it is not finite; with `reported`
// covariances also when a covariance is not symmetric positive definite (the information-form
// fusion of eqs. 5–6 inverts it). One bad number makes the whole message suspect; the other
// robots' messages are still integrated.
//
// Covariances (`covariance` parameter): `reported` takes them as the robot sent them — the
// ObservationReporter computes eqs. 7–8 for its ball sighting and Σ_s for players, so the robot
// that knows whether it measured a heading says so. `configured` recomputes them from positions
// as `csf fuse` does: the ball by BallObservation::from_global (eqs. 7–8 from the reported pose),
// the own pose with the own_* σ's (its speeds from odometry), seen players by
// PlayerObservation::seen_position (position only).
#include <optional>
#include <string>

#include <csf/model/team_message.hpp>
#include <csf/perception/ball_observation.hpp>
#include <csf/perception/player_tracker.hpp>

#include "settings.hpp"

namespace csf::global_integration {

struct RobotInput {
  int robot = 0;
  TimePoint sent{};
  std::optional<perception::BallObservation> ball;
  perception::RobotReport report;
};

struct Reading {
  std::optional<RobotInput> input;  // set when the message is usable
  bool without_observations = false;
  std::string problem;  // why a message with observations is garbled
};

Reading read_observations(const model::TeamMessage& message, const IntegrationSettings& settings,
                          TimePoint now);

}  // namespace csf::global_integration
