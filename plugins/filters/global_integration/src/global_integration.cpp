// GlobalIntegration: the global sensor integration module of the off-field computer (paper
// III-B, Fig. 3), run as team player 0 (model::kGlobalIntegrator). "All players send their own
// position, the position of observed other players and the position of the ball (if detected)";
// every message with observations received since the last cycle is fed, in the order of the
// header's send time (ties: sender, sequence), to a GlobalBallFilter (Markov grid as observation
// filter in front of the ball Kalman filter, III-D/E) and a PlayerTracker (III-C: "tracks
// containing position measurements from an own player are marked as teammate, all others as
// opponent"). The integration time of a message is its send time.
//
// "The fused positions of players and ball are sent back to all robots on a regular basis":
// every send_period seconds one TeamMessage with `global` — the ball (state with heading and
// speed, covariance) and every player track (teammate with its shirt number, or opponent),
// predicted to now. Default 0.1 s: once per 100 ms cycle, the rate at which the robots report;
// the paper gives no figure ("on a regular basis"), but the global model it describes is
// "usually 100–200 ms old", which fits one send per cycle plus the network. The filters' time is
// not advanced to the send time (a message sent earlier but received next cycle would otherwise
// be stale): the estimates are predicted copies, and tracks beyond their timeouts are left out.
//
// Messages sent before the last integrated one, or repeating a sender's sequence number, are
// out of order and skipped (the filters cannot go back in time). Garbled messages are skipped
// and counted (observation_reader.hpp); the status representation has all counters.
#include <csf/global_integration/status.hpp>
#include <csf/model/team_message.hpp>
#include <csf/perception/ball_fusion.hpp>
#include <csf/perception/player_tracker.hpp>
#include <csf/plugin.hpp>

#include <algorithm>
#include <map>
#include <memory>
#include <optional>

#include "observation_reader.hpp"
#include "settings.hpp"

