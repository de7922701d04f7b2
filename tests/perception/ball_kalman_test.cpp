// Eqs. (5)–(6), (9)–(11): the ball track's Kalman filter.
#include "csf/perception/ball_kalman.hpp"

#include <gtest/gtest.h>

#include "perception_test_util.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <numbers>

namespace csf::perception {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kA = 0.4;  // a_b, the default

using testing::state;

TrackCovariance numeric_jacobian(const TrackState& x, double t) {
  return testing::numeric_jacobian([&](const TrackState& s) { return ball_motion(s, t, kA); }, x);
}

TEST(BallMotion, RollsAndDeceleratesAsTheKinematicsSay) {
  // v = 2 m/s, 1 s: d = (v − ½ a t) t = (2 − 0.2)·1 = 1.8 m, v' = 2 − 0.4 = 1.6 m/s. (The literal
  // printed (v − a t')t' would say 1.6 m; see ball_kalman.hpp for why we do not use it.)
  const TrackState moved = ball_motion(state(0, 0, 0, 2, 0), 1.0, kA);
  EXPECT_NEAR(moved(0), 1.8, 1e-14);
  EXPECT_NEAR(moved(1), 0.0, 1e-14);
  EXPECT_NEAR(moved(3), 1.6, 1e-14);
  // Along θ = 60°.
  const TrackState diag = ball_motion(state(1, 1, kPi / 3, 2, 0), 1.0, kA);
  EXPECT_NEAR(diag(0), 1 + 1.8 * 0.5, 1e-14);
  EXPECT_NEAR(diag(1), 1 + 1.8 * std::sqrt(3.0) / 2, 1e-14);
}

TEST(BallMotion, StopsAfterVOverAAndNeverMovesBackwards) {
  // Stops after v/a = 5 s, having rolled v²/(2a) = 5 m; later predictions stay there.
  for (double t : {5.0, 6.0, 100.0}) {
    const TrackState s = ball_motion(state(0, 0, 0, 2, 0), t, kA);
    EXPECT_NEAR(s(0), 5.0, 1e-12) << t;
    EXPECT_EQ(s(3), 0.0) << t;
  }
  double previous = 0.0;
  for (int i = 1; i <= 800; ++i) {
    const double x = ball_motion(state(0, 0, 0, 2, 0), 0.01 * i, kA)(0);
    EXPECT_GE(x, previous) << "t = " << 0.01 * i;
    previous = x;
  }
  // Many small steps compose to one large one (constant deceleration is a semigroup).
  TrackState s = state(0, 0, 0.3, 2, 0);
  for (int i = 0; i < 70; ++i) s = ball_motion(s, 0.1, kA);
  const TrackState once = ball_motion(state(0, 0, 0.3, 2, 0), 7.0, kA);
  EXPECT_LT((s - once).norm(), 1e-12);
}

TEST(BallMotion, JacobianMatchesNumericOneBeforeAndAfterTheStop) {
  // Central differences, h = 10⁻⁶: error ≈ h²·|F'''| + 10⁻¹⁶/h ≈ 10⁻¹⁰; 10⁻⁷ leaves margin.
  for (const auto& [x, t] : {std::pair{state(0.2, -0.5, 0.7, 2.0, 0.3), 1.0},   // rolling
                             std::pair{state(0.2, -0.5, 0.7, 2.0, 0.3), 10.0},  // stopped
                             std::pair{state(1.0, 2.0, -2.5, 0.3, 0.0), 0.1},   // rolling
                             std::pair{state(1.0, 2.0, -2.5, 0.3, 0.0), 2.0}}) {
    const TrackCovariance analytic = ball_motion_jacobian(x, t, kA);
    EXPECT_LT((analytic - numeric_jacobian(x, t)).cwiseAbs().maxCoeff(), 1e-7)
        << "t = " << t << "\n"
        << analytic << "\n\n"
        << numeric_jacobian(x, t);
  }
  // After the stop the final speed no longer depends on v, the distance does (∂d/∂v = v/a).
  const TrackCovariance stopped = ball_motion_jacobian(state(0, 0, 0, 2, 0), 10.0, kA);
  EXPECT_EQ(stopped(3, 3), 0.0);
  EXPECT_NEAR(stopped(0, 3), 5.0, 1e-12);
  const TrackCovariance rolling = ball_motion_jacobian(state(0, 0, 0, 2, 0), 1.0, kA);
  EXPECT_EQ(rolling(3, 3), 1.0);
  EXPECT_NEAR(rolling(0, 3), 1.0, 1e-12);
}

TEST(BallKalman, PredictionAddsProcessNoiseLinearInTime) {
  const TrackCovariance p0 = TrackCovariance::Identity() * 0.01;
  // Exact Jacobian: a ball at rest is on the stopped side of t' = min(t, v/a_b), ∇F_b = I except
  // ∂v'/∂v = 0, so the old speed variance is forgotten and only Σ'_a remains.
  BallKalmanConfig exact;
  exact.linearise_stop_as_rolling = false;
  BallKalman k(exact);
  k.initiate(state(1, 1, 0, 0, 0), p0);
  k.predict(0.5);
  EXPECT_NEAR(k.covariance()(0, 0), 0.01 + exact.sigma_x * exact.sigma_x * 0.5, 1e-15);
  EXPECT_NEAR(k.covariance()(2, 2), 0.01 + exact.sigma_theta * exact.sigma_theta * 0.5, 1e-15);
  EXPECT_NEAR(k.covariance()(3, 3), exact.sigma_speed * exact.sigma_speed * 0.5, 1e-15);
  EXPECT_EQ(k.state(), state(1, 1, 0, 0, 0));
  k.predict(0.0);  // t = 0 is a no-op
  EXPECT_NEAR(k.covariance()(0, 0), 0.01 + exact.sigma_x * exact.sigma_x * 0.5, 1e-15);

  // Default: the stop is linearised as rolling, ∂x'/∂v = t, ∂v'/∂v = 1 (see the config).
  BallKalman d;
  const BallKalmanConfig& c = d.config();
  d.initiate(state(1, 1, 0, 0, 0), p0);
  d.predict(0.5);
  EXPECT_NEAR(d.covariance()(0, 0), 0.01 + 0.01 * 0.25 + c.sigma_x * c.sigma_x * 0.5, 1e-15);
  EXPECT_NEAR(d.covariance()(0, 3), 0.01 * 0.5, 1e-15);
  EXPECT_NEAR(d.covariance()(3, 3), 0.01 + c.sigma_speed * c.sigma_speed * 0.5, 1e-15);
  EXPECT_EQ(d.state(), state(1, 1, 0, 0, 0));  // the mean still follows eq. 10 exactly
}

TEST(BallKalman, ATrackAtRestNoticesAKick) {
  // A ball at rest, seen every 100 ms with σ = 5 cm, is kicked to 1 m/s along +x at t = 1 s.
  BallKalmanConfig exact;
  exact.linearise_stop_as_rolling = false;
  BallKalman k, stuck(exact);
  TrackCovariance r = TrackCovariance::Identity() * 0.0025;
  r.diagonal().tail<3>() << 100, 100, 100;  // no θ, v, ω information, as in a percept
  k.initiate(state(0, 0, 0, 0, 0), r);
  stuck.initiate(state(0, 0, 0, 0, 0), r);
  double x = 0.0;
  for (int i = 1; i <= 20; ++i) {
    k.predict(0.1);
    stuck.predict(0.1);
    const int n = i - 10;                                                // steps since the kick
    if (n > 0) x += (1.0 - kA * 0.1 * (n - 1)) * 0.1 - 0.5 * kA * 0.01;  // eq. 10 per step
    k.fuse(state(x, 0, 0, 0, 0), r);
    stuck.fuse(state(x, 0, 0, 0, 0), r);
  }
  // 1 s after the kick the ball rolls at 0.6 m/s. The filter has it within 0.3 m/s (speed from
  // 10 positions of σ 5 cm, lagging the kick); the exact-Jacobian filter is stuck at v = 0.
  EXPECT_NEAR(k.state()(3), 0.6, 0.3);
  EXPECT_NEAR(k.state()(0), x, 0.1);
  EXPECT_EQ(stuck.state()(3), 0.0);
}

TEST(BallKalman, FusingTwoEqualCovariancesHalvesItAndAveragesTheMeans) {
  BallKalman k;
  TrackCovariance p = TrackCovariance::Identity();
  p.diagonal() << 0.04, 0.01, 0.5, 0.2, 0.1;
  p(0, 1) = p(1, 0) = 0.005;
  k.initiate(state(1.0, 2.0, 0.4, 1.0, 0.1), p);
  k.fuse(state(1.2, 1.8, 0.6, 1.4, -0.1), p);
  // Exact arithmetic would give these; 10⁻¹² covers the LDLT solves of a matrix with
  // condition number ≈ 50.
  EXPECT_LT((k.state() - state(1.1, 1.9, 0.5, 1.2, 0.0)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((k.covariance() - 0.5 * p).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(BallKalman, AnglesAreAveragedOnTheCircle) {
  BallKalman k;
  const TrackCovariance p = TrackCovariance::Identity() * 0.1;
  k.initiate(state(0, 0, 3.0, 1, 0), p);
  k.fuse(state(0, 0, -3.0, 1, 0), p);
  // 3.0 and −3.0 are 0.28 rad apart across ±π: the mean is π, not 0.
  EXPECT_NEAR(std::abs(k.state()(2)), kPi, 1e-12);
}

TEST(BallKalman, AVeryUncertainObservationBarelyMovesTheEstimate) {
  BallKalman k;
  const TrackCovariance p = TrackCovariance::Identity() * 0.01;
  k.initiate(state(0, 0, 0, 1, 0), p);
  k.fuse(state(2, 2, 1, 2, 1), p * 1e6);
  // The weight of the observation is 1/(1 + 10⁶): the shift is 2·10⁻⁶ m.
  EXPECT_LT((k.state() - state(0, 0, 0, 1, 0)).cwiseAbs().maxCoeff(), 3e-6);
  EXPECT_NEAR(k.covariance()(0, 0), 0.01 * (1 - 1e-6), 1e-12);
}

TEST(BallKalman, NegativeSpeedAfterFusionIsFlippedIntoTheHeading) {
  BallKalman k;
  k.initiate(state(0, 0, 0.5, 0.1, 0), TrackCovariance::Identity());
  k.fuse(state(0, 0, 0.5, -2.0, 0), TrackCovariance::Identity());  // mean v = −0.95
  EXPECT_NEAR(k.state()(3), 0.95, 1e-12);
  EXPECT_NEAR(k.state()(2), 0.5 + kPi - 2 * kPi, 1e-12);  // wrapped to (−π, π]
  // The covariance stays symmetric positive definite through the flip.
  EXPECT_EQ(k.covariance(), k.covariance().transpose());
  EXPECT_GT(k.covariance().ldlt().vectorD().minCoeff(), 0.0);
}

}  // namespace
}  // namespace csf::perception
