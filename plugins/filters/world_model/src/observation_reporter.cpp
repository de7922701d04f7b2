// ObservationReporter: what this robot tells the global sensor integration (paper III-B): "All
// players send their own position, the position of observed other players and the position of
// the ball (if detected)". Every `period` seconds one TeamMessage with `observations`:
//  * self: the own pose and speeds with covariance, from the world model;
//  * ball: this cycle's ball sighting, if the ball percept was updated and saw the ball, as a
//    global position with the covariance of eqs. 7–8 (BallObservation::from_percept from the own
//    pose). The raw sighting, not the world model's smoothed ball: the global filter fuses the
//    sightings of all robots as independent measurements (eqs. 5–6) and gates them against its
//    grid with this covariance, and the local Kalman estimate's errors are correlated from cycle
//    to cycle (fusing it every cycle would make the global ball over-confident);
//  * players: the world model's players with Source::local (never those from the global model:
//    that would feed the global model its own output), with their covariances.
// Nothing is sent while the robot is not localized: neither its pose nor the positions derived
// from it are worth fusing.
//
// The period: the paper's robots ran every module every 100 ms and sent their observations each
// cycle (the role statistics of IV-C: "the cycle time of our robots is 100 msec", a role change
// is seen "the next time it sends an information package"), hence the default 0.1 s. A longer
// period keeps its phase (the next send is due `period` after the last due time), so 0.25 s at
// 0.1 s cycles sends at 0, 0.3, 0.5, 0.8, 1.0 s.
#include <csf/model/sensors.hpp>
#include <csf/model/team_message.hpp>
#include <csf/model/world_model.hpp>
#include <csf/perception/ball_observation.hpp>
#include <csf/plugin.hpp>

#include <chrono>
#include <cmath>
#include <optional>

#include "world_model_parameters.hpp"

namespace {

using csf::model::Source;

class ObservationReporter final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    using P = csf::ParameterSpec;
    auto spec = csf::ComponentSpec("ObservationReporter", csf::ComponentKind::filter)
                    .summary(
                        "Sends own pose, ball sighting and locally observed players to the global "
                        "sensor integration")
                    .parameter(P::real("period", 0.1, "s", "time between two observation messages")
                                   .range(0.001, 60.0));
    csf::world_model::declare_ball_observation_parameters(spec);
    return spec.requires_<csf::model::WorldModel>()
        .requires_<csf::model::BallPercept>()
        .provides<csf::model::TeamOutbox>();
  }

  void configure(const csf::Parameters& p) override {
    period_ =
        std::chrono::duration_cast<csf::Duration>(std::chrono::duration<double>(p.real("period")));
    observation_ = csf::world_model::read_ball_observation_parameters("ObservationReporter", p);
  }

  void tick(csf::Context& context) override {
    auto& outbox = context.write<csf::model::TeamOutbox>();
    outbox.messages.clear();
    const csf::TimePoint now = context.now();
    // A microsecond of slack: periods given in seconds are not exact in nanoseconds.
    if (next_due_ && now + std::chrono::microseconds(1) < *next_due_) return;
    const auto& world = context.read<csf::model::WorldModel>();
    if (!world.localized) return;  // retried next cycle
    next_due_ = next_due_ ? *next_due_ + period_ : now + period_;
    if (*next_due_ <= now) next_due_ = now + period_;  // after a gap: no burst of messages

    csf::model::Observations o;
    o.self = world.self;
    o.self.identity = csf::model::ObjectIdentity::self;
    if (context.updated<csf::model::BallPercept>()) {
      const auto& b = context.read<csf::model::BallPercept>();
      if (b.seen && std::isfinite(b.range) && std::isfinite(b.heading) && b.range >= 0.0) {
        const auto s = csf::perception::BallObservation::from_percept(world.self.pose(), b.range,
                                                                      b.heading, observation_);
        csf::model::TrackedObject ball;
        ball.identity = csf::model::ObjectIdentity::ball;
        ball.stamp = now;
        ball.state = s.mean;
        ball.covariance = s.covariance;
        o.ball = ball;
      }
    }
    for (const auto* list : {&world.teammates, &world.opponents}) {
      for (const auto& p : *list) {
        if (p.source == Source::local) o.players.push_back(p.track);
      }
    }
    csf::model::TeamMessage message;
    message.observations = std::move(o);
    outbox.messages.push_back(std::move(message));
  }

 private:
  csf::Duration period_{};
  csf::perception::BallObservationConfig observation_;
  std::optional<csf::TimePoint> next_due_;
};

}  // namespace

CSF_COMPONENT(ObservationReporter);
