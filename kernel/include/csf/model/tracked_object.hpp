#pragma once
// A tracked object: state (x, y, θ, v, ω) with covariance, as the paper's player and ball
// Kalman filters keep it (eqs. 1–6 and 9–11).
#include <Eigen/Core>
#include <cstdint>

#include "csf/model/geometry.hpp"
#include "csf/time.hpp"

namespace csf::model {

using TrackState = Eigen::Matrix<double, 5, 1>;  // x [m], y [m], θ [rad], v [m/s], ω [rad/s]
using TrackCovariance = Eigen::Matrix<double, 5, 5>;

enum class ObjectIdentity : std::uint8_t { unknown, teammate, opponent, self, ball };

struct TrackedObject {
  std::uint32_t id = 0;
  ObjectIdentity identity = ObjectIdentity::unknown;
  std::uint8_t player = 0;  // shirt number when identity is teammate/self, else 0
  TimePoint stamp{};
  TrackState state = TrackState::Zero();
  TrackCovariance covariance = TrackCovariance::Identity();

  Pose2D pose() const { return {state(0), state(1), state(2)}; }
  Eigen::Vector2d position() const { return state.head<2>(); }
};

}  // namespace csf::model

CSF_REPRESENTATION(csf::model::TrackedObject, "csf.model.TrackedObject");
