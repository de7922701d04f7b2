// The Kalman filter of self-localization by line matching (paper III-A: the scan-matched pose
// fused with odometry): prediction and update against hand-computed numbers, the Jacobians
// against numerical differences, the noise model, angle wrapping and the innovation gate.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>
#include <numbers>

#include <csf/error.hpp>
#include <csf/perception/pose_filter.hpp>

namespace {

using csf::model::Pose2D;
using csf::perception::PoseFilter;
using csf::perception::PoseFilterConfig;
using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

PoseFilterConfig plain_noise() {
  PoseFilterConfig c;  // only the scale errors: translation 2%, rotation 5%
  c.lateral_sigma = 0.0;
  c.rotation_per_metre = 0.0;
  c.heading_drift = 0.0;
  return c;
}

// At (1, 2, 90°) with P = diag(0.01, 0.02, 0.001), driving 0.5 m forward and turning 0.1 rad:
// x' = (1, 2.5, 90° + 0.1); F has ∂x/∂θ = −0.5, so P'xx = 0.01 + 0.25·0.001 = 0.01025 and
// P'xθ = −0.0005; the 2% translation noise (0.01 m)² lies along the heading, global y:
// P'yy = 0.02 + 0.0001; P'θθ = 0.001 + (0.05·0.1)² = 0.001025.
TEST(PoseFilter, PredictionMatchesHandComputedNumbers) {
  PoseFilter f({1.0, 2.0, kPi / 2}, Eigen::Vector3d(0.01, 0.02, 0.001).asDiagonal(), plain_noise());
  f.predict({0.5, 0.0, 0.1}, 0.1);
  EXPECT_NEAR(f.pose().x, 1.0, 1e-12);
  EXPECT_NEAR(f.pose().y, 2.5, 1e-12);
  EXPECT_NEAR(f.pose().theta, kPi / 2 + 0.1, 1e-12);
  Eigen::Matrix3d expected;
  expected << 0.01025, 0.0, -0.0005, 0.0, 0.0201, 0.0, -0.0005, 0.0, 0.001025;
  EXPECT_LT((f.covariance() - expected).cwiseAbs().maxCoeff(), 1e-12) << f.covariance();
}

TEST(PoseFilter, JacobiansAgreeWithNumericalDifferences) {
  const Pose2D x{0.3, -1.2, 2.5}, d{0.12, -0.03, 0.2};
  const auto motion = [&](const Eigen::Vector3d& s, const Eigen::Vector3d& u) {
    const Pose2D p = Pose2D{s(0), s(1), s(2)} * Pose2D{u(0), u(1), u(2)};
    return Eigen::Vector3d(p.x, p.y, p.theta);
  };
  const Eigen::Vector3d s(x.x, x.y, x.theta), u(d.x, d.y, d.theta);
  Eigen::Matrix3d f, g;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d h = 1e-6 * Eigen::Vector3d::Unit(k);
    f.col(k) = (motion(s + h, u) - motion(s - h, u)) / 2e-6;
    g.col(k) = (motion(s, u + h) - motion(s, u - h)) / 2e-6;
  }
  EXPECT_LT((PoseFilter::state_jacobian(x, d) - f).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT((PoseFilter::input_jacobian(x) - g).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(PoseFilter, NoiseGrowsWithDistanceTurnAndTime) {
  PoseFilterConfig c;
  const PoseFilter f({}, Eigen::Matrix3d::Identity(), c);
  const Eigen::Matrix3d still = f.odometry_noise({0, 0, 0}, 0.0);
  EXPECT_EQ(still, Eigen::Matrix3d::Zero());
  const Eigen::Matrix3d q = f.odometry_noise({1.0, 0.0, 0.5}, 4.0);
  EXPECT_NEAR(q(0, 0), 0.02 * 0.02 + 0.01 * 0.01, 1e-15);  // along + sideways slip
  EXPECT_NEAR(q(1, 1), 0.01 * 0.01, 1e-15);
  EXPECT_NEAR(q(2, 2), std::pow(0.05 * 0.5, 2) + 0.01 * 0.01 + 0.001 * 0.001 * 4.0, 1e-15);
  // The displacement between odometry poses is in the earlier pose's frame.
  const Pose2D d = PoseFilter::displacement({1.0, 1.0, kPi / 2}, {1.0, 1.5, kPi / 2 + 0.2});
  EXPECT_NEAR(d.x, 0.5, 1e-12);
  EXPECT_NEAR(d.y, 0.0, 1e-12);
  EXPECT_NEAR(d.theta, 0.2, 1e-12);
  const Pose2D wrap = PoseFilter::displacement({0, 0, 3.1}, {0, 0, -3.1});
  EXPECT_NEAR(wrap.theta, 2 * kPi - 6.2, 1e-12);
}

// P = 0.01·I, R = diag(0.01, 0.03, 0.01): S = diag(0.02, 0.04, 0.02), K = diag(½, ¼, ½); the
// innovation (0.1, 0.2, 0.05) moves the state to (0.05, 0.05, 0.025), P to diag(0.005, 0.0075,
// 0.005), and d² = 0.01/0.02 + 0.04/0.04 + 0.0025/0.02 = 1.625.
TEST(PoseFilter, UpdateMatchesHandComputedNumbers) {
  PoseFilter f({}, 0.01 * Eigen::Matrix3d::Identity());
  const auto u = f.update({0.1, 0.2, 0.05}, Eigen::Vector3d(0.01, 0.03, 0.01).asDiagonal());
  EXPECT_TRUE(u.accepted);
  EXPECT_NEAR(u.mahalanobis2, 1.625, 1e-12);
  EXPECT_NEAR(f.pose().x, 0.05, 1e-12);
  EXPECT_NEAR(f.pose().y, 0.05, 1e-12);
  EXPECT_NEAR(f.pose().theta, 0.025, 1e-12);
  Eigen::Matrix3d expected = Eigen::Vector3d(0.005, 0.0075, 0.005).asDiagonal();
  EXPECT_LT((f.covariance() - expected).cwiseAbs().maxCoeff(), 1e-12);
}

// Across ±π: 3.1 and −3.1 are 0.083 rad apart, not 6.2; the fused heading lies between them.
TEST(PoseFilter, UpdateWrapsTheAngle) {
  PoseFilter f({0, 0, 3.1}, 0.01 * Eigen::Matrix3d::Identity());
  const auto u = f.update({0, 0, -3.1}, 0.01 * Eigen::Matrix3d::Identity());
  EXPECT_TRUE(u.accepted);
  EXPECT_NEAR(u.innovation(2), 2 * kPi - 6.2, 1e-12);
  EXPECT_NEAR(std::abs(f.pose().theta), kPi, 1e-9);  // halfway: ±π
  EXPECT_LE(f.pose().theta, kPi);
  EXPECT_GT(f.pose().theta, -kPi);
}

// The gate: a match 0.5 m off a filter sure to 1 cm is rejected and changes nothing; the same
// match with an honest covariance is accepted.
TEST(PoseFilter, TheInnovationGateRejectsAnImplausibleMatch) {
  const Eigen::Matrix3d sure = Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal();
  PoseFilter f({1.0, 1.0, 0.0}, sure);
  const auto bad = f.update({1.5, 1.0, 0.0}, sure);
  EXPECT_FALSE(bad.accepted);
  EXPECT_GT(bad.mahalanobis2, 16.27);
  EXPECT_NEAR(bad.mahalanobis2, 0.25 / 2e-4, 1e-6);
  EXPECT_EQ(f.pose().x, 1.0);
  EXPECT_EQ(f.covariance(), sure);
  const auto ok = f.update({1.03, 1.0, 0.0}, sure);
  EXPECT_TRUE(ok.accepted);
  EXPECT_NEAR(f.pose().x, 1.015, 1e-12);
}

TEST(PoseFilter, BadConfigurationsAndCovariancesAreNamed) {
  PoseFilterConfig c;
  c.gate = 0;
  EXPECT_THAT([&] { PoseFilter f({}, Eigen::Matrix3d::Identity(), c); },
              ::testing::ThrowsMessage<csf::Error>(HasSubstr("pose_filter.gate = 0")));
  c = {};
  c.translation_sigma = -0.1;
  EXPECT_THAT([&] { PoseFilter f({}, Eigen::Matrix3d::Identity(), c); },
              ::testing::ThrowsMessage<csf::Error>(HasSubstr("pose_filter.translation_sigma")));
  EXPECT_THAT([&] { PoseFilter f({}, -Eigen::Matrix3d::Identity()); },
              ::testing::ThrowsMessage<csf::Error>(HasSubstr("positive definite")));
  PoseFilter f({}, Eigen::Matrix3d::Identity());
  EXPECT_THROW(f.predict({0, 0, 0}, -1.0), csf::Error);
}

}  // namespace
