#pragma once
// The parameters of GlobalIntegration. Every figure of the global ball filter (GlobalBallFilter:
// observation model eqs. 7–8, Kalman filter eqs. 9–11, Markov grid eqs. 12–15, gates, timeout)
// and of the player tracker (PlayerTracker: gate, timeout, Σ_a of eq. 4, Σ_s) is a component
// parameter, bound (csf::ParameterBindings) to its member of perception::FusionConfig (the
// configuration `csf fuse` uses too) and to the key the config's validate() names, so defaults
// come from the library (one source of the figures), and a validate() error is reported with the
// parameter the user wrote. Sources of the defaults: docs/perception.md and
// docs/plugins_perception.md.
#include <chrono>

#include <csf/component.hpp>
#include <csf/perception/fusion_replay.hpp>

namespace csf::global_integration {

/// Where the covariances of the observations come from.
enum class CovarianceSource {
  reported,    // the robots' (ObservationReporter: eqs. 7–8 for the ball, Σ_s for players)
  configured,  // recomputed here from positions, as `csf fuse` does
};

struct IntegrationSettings {
  perception::FusionConfig fusion;
  Duration send_period = std::chrono::milliseconds(100);
  CovarianceSource covariance = CovarianceSource::reported;
  int max_player = 11;  // senders 1..max_player are accepted
  int team = -1;        // only messages of this team (-1: any)
};

void declare_parameters(ComponentSpec& spec);
/// Reads and validates; a validate() refusal becomes csf::Error(parameter_range)
/// "GlobalIntegration: parameter '<name>' is invalid: <validate's message>".
IntegrationSettings read_parameters(const Parameters& parameters);

}  // namespace csf::global_integration
