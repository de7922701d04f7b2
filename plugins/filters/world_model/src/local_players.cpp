#include "local_players.hpp"

#include <algorithm>
#include <limits>

namespace csf::world_model {

void LocalPlayers::observe(const std::vector<Eigen::Vector2d>& positions, TimePoint t) {
  const auto frame = differentiator_.update(positions, t);
  if (frame.empty() && !positions.empty()) return;  // a frame not after the last one: ignored
  std::vector<LocalPlayer> next;
  std::vector<bool> continued(entries_.size(), false);
  for (const auto& object : frame) {
    const auto it = std::find_if(entries_.begin(), entries_.end(),
                                 [&](const LocalPlayer& e) { return e.object.id == object.id; });
    if (it != entries_.end()) {
      continued[static_cast<std::size_t>(it - entries_.begin())] = true;
      LocalPlayer e = *it;
      e.object = object;
      e.last_seen = t;
      next.push_back(e);
      continue;
    }
    // A new object: if it is one that was missed for a few frames, take over that entry.
    std::size_t best = entries_.size();
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < entries_.size(); ++j) {
      if (continued[j]) continue;
      const double d = (track(entries_[j], t).position() - object.position).norm();
      if (d <= config_.differentiation.gate_distance && d < best_d) {
        best = j;
        best_d = d;
      }
    }
    LocalPlayer e;
    if (best < entries_.size()) {
      continued[best] = true;  // replaced
      e.identity = entries_[best].identity;
      e.player = entries_[best].player;
    }
    e.object = object;
    e.last_seen = t;
    next.push_back(e);
  }
  // Entries not seen in this frame linger until expire() drops them.
  for (std::size_t j = 0; j < entries_.size(); ++j) {
    if (!continued[j]) next.push_back(entries_[j]);
  }
  entries_ = std::move(next);
}

void LocalPlayers::expire(TimePoint t) {
  std::erase_if(entries_, [&](const LocalPlayer& e) {
    return seconds(t - e.last_seen) > config_.stale_after;
  });
}

model::TrackedObject LocalPlayers::track(const LocalPlayer& e, TimePoint t) const {
  model::TrackedObject o = e.object.to_tracked_object();
  const double dt = std::max(0.0, seconds(t - e.last_seen));
  o.state.head<2>() += e.object.velocity * dt;
  o.stamp = t;
  o.identity = e.identity;
  o.player = e.player;
  const bool moving = e.object.heading.has_value();
  const double st = moving ? config_.sigma_theta : config_.unknown_sigma_theta;
  const double sv = moving ? config_.sigma_speed : config_.unknown_sigma_speed;
  const double sw =
      e.object.turn_rate.has_value() ? config_.sigma_turn_rate : config_.unknown_sigma_turn_rate;
  o.covariance.setZero();
  o.covariance.diagonal() << config_.sigma_xy * config_.sigma_xy,
      config_.sigma_xy * config_.sigma_xy, st * st, sv * sv, sw * sw;
  return o;
}

}  // namespace csf::world_model