namespace {

using csf::global_integration::GlobalIntegrationStatus;
using csf::global_integration::RobotInput;
using csf::model::TeamMessage;

class GlobalIntegration final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    auto spec = csf::ComponentSpec("GlobalIntegration", csf::ComponentKind::filter)
                    .summary(
                        "Fuses the observations of all robots into the global model and "
                        "sends it back (paper III-B to III-E)");
    csf::global_integration::declare_parameters(spec);
    return spec.requires_<csf::model::TeamInbox>()
        .provides<csf::model::TeamOutbox>()
        .provides<csf::model::GlobalModel>()
        .provides<GlobalIntegrationStatus>();
  }

  void configure(const csf::Parameters& p) override {
    settings_ = csf::global_integration::read_parameters(p);
    ball_ = std::make_unique<csf::perception::GlobalBallFilter>(settings_.fusion.ball_filter);
    players_ = std::make_unique<csf::perception::PlayerTracker>(settings_.fusion.player_tracker);
  }

  void tick(csf::Context& context) override {
    const csf::TimePoint now = context.now();
    if (context.updated<csf::model::TeamInbox>())
      integrate(context.read<csf::model::TeamInbox>(), now);

    auto& model = context.write<csf::model::GlobalModel>();
    model = estimate(now);
    auto& outbox = context.write<csf::model::TeamOutbox>();
    outbox.messages.clear();
    // A microsecond of slack: a period given in seconds is not exact in nanoseconds.
    if (!next_send_ || now + std::chrono::microseconds(1) >= *next_send_) {
      next_send_ = next_send_ ? *next_send_ + settings_.send_period : now + settings_.send_period;
      if (*next_send_ <= now) next_send_ = now + settings_.send_period;  // no burst after a gap
      TeamMessage message;
      message.global = model;
      outbox.messages.push_back(std::move(message));
      ++status_.global_sent;
    }
    status_.stamp = now;
    context.write<GlobalIntegrationStatus>() = status_;
  }

 private:
  void integrate(const csf::model::TeamInbox& inbox, csf::TimePoint now) {
    std::vector<const TeamMessage*> order;
    for (const auto& m : inbox.messages) order.push_back(&m);
    std::stable_sort(order.begin(), order.end(), [](const TeamMessage* a, const TeamMessage* b) {
      const auto& x = a->header;
      const auto& y = b->header;
      if (x.sent != y.sent) return x.sent < y.sent;
      if (x.sender != y.sender) return x.sender < y.sender;
      return x.sequence < y.sequence;
    });
    for (const TeamMessage* m : order) {
      auto reading = csf::global_integration::read_observations(*m, settings_, now);
      if (reading.without_observations) {
        ++status_.without_observations;
      } else if (!reading.input) {
        ++status_.garbled;
        status_.last_problem = reading.problem;
      } else if (out_of_order(m->header)) {
        ++status_.out_of_order;
      } else {
        integrate(*reading.input);
        last_sequence_[m->header.sender] = m->header.sequence;
        last_integrated_ = m->header.sent;
      }
    }
  }

  bool out_of_order(const csf::model::MessageHeader& h) const {
    if (last_integrated_ && h.sent < *last_integrated_) return true;
    const auto it = last_sequence_.find(h.sender);
    return h.sequence != 0 && it != last_sequence_.end() && h.sequence <= it->second;
  }

  void integrate(const RobotInput& in) {
    auto& robot = robot_status(in.robot);
    ++robot.messages;
    ++status_.messages;
    if (in.ball) {
      const auto result = ball_->integrate(*in.ball, in.sent, in.robot);
      for (auto* c : {&robot.ball, &status_.ball}) {
        ++c->sightings;
        if (result.outcome == csf::perception::GlobalBallFilter::Outcome::stale) {
          ++c->stale;
        } else if (result.fused) {
          ++c->accepted;
        } else {
          ++c->rejected;
        }
      }
      if (result.fused) last_ball_fused_ = in.sent;
    }
    players_->integrate(in.report, in.sent);
  }

  csf::global_integration::RobotStatus& robot_status(int robot) {
    auto& robots = status_.robots;
    auto it = std::lower_bound(
        robots.begin(), robots.end(), robot,
        [](const csf::global_integration::RobotStatus& r, int n) { return r.robot < n; });
    if (it == robots.end() || it->robot != robot) {
      csf::global_integration::RobotStatus r;
      r.robot = static_cast<std::uint8_t>(robot);
      it = robots.insert(it, r);
    }
    return *it;
  }

  // A ball predicted for seconds without a sighting runs on in a straight line; the walls stop
  // the real one. Where the prediction leaves the field it is held at the field's edge, at rest
  // (before, a lost ball was reported metres outside the field).
  static void keep_on_field(csf::model::TrackState& state, double half_length, double half_width) {
    const double x = std::clamp(state(0), -half_length, half_length);
    const double y = std::clamp(state(1), -half_width, half_width);
    if (x != state(0) || y != state(1)) {
      state(0) = x;
      state(1) = y;
      state(3) = 0.0;
      state(4) = 0.0;
    }
  }

  // The fused model predicted to `now`, leaving out tracks older than their timeouts.
  csf::model::GlobalModel estimate(csf::TimePoint now) const {
    csf::model::GlobalModel model;
    const auto& bc = settings_.fusion.ball_filter;
    if (auto b = ball_->estimate();
        b && last_ball_fused_ && csf::seconds(now - *last_ball_fused_) <= bc.track_timeout) {
      const double dt = csf::seconds(now - b->stamp);
      if (dt > 0.0) {
        csf::perception::BallKalman k(bc.kalman);
        k.initiate(b->state, b->covariance);
        k.predict(dt);
        b->state = k.state();
        b->covariance = k.covariance();
        b->stamp = now;
        keep_on_field(b->state, bc.field_length / 2, bc.field_width / 2);
      }
      model.ball = *b;
      model.ball_observed = *last_ball_fused_;
    }
    const double timeout = settings_.fusion.player_tracker.track_timeout;
    for (const auto& p : players_->estimates_at(now)) {
      if (csf::seconds(now - p.last_update) <= timeout)
        model.players.push_back(p.to_tracked_object());
    }
    return model;
  }

  csf::global_integration::IntegrationSettings settings_;
  std::unique_ptr<csf::perception::GlobalBallFilter> ball_;
  std::unique_ptr<csf::perception::PlayerTracker> players_;
  GlobalIntegrationStatus status_;
  std::optional<csf::TimePoint> last_integrated_, last_ball_fused_, next_send_;
  std::map<int, std::uint64_t> last_sequence_;
};

}  // namespace

CSF_COMPONENT(GlobalIntegration);
