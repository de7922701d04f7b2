// The remembered ball (ball_memory.hpp).
#include "ball_memory.hpp"

#include <csf/fields/geometry.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace csf::world_model {

namespace {

// A remembered ball may have been moved by anything the robot does not see; its position
// uncertainty grows at this speed (added to the last estimate's standard deviation).
constexpr double kSpreadSpeed = 0.3;  // m/s
// A ball hidden behind a robot lies about this far beyond the robot's centre: half a body and
// a ball radius.
constexpr double kBehind = 0.32;  // m

const model::PlayerEstimate* nearest(const std::vector<model::PlayerEstimate>& players,
                                     const Eigen::Vector2d& to, double within) {
  const model::PlayerEstimate* best = nullptr;
  double best_d = within;
  for (const auto& p : players) {
    const double d = (p.track.position() - to).norm();
    if (d <= best_d) {  // a non-finite track never compares: skipped
      best_d = d;
      best = &p;
    }
  }
  return best;
}

}  // namespace

void BallMemoryConfig::validate() const {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(what);
  };
  require(std::isfinite(hold_s) && hold_s >= 0.0, "hold_s must be >= 0");
  require(std::isfinite(carry_distance) && carry_distance >= 0.0, "carry_distance must be >= 0");
  require(std::isfinite(carry_gate) && carry_gate > 0.0, "carry_gate must be > 0");
  require(std::isfinite(reanchor_distance) && reanchor_distance >= 0.0,
          "reanchor_distance must be >= 0");
  require(std::isfinite(camera_fov) && camera_fov > 0.0 && camera_fov <= 2 * std::numbers::pi,
          "camera_fov must be in (0, 2 pi]");
  require(std::isfinite(camera_range) && camera_range > 0.0, "camera_range must be > 0");
  require(std::isfinite(camera_mount), "camera_mount must be finite");
  require(std::isfinite(view_margin) && view_margin >= 0.0, "view_margin must be >= 0");
  require(std::isfinite(occluder_radius) && occluder_radius >= 0.0, "occluder_radius must be >= 0");
  require(disprove_cycles >= 1, "disprove_cycles must be >= 1");
}

BallMemory::BallMemory(const BallMemoryConfig& config) : config_(config) {
  config_.validate();
}

void BallMemory::refresh(const model::TrackedObject& ball, TimePoint observed,
                         const std::vector<model::PlayerEstimate>& opponents) {
  if (!ball.state.allFinite()) return;
  if (disproved_ && observed <= *disproved_) return;
  if (ball_ && observed < estimated_) return;
  ball_ = ball;
  estimated_ = observed;
  in_plain_view_ = 0;
  carrier_.reset();
  if (const auto* o = nearest(opponents, ball.position(), config_.carry_distance)) {
    carrier_ = o->track.position();
    offset_ = ball.position() - *carrier_;
  }
}

std::optional<model::TrackedObject> BallMemory::recall(
    const model::Pose2D& self, const std::vector<model::PlayerEstimate>& teammates,
    const std::vector<model::PlayerEstimate>& opponents, TimePoint now) {
  if (!ball_) return std::nullopt;
  const double age = std::chrono::duration<double>(now - estimated_).count();
  if (config_.hold_s <= 0.0 || age > config_.hold_s) {
    forget();
    return std::nullopt;
  }
  model::TrackedObject out = *ball_;
  out.stamp = now;
  out.state(3) = 0.0;  // a hidden ball's own speed is unknown: it lies still ...
  out.state(4) = 0.0;
  if (carrier_) {
    // ... unless an opponent pushes it: then it goes where that opponent goes.
    if (const auto* o = nearest(opponents, *carrier_, config_.carry_gate)) {
      carrier_ = o->track.position();
      out.state(2) = o->track.state(2);
      out.state(3) = o->track.state(3);
    }
    out.state.head<2>() = *carrier_ + offset_;
  }
  for (const int axis : {0, 1}) {
    const double spread = std::sqrt(std::max(0.0, out.covariance(axis, axis))) + kSpreadSpeed * age;
    out.covariance(axis, axis) = spread * spread;
  }
  out.covariance(0, 1) = out.covariance(1, 0) = 0.0;
  if (hidden(self, out.position(), teammates, opponents)) {
    in_plain_view_ = 0;
  } else if (++in_plain_view_ >= config_.disprove_cycles) {
    // Not where it was: the nearest place it can be hidden is behind the opponent closest to
    // that spot (opponents crowd round the ball and push it). Without one, it is forgotten.
    const auto* o = nearest(opponents, out.position(), config_.reanchor_distance);
    if (o == nullptr) {
      disproved_ = estimated_;
      forget();
      return std::nullopt;
    }
    carrier_ = o->track.position();
    const Eigen::Vector2d away = *carrier_ - self.position();
    offset_ =
        away.norm() > 0.0 ? Eigen::Vector2d(kBehind * away.normalized()) : Eigen::Vector2d::Zero();
    out.state.head<2>() = *carrier_ + offset_;
    in_plain_view_ = 0;
  }
  ball_->state.head<2>() = out.state.head<2>();  // where it is remembered from now on
  return out;
}

void BallMemory::forget() {
  ball_.reset();
  carrier_.reset();
  in_plain_view_ = 0;
}

bool BallMemory::hidden(const model::Pose2D& self, const Eigen::Vector2d& ball,
                        const std::vector<model::PlayerEstimate>& teammates,
                        const std::vector<model::PlayerEstimate>& opponents) const {
  const Eigen::Vector2d eye = self.position();
  const Eigen::Vector2d d = ball - eye;
  if (d.norm() > config_.camera_range - config_.view_margin) return true;
  const double bearing =
      model::normalize_angle(std::atan2(d.y(), d.x()) - self.theta - config_.camera_mount);
  if (std::abs(bearing) > config_.camera_fov / 2 - config_.view_margin) return true;
  for (const auto* players : {&teammates, &opponents}) {
    for (const auto& p : *players) {
      const Eigen::Vector2d q = p.track.position();
      if (!q.allFinite()) continue;
      // Only a player between the camera and the ball hides it, not one beyond it.
      if ((q - eye).dot(d) <= 0.0 || (q - eye).norm() >= d.norm()) continue;
      if (fields::distance_to_segment(q, {eye, ball}) < config_.occluder_radius) return true;
    }
  }
  return false;
}

}  // namespace csf::world_model
