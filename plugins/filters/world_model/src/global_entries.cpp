#include "global_entries.hpp"

#include <algorithm>
#include <cmath>

namespace csf::world_model {
namespace {

bool finite(const model::TrackedObject& o) {
  return o.state.allFinite() && o.covariance.allFinite();
}

}  // namespace

bool GlobalEntries::receive(const model::TeamInbox& inbox) {
  bool taken = false;
  for (const auto& m : inbox.messages) {
    if (!m.global || m.header.sender != model::kGlobalIntegrator) continue;
    if (model_ && m.header.sent <= sent_) continue;  // older than what we hold
    model_ = *m.global;
    // A garbled entry (NaN) must not reach the world model.
    if (model_->ball && !finite(*model_->ball)) model_->ball.reset();
    std::erase_if(model_->players, [](const model::TrackedObject& p) { return !finite(p); });
    sent_ = m.header.sent;
    taken = true;
  }
  return taken;
}

void GlobalEntries::expire(TimePoint t) {
  if (model_ && seconds(t - sent_) > config_.stale_after) model_.reset();
}

model::TrackedObject GlobalEntries::predicted_ball(const model::TrackedObject& b,
                                                   TimePoint t) const {
  model::TrackedObject out = b;
  const double dt = seconds(t - b.stamp);
  if (config_.predict && dt > 0.0) {
    perception::BallKalman k(config_.ball_motion);
    k.initiate(b.state, b.covariance);
    k.predict(dt);
    out.state = k.state();
    out.covariance = k.covariance();
  }
  out.stamp = std::max(t, b.stamp);
  return out;
}

model::TrackedObject GlobalEntries::predicted_player(const model::TrackedObject& p,
                                                     TimePoint t) const {
  model::TrackedObject out = p;
  const double dt = seconds(t - p.stamp);
  if (config_.predict && dt > 0.0) {
    perception::PlayerTrack k(config_.player_motion);
    k.initiate(p.state, p.covariance);
    k.predict(dt);
    out.state = k.state();
    out.covariance = k.covariance();
  }
  out.stamp = std::max(t, p.stamp);
  return out;
}

std::optional<model::TrackedObject> GlobalEntries::ball(TimePoint t) const {
  if (!model_ || !model_->ball) return std::nullopt;
  return predicted_ball(*model_->ball, t);
}

std::optional<TimePoint> GlobalEntries::ball_observed() const {
  if (!model_ || !model_->ball) return std::nullopt;
  return model_->ball_observed.value_or(model_->ball->stamp);
}

std::vector<model::TrackedObject> GlobalEntries::players(TimePoint t) const {
  std::vector<model::TrackedObject> out;
  if (!model_) return out;
  for (const auto& p : model_->players) out.push_back(predicted_player(p, t));
  return out;
}

}  // namespace csf::world_model
