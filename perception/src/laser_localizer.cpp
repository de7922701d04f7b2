// Self-localization per cycle: odometry prediction, lines from the scan, matching, gated Kalman
// update. See laser_localizer.hpp.
#include "csf/perception/laser_localizer.hpp"

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <utility>

#include "checks.hpp"

namespace csf::perception {
namespace {

const detail::Checks checks("laser_localizer");

Eigen::Matrix3d diagonal(double position_sigma, double heading_sigma) {
  return Eigen::Vector3d(position_sigma * position_sigma, position_sigma * position_sigma,
                         heading_sigma * heading_sigma)
      .asDiagonal();
}

}  // namespace

void LaserLocalizerConfig::validate() const {
  extraction.validate();
  matching.validate();
  filter.validate();
  checks.positive("start_position_sigma", start_position_sigma);
  checks.positive("start_heading_sigma", start_heading_sigma);
  checks.require(reinit_after >= 1, "reinit_after", reinit_after, "at least 1");
  checks.positive("lost_sigma", lost_sigma);
}

LineSource LaserLocalizer::wall_lines(const LineExtractionConfig& config) {
  return [extractor = LineExtractor(config)](const model::LaserScan& scan) {
    return extractor.extract(scan);
  };
}

LaserLocalizer::LaserLocalizer(std::vector<ModelLine> model, const model::Pose2D& start,
                               const LaserLocalizerConfig& config, LineSource source)
    : config_((config.validate(), config)),
      matcher_(std::move(model), config_.matching),
      source_(source ? std::move(source) : wall_lines(config_.extraction)),
      filter_(start, start_covariance(), config_.filter) {}

Eigen::Matrix3d LaserLocalizer::start_covariance() const {
  return diagonal(config_.start_position_sigma, config_.start_heading_sigma);
}

void LaserLocalizer::reset(const model::Pose2D& start) {
  filter_.reset(start, start_covariance());
  previous_.reset();
  last_match_ = {};
  last_update_ = {};
  last_lines_.clear();
  rejected_ = 0;
  ever_matched_ = false;
}

model::SelfLocalization LaserLocalizer::update(const model::Odometry& odometry,
                                               const model::LaserScan& scan) {
  if (previous_) {
    const double dt =
        std::max(0.0, std::chrono::duration<double>(odometry.stamp - previous_->stamp).count());
    filter_.predict(PoseFilter::displacement(previous_->pose, odometry.pose), dt);
  }
  previous_ = odometry;

  last_lines_ = source_(scan);
  last_match_ = matcher_.match(last_lines_, filter_.pose());
  last_update_ = {};
  if (last_match_.usable()) {
    last_update_ = filter_.update(last_match_.pose, last_match_.covariance);
    if (last_update_.accepted) {
      rejected_ = 0;
      ever_matched_ = true;
    } else if (last_match_.status == MatchStatus::matched && ++rejected_ >= config_.reinit_after) {
      filter_.reset(last_match_.pose, last_match_.covariance);
      rejected_ = 0;
    }
  }

  model::SelfLocalization out;
  out.stamp = scan.stamp;
  out.pose = filter_.pose();
  out.covariance = filter_.covariance();
  const double position_variance =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(out.covariance.topLeftCorner<2, 2>())
          .eigenvalues()
          .maxCoeff();
  out.localized = ever_matched_ && std::sqrt(position_variance) < config_.lost_sigma;
  out.quality = last_match_.usable() ? static_cast<double>(last_match_.pairs.size()) : 0.0;
  return out;
}

}  // namespace csf::perception
