// Eqs. (1)–(6): one player track's Kalman filter (paper III-C).
#include "csf/perception/player_track.hpp"

#include <gtest/gtest.h>

#include "perception_test_util.hpp"

#include <cmath>
#include <numbers>

#include "csf/model/geometry.hpp"

namespace csf::perception {
namespace {

constexpr double kPi = std::numbers::pi;

using testing::state;

TrackCovariance numeric_jacobian(const TrackState& x, double t) {
  return testing::numeric_jacobian([&](const TrackState& s) { return player_motion(s, t); }, x);
}

TEST(PlayerMotion, StraightLineForZeroTurnRate) {
  // ω = 0: eq. (2) exactly, x + cos θ·v·t, y + sin θ·v·t; 1e-12 is rounding on values ≈ 4.
  const TrackState moved = player_motion(state(1, 2, 0.3, 1.5, 0), 2.0);
  EXPECT_NEAR(moved(0), 1 + std::cos(0.3) * 3.0, 1e-12);
  EXPECT_NEAR(moved(1), 2 + std::sin(0.3) * 3.0, 1e-12);
  EXPECT_NEAR(moved(2), 0.3, 1e-15);
  EXPECT_EQ(moved(3), 1.5);
  EXPECT_EQ(moved(4), 0.0);
  // Reversing: v < 0 drives backwards along the body heading.
  const TrackState back = player_motion(state(0, 0, kPi / 2, -1.0, 0), 1.0);
  EXPECT_NEAR(back(0), 0.0, 1e-12);
  EXPECT_NEAR(back(1), -1.0, 1e-12);
}

TEST(PlayerMotion, CircleArcForNonZeroTurnRate) {
  // Closed form: the centre is c = p + r(−sin θ, cos θ) with r = v/ω; after t the robot is at
  // c + r(sin(θ + ωt), −cos(θ + ωt)) with heading θ + ωt. 1e-12: rounding of sin/cos at r ≤ 2 m.
  for (const double omega : {1.3, -0.7, 0.01, 4.0}) {
    for (const double t : {0.033, 0.5, 2.0}) {
      const double x = 0.4, y = -1.1, theta = 2.9, v = 0.8, r = v / omega;
      const TrackState moved = player_motion(state(x, y, theta, v, omega), t);
      const double cx = x - r * std::sin(theta), cy = y + r * std::cos(theta);
      SCOPED_TRACE(::testing::Message() << "omega " << omega << " t " << t);
      EXPECT_NEAR(moved(0), cx + r * std::sin(theta + omega * t), 1e-12 * std::max(1.0, r));
      EXPECT_NEAR(moved(1), cy - r * std::cos(theta + omega * t), 1e-12 * std::max(1.0, r));
      EXPECT_NEAR(moved(2), csf::model::normalize_angle(theta + omega * t), 1e-12);
    }
  }
  // A full turn comes back to the start.
  const TrackState round = player_motion(state(1, 1, 0.2, 1.0, 2 * kPi), 1.0);
  EXPECT_NEAR(round(0), 1.0, 1e-12);
  EXPECT_NEAR(round(1), 1.0, 1e-12);
}

TEST(PlayerMotion, SeriesAndClosedFormAgreeAtTheThreshold) {
  // Just below kSeriesTurn F_s uses the series, just above the closed form; both must be the
  // circle arc. The reference here is the textbook c + r(sin(θ + φ), −cos(θ + φ)) with r = v/ω
  // = 2000 m, whose own cancellation is ≈ r·1e-16·few ≈ 1e-12: tolerance 1e-11.
  for (const double omega : {0.999 * kSeriesTurn, 1.001 * kSeriesTurn, -0.999 * kSeriesTurn}) {
    const double x = 0.0, y = 0.0, theta = 0.7, v = 2.0, t = 1.0, r = v / omega;
    const TrackState moved = player_motion(state(x, y, theta, v, omega), t);
    const double cx = x - r * std::sin(theta), cy = y + r * std::cos(theta);
    EXPECT_NEAR(moved(0), cx + r * std::sin(theta + omega * t), 1e-11) << omega;
    EXPECT_NEAR(moved(1), cy - r * std::cos(theta + omega * t), 1e-11) << omega;
  }
}

TEST(PlayerMotion, JacobianMatchesNumericDifferences) {
  for (const TrackState& x :
       {state(1, 2, 0.3, 1.5, 0.0), state(-2, 0.5, -2.8, 0.9, 0.0), state(0, 0, 1.0, -0.6, 0.0),
        state(1, 2, 0.3, 1.5, 1.3), state(0, 0, 3.0, 0.7, -2.5), state(0, 0, -1.2, 1.0, 1e-5),
        state(0, 0, 0.7, 2.0, 0.999 * kSeriesTurn), state(0, 0, 0.7, 2.0, 1.001 * kSeriesTurn)}) {
    for (const double t : {0.1, 1.0, 2.0}) {
      SCOPED_TRACE(::testing::Message() << "x " << x.transpose() << " t " << t);
      const TrackCovariance analytic = player_motion_jacobian(x, t);
      const TrackCovariance numeric = numeric_jacobian(x, t);
      EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-7) << "analytic\n"
                                                                  << analytic << "\nnumeric\n"
                                                                  << numeric;
    }
  }
  // At ω = 0 the ω column is not zero: turning bends the path, ∂x'/∂ω = −½ v t² sin θ.
  const TrackCovariance j = player_motion_jacobian(state(0, 0, 0.3, 1.5, 0), 2.0);
  EXPECT_NEAR(j(0, 4), -0.5 * 1.5 * 4.0 * std::sin(0.3), 1e-14);
  EXPECT_NEAR(j(1, 4), 0.5 * 1.5 * 4.0 * std::cos(0.3), 1e-14);
  EXPECT_EQ(j(2, 4), 2.0);
}

TEST(PlayerTrack, InitiationTakesTheObservation) {
  PlayerTrack track;
  const PlayerObservation o = PlayerObservation::seen(state(1, 2, 3.5, 0.5, 0.1), {});
  track.initiate(o);                                    // eq. (1)
  EXPECT_NEAR(track.state()(2), 3.5 - 2 * kPi, 1e-15);  // wrapped
  EXPECT_EQ(track.state()(0), 1.0);
  EXPECT_EQ(track.covariance(), o.covariance);
}

TEST(PlayerTrack, PredictionAddsSigmaATimesT) {
  // From Σ_r = 0: Σ_r = Σ_a(t) = diag(σ² t) exactly (∇F·0·∇Fᵀ = 0).
  PlayerMotionConfig config;
  PlayerTrack track(config);
  track.initiate(state(0, 0, 0.5, 1.0, 0.4), TrackCovariance::Zero());
  track.predict(0.25);
  TrackState expected;
  expected << config.sigma_x * config.sigma_x, config.sigma_y * config.sigma_y,
      config.sigma_theta * config.sigma_theta, config.sigma_speed * config.sigma_speed,
      config.sigma_turn_rate * config.sigma_turn_rate;
  EXPECT_LT((track.covariance() - TrackCovariance(expected.asDiagonal()) * 0.25).norm(), 1e-15);
  // From a general Σ_r: eq. (3) with the Jacobian at the prior mean.
  TrackCovariance p = TrackCovariance::Identity() * 0.01;
  p(0, 3) = p(3, 0) = 0.002;
  const TrackState x = state(0, 0, 0.5, 1.0, 0.4);
  track.initiate(x, p);
  track.predict(0.5);
  const TrackCovariance j = player_motion_jacobian(x, 0.5);
  const TrackCovariance want = j * p * j.transpose() + TrackCovariance(expected.asDiagonal()) * 0.5;
  EXPECT_LT((track.covariance() - want).norm(), 1e-14);
  EXPECT_LT((track.state() - player_motion(x, 0.5)).norm(), 1e-15);
  // t = 0 changes nothing.
  const TrackCovariance before = track.covariance();
  track.predict(0.0);
  EXPECT_EQ(track.covariance(), before);
}

TEST(PlayerTrack, EqualCovariancesAverageTheMeansAndHalveTheCovariance) {
  PlayerTrack track;
  TrackCovariance p = TrackCovariance::Zero();
  p.diagonal() << 0.04, 0.09, 0.01, 0.25, 1.0;
  p(0, 1) = p(1, 0) = 0.01;
  track.initiate(state(1.0, 2.0, 0.2, 0.5, 0.1), p);
  track.fuse(state(2.0, 1.0, 0.4, 1.5, -0.3), p);  // eqs. (5)–(6)
  // Rounding of two 5×5 LDLT solves on entries ≤ 25: 1e-12.
  EXPECT_LT((track.state() - state(1.5, 1.5, 0.3, 1.0, -0.1)).norm(), 1e-12);
  EXPECT_LT((track.covariance() - 0.5 * p).norm(), 1e-12);
}

TEST(PlayerTrack, FusionWrapsTheHeadingDifference) {
  // 3.1 and −3.1 rad are 0.083 rad apart across ±π: the average is π, not 0.
  PlayerTrack track;
  const TrackCovariance p = TrackCovariance::Identity() * 0.01;
  track.initiate(state(0, 0, 3.1, 1, 0), p);
  track.fuse(state(0, 0, -3.1, 1, 0), p);
  EXPECT_NEAR(std::abs(track.state()(2)), kPi, 1e-12);
}

TEST(PlayerTrack, PositionOnlyObservationBarelyMovesAKnownHeading) {
  // Σ_s of θ, v, ω is uninformative (σ_θ = π/√3, σ_v = σ_ω = 10): the track keeps its heading
  // and speed to within their weight ratio, 0.0175²/1.81² ≈ 1e-4 of the difference.
  PlayerTrack track;
  const PlayerObservationConfig c;
  track.initiate(PlayerObservation::own_pose(state(0, 0, 1.0, 0.8, 0.2), c));
  track.fuse(PlayerObservation::seen_position({0.05, 0.0}, c));
  EXPECT_NEAR(track.state()(2), 1.0, 1e-3);
  EXPECT_NEAR(track.state()(3), 0.8, 1e-3);
  // Position: weights 1/0.02² and 1/0.1²: 0.05 · 0.0004/(0.0004 + 0.01) = 1.92 mm.
  EXPECT_NEAR(track.state()(0), 0.05 * 0.0004 / 0.0104, 1e-9);
}

}  // namespace
}  // namespace csf::perception
