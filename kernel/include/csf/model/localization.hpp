#pragma once
// The robot's belief about its own pose, as a localization filter provides it (paper III-A:
// scan matching fused with odometry in a Kalman filter, or Monte-Carlo localization).
#include <Eigen/Core>

#include "csf/model/geometry.hpp"
#include "csf/time.hpp"

namespace csf::model {

struct SelfLocalization {
  TimePoint stamp{};
  Pose2D pose;  // global frame
  // Covariance of (x, y, θ) in m², m·rad, rad².
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  // False until the filter has a pose it trusts (an MCL cloud not yet converged, no scan match
  // since start). Consumers should not act on an unlocalized pose.
  bool localized = false;
  // How many model lines the last scan matched (line localization), or the effective number of
  // particles over their count (MCL): a diagnostic, not a probability.
  double quality = 0.0;
};

}  // namespace csf::model

CSF_REPRESENTATION(csf::model::SelfLocalization, "csf.model.SelfLocalization");
