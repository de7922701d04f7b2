// Eqs. (7)–(8): the ball observation's covariance, hand-computed and against numeric Jacobians.
#include "csf/perception/ball_observation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "perception_test_util.hpp"

namespace csf::perception {
namespace {

using csf::model::Pose2D;
constexpr double kPi = std::numbers::pi;

TEST(BallObservation, AheadOfRobotAtOriginIsDiagonalRangeAndBearing) {
  const BallObservationConfig c;
  const auto o = BallObservation::from_percept(Pose2D{0, 0, 0}, 2.0, 0.0, c);
  // Hand computation: ∇P at r = 2, α = 0 maps (dr, dφ) to (dr, 2 dφ), so
  // Σ'_b = diag(r σ_rb², r² σ_φb²). Tolerances: a few ulps of the products.
  EXPECT_NEAR(o.mean(0), 2.0, 1e-15);
  EXPECT_NEAR(o.mean(1), 0.0, 1e-15);
  EXPECT_NEAR(o.covariance(0, 0), 2.0 * c.sigma_range * c.sigma_range, 1e-15);
  EXPECT_NEAR(o.covariance(1, 1), 4.0 * c.sigma_bearing * c.sigma_bearing, 1e-15);
  EXPECT_NEAR(o.covariance(0, 1), 0.0, 1e-15);
  EXPECT_NEAR(o.covariance(2, 2), c.sigma_theta * c.sigma_theta, 1e-12);
  EXPECT_NEAR(o.covariance(3, 3), c.sigma_speed * c.sigma_speed, 1e-12);
  EXPECT_NEAR(o.covariance(4, 4), c.sigma_turn_rate * c.sigma_turn_rate, 1e-12);
  // θ, v, ω carry no information and default to 0 (see the header), uncorrelated with x, y.
  EXPECT_EQ(o.mean(2), 0.0);
  EXPECT_EQ(o.mean(3), 0.0);
  EXPECT_EQ(o.mean(4), 0.0);
  EXPECT_EQ(o.covariance(0, 2), 0.0);
  EXPECT_EQ(o.covariance(1, 3), 0.0);
}

TEST(BallObservation, AtNinetyDegreesTheEllipseIsRotated) {
  const BallObservationConfig c;
  const auto o = BallObservation::from_percept(Pose2D{0, 0, 0}, 2.0, kPi / 2, c);
  EXPECT_NEAR(o.mean(0), 0.0, 1e-15);
  EXPECT_NEAR(o.mean(1), 2.0, 1e-15);
  // The range error now lies along y, the bearing error along x.
  EXPECT_NEAR(o.covariance(0, 0), 4.0 * c.sigma_bearing * c.sigma_bearing, 1e-15);
  EXPECT_NEAR(o.covariance(1, 1), 2.0 * c.sigma_range * c.sigma_range, 1e-15);
  EXPECT_NEAR(o.covariance(0, 1), 0.0, 1e-15);
  // Robot heading and bearing add: a robot facing +y seeing the ball straight ahead is the same.
  const auto same = BallObservation::from_percept(Pose2D{0, 0, kPi / 2}, 2.0, 0.0, c);
  EXPECT_TRUE(same.covariance.isApprox(o.covariance, 1e-12));
  // At 30° it is R diag(r σ_rb², r² σ_φb²) Rᵀ.
  const auto d = BallObservation::from_percept(Pose2D{1, -1, 0.2}, 3.0, kPi / 6 - 0.2, c);
  const double a = kPi / 6;
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  const Eigen::Matrix2d expected =
      r *
      Eigen::Vector2d(3.0 * c.sigma_range * c.sigma_range, 9.0 * c.sigma_bearing * c.sigma_bearing)
          .asDiagonal() *
      r.transpose();
  EXPECT_TRUE(d.position_covariance().isApprox(expected, 1e-12));
}

TEST(BallObservation, CovarianceIsSymmetricPositiveSemidefinite) {
  testing::Noise noise(7);
  for (int i = 0; i < 200; ++i) {
    const Pose2D robot{8 * noise.uniform() - 4, 4 * noise.uniform() - 2,
                       2 * kPi * noise.uniform() - kPi};
    const auto o =
        BallObservation::from_percept(robot, 5 * noise.uniform(), 2 * kPi * noise.uniform());
    EXPECT_EQ(o.covariance, o.covariance.transpose());
    const Eigen::SelfAdjointEigenSolver<TrackCovariance> eig(o.covariance);
    // Eigenvalues ≥ 0 up to rounding relative to the largest (σ_vb² = 100).
    EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-12 * eig.eigenvalues().maxCoeff());
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);  // even positive definite (min_range)
  }
}

TEST(BallObservation, JacobianMatchesNumericDifferences) {
  const Pose2D robot{0.5, -1.2, 2.4};
  TrackState p;
  p << 2.7, -0.6, 0.3, 1.1, -0.2;
  const TrackCovariance j = percept_jacobian(robot, p(0), p(1));
  TrackCovariance numeric;
  const double h = 1e-6;
  for (int k = 0; k < 5; ++k) {
    TrackState lo = p, hi = p;
    lo(k) -= h;
    hi(k) += h;
    numeric.col(k) = (percept_to_global(robot, hi) - percept_to_global(robot, lo)) / (2 * h);
  }
  // Central differences: error O(h²·|P'''|) ≈ 10⁻¹² plus rounding 10⁻¹⁶/h ≈ 10⁻¹⁰.
  EXPECT_LT((j - numeric).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(BallObservation, FromGlobalRecomputesRangeAndBearing) {
  const Pose2D robot{1.0, 1.0, kPi / 2};
  const auto o = BallObservation::from_global(robot, Eigen::Vector2d(3.0, 1.0));
  EXPECT_NEAR(o.range, 2.0, 1e-12);
  EXPECT_NEAR(o.bearing, -kPi / 2, 1e-12);
  EXPECT_EQ(o.position(), Eigen::Vector2d(3.0, 1.0));
  const auto p = BallObservation::from_percept(robot, 2.0, -kPi / 2);
  EXPECT_TRUE(o.covariance.isApprox(p.covariance, 1e-12));
}

TEST(BallObservation, BallAtTheCameraStillHasAnInvertibleCovariance) {
  const auto o = BallObservation::from_global(Pose2D{0, 0, 0}, Eigen::Vector2d(0, 0));
  EXPECT_GT(o.position_covariance().determinant(), 0.0);
}

}  // namespace
}  // namespace csf::perception
