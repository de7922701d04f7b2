#include "observation_reader.hpp"

#include <fmt/format.h>
#include <Eigen/Cholesky>

#include <cmath>

namespace csf::global_integration {
namespace {

using model::TrackedObject;

// Empty when fine, else what is wrong with the object.
std::string check(const TrackedObject& o, const char* what, bool need_covariance) {
  if (!o.state.allFinite()) return fmt::format("{}: a coordinate is not finite", what);
  if (!o.covariance.allFinite()) return fmt::format("{}: a covariance entry is not finite", what);
  if (!need_covariance) return {};
  const double scale = std::max(1.0, o.covariance.cwiseAbs().maxCoeff());
  if ((o.covariance - o.covariance.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
    return fmt::format("{}: covariance not symmetric", what);
  Eigen::LLT<model::TrackCovariance> llt(o.covariance);
  if (llt.info() != Eigen::Success)
    return fmt::format("{}: covariance not positive definite", what);
  return {};
}

}  // namespace

Reading read_observations(const model::TeamMessage& message, const IntegrationSettings& settings,
                          TimePoint now) {
  Reading r;
  if (!message.observations) {
    r.without_observations = true;
    return r;
  }
  const auto& h = message.header;
  if (h.sender < 1 || h.sender > settings.max_player) {
    r.problem = fmt::format("sender {} is not a player number in 1..{}", int{h.sender},
                            settings.max_player);
    return r;
  }
  if (settings.team >= 0 && h.team != settings.team) {
    r.problem =
        fmt::format("player {}: team {}, expected {}", int{h.sender}, int{h.team}, settings.team);
    return r;
  }
  if (h.sent > now) {
    r.problem = fmt::format("player {}: sent at {:.3f} s, after now ({:.3f} s)", int{h.sender},
                            seconds(h.sent), seconds(now));
    return r;
  }
  const auto& o = *message.observations;
  const bool reported = settings.covariance == CovarianceSource::reported;
  std::string problem = check(o.self, "self", reported);
  if (problem.empty() && o.ball) problem = check(*o.ball, "ball", reported);
  for (std::size_t i = 0; problem.empty() && i < o.players.size(); ++i)
    problem = check(o.players[i], fmt::format("players[{}]", i).c_str(), reported);
  if (!problem.empty()) {
    r.problem = fmt::format("player {}: {}", int{h.sender}, problem);
    return r;
  }

  const auto& config = settings.fusion;
  const model::Pose2D pose = o.self.pose();
  RobotInput in;
  in.robot = h.sender;
  in.sent = h.sent;
  in.report.robot = h.sender;
  if (o.ball) {
    if (reported) {
      perception::BallObservation b;
      b.mean = o.ball->state;
      b.covariance = o.ball->covariance;
      b.observer = pose;
      const Eigen::Vector2d d = o.ball->position() - pose.position();
      b.range = d.norm();
      b.bearing = model::normalize_angle(std::atan2(d.y(), d.x()) - pose.theta);
      in.ball = b;
    } else {
      in.ball = perception::BallObservation::from_global(pose, o.ball->position(),
                                                         config.ball_filter.observation);
    }
  }
  const auto& oc = config.player_tracker.observation;
  in.report.own_pose = reported ? perception::PlayerObservation{o.self.state, o.self.covariance}
                                : perception::PlayerObservation::own_pose(o.self.state, oc);
  for (const auto& p : o.players) {
    in.report.seen.push_back(reported
                                 ? perception::PlayerObservation{p.state, p.covariance}
                                 : perception::PlayerObservation::seen_position(p.position(), oc));
  }
  r.input = std::move(in);
  return r;
}

}  // namespace csf::global_integration
