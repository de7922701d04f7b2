#pragma once
// What the GlobalIntegration component (plugin csf_global_integration) did with the messages it
// received: counters per sending robot and in total, so that an evaluation can report the share
// of ball observations the Markov grid rejected (paper III-F: "0.8% of all observations") and how
// many messages were skipped as garbled. Provided every cycle; the counters only grow.
//
// Registered as a representation ("csf.global_integration.GlobalIntegrationStatus"); a logger
// that wants it includes this header (CMake: csf::global_integration_api).
#include <cstdint>
#include <string>
#include <vector>

#include <csf/representation.hpp>
#include <csf/time.hpp>

namespace csf::global_integration {

struct BallCounters {
  long sightings = 0;  // ball observations handed to the filter
  long accepted = 0;   // gated in and fused (GlobalBallFilter::Result::fused)
  long rejected = 0;   // outliers: farther than the gate from the grid's most likely cell
  long stale = 0;      // older than the last integrated time: ignored by the filter
};

struct RobotStatus {
  std::uint8_t robot = 0;  // shirt number (the message header's sender)
  long messages = 0;       // observation messages integrated
  BallCounters ball;
};

struct GlobalIntegrationStatus {
  TimePoint stamp{};
  long messages = 0;  // observation messages integrated (all robots)
  BallCounters ball;  // all robots
  // Messages received but not integrated:
  long without_observations = 0;  // role announcements, global models, empty messages
  long garbled = 0;               // bad sender, team, numbers or covariance (see last_problem)
  long out_of_order = 0;          // sent before the last integrated message, or a repeated sequence
  long global_sent = 0;           // global-model messages sent
  std::string last_problem;       // why the last garbled message was skipped
  std::vector<RobotStatus> robots;  // ordered by shirt number

  /// rejected / sightings over all robots (0 without sightings).
  double rejected_share() const {
    return ball.sightings > 0 ? static_cast<double>(ball.rejected) / ball.sightings : 0.0;
  }
};

}  // namespace csf::global_integration

CSF_REPRESENTATION(csf::global_integration::GlobalIntegrationStatus,
                   "csf.global_integration.GlobalIntegrationStatus");
