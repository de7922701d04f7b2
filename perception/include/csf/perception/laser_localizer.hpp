#pragma once
// Self-localization by line matching, one cycle at a time (paper III-A): "a robot first localizes
// itself by extracting line segments from a scan taken by the range finder and matching them with
// a hand-crafted a priori line model of the RoboCup environment ... The scan-matched position is
// fused in a Kalman filter with the estimate from odometry."
//
// LaserLocalizer::update(odometry, scan), per cycle:
//  1. predict the filter by the odometry displacement since the previous call (none on the
//     first call: that odometry pose is the reference);
//  2. take the scan's lines from the line source (by default LineExtractor on the scan: the walled
//     field; on the pole field the integrator plugs in a source giving the pole "virtual lines");
//  3. match them with the model from the predicted pose (LineMatcher);
//  4. if the match is usable (matched or degenerate), update the filter with it (gated).
//     A filter that rejected reinit_after consecutive fully constrained matches has lost track
//     (it is sure of a pose the scans keep contradicting, e.g. after the robot was carried):
//     it is reset to the match;
//  5. report model::SelfLocalization: the filter's pose and covariance, stamped with the scan's
//     time; `localized` once a match has been accepted since the start and while the position σ
//     (square root of the larger eigenvalue of the position covariance) is below lost_sigma;
//     `quality` the number of model lines the scan matched.
// Start: a known pose (the kick-off placement) with start_position_sigma and start_heading_sigma.
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "csf/model/localization.hpp"
#include "csf/model/sensors.hpp"
#include "csf/perception/line_extraction.hpp"
#include "csf/perception/line_matching.hpp"
#include "csf/perception/pose_filter.hpp"
#include "csf/perception/scan_lines.hpp"

namespace csf::perception {

/// Where the lines of a scan come from: robot frame, with their points if there are any
/// (from_scan_lines() wraps lines without points, such as the pole field's virtual lines).
using LineSource = std::function<std::vector<ExtractedLine>(const model::LaserScan&)>;

struct LaserLocalizerConfig {
  LineExtractionConfig extraction;  // for the default (wall) line source
  LineMatchingConfig matching;
  PoseFilterConfig filter;
  // Uncertainty of the kick-off placement (assumed: robots put down by hand within 5 cm and 2°).
  double start_position_sigma = 0.05;  // m
  double start_heading_sigma = 0.035;  // rad
  // Consecutive rejected full matches after which the filter is reset to the match (assumed 20:
  // two seconds of scans that disagree with the estimate).
  int reinit_after = 20;
  // Beyond this position σ the pose is reported as not localized (assumed 0.5 m).
  double lost_sigma = 0.5;  // m

  /// Keys are "laser_localizer.<key>" (and the nested configs' own prefixes).
  void validate() const;
};

class LaserLocalizer {
 public:
  /// `model`: the a-priori lines, global frame. `source`: empty for the default, line extraction
  /// from the scan with config.extraction. Throws csf::Error(config_invalid) for a bad config.
  LaserLocalizer(std::vector<ModelLine> model, const model::Pose2D& start,
                 const LaserLocalizerConfig& config = {}, LineSource source = {});

  /// One cycle: odometry and the scan taken at the same moment.
  model::SelfLocalization update(const model::Odometry& odometry, const model::LaserScan& scan);

  /// Restarts from a known pose (a new kick-off placement) with the start uncertainty.
  void reset(const model::Pose2D& start);

  /// The default line source: LineExtractor with `config`.
  static LineSource wall_lines(const LineExtractionConfig& config = {});

  const PoseFilter& filter() const { return filter_; }
  const MatchResult& last_match() const { return last_match_; }
  const PoseUpdate& last_update() const { return last_update_; }
  const std::vector<ExtractedLine>& last_lines() const { return last_lines_; }
  int rejected_in_a_row() const { return rejected_; }
  const LaserLocalizerConfig& config() const { return config_; }

 private:
  Eigen::Matrix3d start_covariance() const;

  LaserLocalizerConfig config_;
  LineMatcher matcher_;
  LineSource source_;
  PoseFilter filter_;
  std::optional<model::Odometry> previous_;
  MatchResult last_match_;
  PoseUpdate last_update_;
  std::vector<ExtractedLine> last_lines_;
  int rejected_ = 0;
  bool ever_matched_ = false;
};

}  // namespace csf::perception
