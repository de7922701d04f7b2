// The (x, y, θ) Kalman filter of self-localization: odometry prediction with Jacobians, gated
// update with a scan-matched pose. See pose_filter.hpp.
#include "csf/perception/pose_filter.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include <csf/error.hpp>

#include "checks.hpp"

namespace csf::perception {
namespace {

const detail::Checks checks("pose_filter");

void require_covariance(const Eigen::Matrix3d& c, const char* what) {
  const bool symmetric = c.allFinite() && (c - c.transpose()).cwiseAbs().maxCoeff() <=
                                              1e-9 * std::max(1.0, c.cwiseAbs().maxCoeff());
  if (!symmetric || Eigen::LLT<Eigen::Matrix3d>(c).info() != Eigen::Success) {
    throw Error(ErrorCode::config_invalid,
                std::string("pose_filter: ") + what + " must be symmetric positive definite");
  }
}

}  // namespace

void PoseFilterConfig::validate() const {
  checks.non_negative("translation_sigma", translation_sigma);
  checks.non_negative("lateral_sigma", lateral_sigma);
  checks.non_negative("rotation_sigma", rotation_sigma);
  checks.non_negative("rotation_per_metre", rotation_per_metre);
  checks.non_negative("heading_drift", heading_drift);
  checks.positive("gate", gate);
}

PoseFilter::PoseFilter(const model::Pose2D& pose, const Eigen::Matrix3d& covariance,
                       const PoseFilterConfig& config)
    : config_(config) {
  config_.validate();
  reset(pose, covariance);
}

void PoseFilter::reset(const model::Pose2D& pose, const Eigen::Matrix3d& covariance) {
  require_covariance(covariance, "the covariance");
  pose_ = {pose.x, pose.y, model::normalize_angle(pose.theta)};
  covariance_ = covariance;
}

model::Pose2D PoseFilter::displacement(const model::Pose2D& from, const model::Pose2D& to) {
  const Eigen::Vector2d d = from.to_local(to.position());
  return {d.x(), d.y(), model::normalize_angle(to.theta - from.theta)};
}

Eigen::Matrix3d PoseFilter::state_jacobian(const model::Pose2D& pose, const model::Pose2D& d) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f(0, 2) = -s * d.x - c * d.y;
  f(1, 2) = c * d.x - s * d.y;
  return f;
}

Eigen::Matrix3d PoseFilter::input_jacobian(const model::Pose2D& pose) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  Eigen::Matrix3d g = Eigen::Matrix3d::Identity();
  g(0, 0) = c;
  g(0, 1) = -s;
  g(1, 0) = s;
  g(1, 1) = c;
  return g;
}

Eigen::Matrix3d PoseFilter::odometry_noise(const model::Pose2D& d, double dt) const {
  const Eigen::Vector2d t(d.x, d.y);
  const double s2 = t.squaredNorm();
  Eigen::Matrix3d q = Eigen::Matrix3d::Zero();
  q.topLeftCorner<2, 2>() =
      config_.translation_sigma * config_.translation_sigma * t * t.transpose() +
      config_.lateral_sigma * config_.lateral_sigma * s2 * Eigen::Matrix2d::Identity();
  q(2, 2) = std::pow(config_.rotation_sigma * d.theta, 2) +
            config_.rotation_per_metre * config_.rotation_per_metre * s2 +
            config_.heading_drift * config_.heading_drift * dt;
  return q;
}

void PoseFilter::predict(const model::Pose2D& d, double dt) {
  checks.require(std::isfinite(dt) && dt >= 0.0, "dt", dt, "a non-negative number of seconds");
  const Eigen::Matrix3d f = state_jacobian(pose_, d), g = input_jacobian(pose_);
  covariance_ = f * covariance_ * f.transpose() + g * odometry_noise(d, dt) * g.transpose();
  covariance_ = (covariance_ + covariance_.transpose()) / 2;  // rounding
  pose_ = pose_ * d;
  pose_.theta = model::normalize_angle(pose_.theta);
}

PoseUpdate PoseFilter::update(const model::Pose2D& measured, const Eigen::Matrix3d& covariance) {
  require_covariance(covariance, "the measurement covariance");
  PoseUpdate out;
  out.innovation = {measured.x - pose_.x, measured.y - pose_.y,
                    model::normalize_angle(measured.theta - pose_.theta)};
  const Eigen::Matrix3d s = covariance_ + covariance;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(s);
  out.mahalanobis2 = out.innovation.dot(ldlt.solve(out.innovation));
  if (!(out.mahalanobis2 <= config_.gate)) return out;
  // K = P S⁻¹ = (S⁻¹ P)ᵀ, S and P symmetric.
  const Eigen::Matrix3d k = ldlt.solve(covariance_).transpose();
  const Eigen::Vector3d dx = k * out.innovation;
  pose_ = {pose_.x + dx(0), pose_.y + dx(1), model::normalize_angle(pose_.theta + dx(2))};
  const Eigen::Matrix3d i_k = Eigen::Matrix3d::Identity() - k;
  covariance_ = i_k * covariance_ * i_k.transpose() + k * covariance * k.transpose();
  covariance_ = (covariance_ + covariance_.transpose()) / 2;
  out.accepted = true;
  return out;
}

}  // namespace csf::perception
