#pragma once
// Scan matching against the a-priori line model (paper III-A: line segments from the scan are
// matched "with a hand-crafted a priori line model of the RoboCup environment"; the paper's
// method is Gutmann et al.'s line matching, ref. [17] and Gutmann's Cox-style comparison of scan
// matchers). Here, from a predicted pose:
//  1. association: each scan line (robot frame) is put into the global frame under the current
//     pose and paired with the model line whose direction differs by at most gate_angle and whose
//     infinite line lies within gate_distance of the scan line's middle, provided the two overlap
//     along the model line (the model segment extended by overlap_margin at both ends); of several
//     candidates the one with the least gate-normalised angle + distance wins;
//  2. correction: Gauss-Newton on the pose (x, y, θ) minimising the squared point-to-line
//     distances of the associated lines' scan points to their (infinite) model lines; lines given
//     without points (pole lines) contribute their two end points, each weighted by half the
//     line's support;
//  3. steps 1–2 are repeated from the corrected pose until the step is below convergence (m, rad)
//     or after `iterations` rounds;
//  4. covariance: σ²·H⁻¹ with H the Gauss-Newton normal matrix JᵀJ at the solution and σ² the
//     residual variance (Σr²/(n − unknowns)), but at least min_sigma² so that a lucky fit of few
//     points is not over-trusted.
// Degenerate geometry: if all associated model lines are parallel (within parallel_angle of the
// first), the position along them is unobservable. The correction is then solved only across the
// lines and in θ, the position along the lines stays as predicted, the covariance gets
// unobservable_variance along the lines, and the result is status `degenerate` naming that
// direction. No association at all is `no_lines`; an rms residual above max_rms is `poor_fit`
// (the lines did not really fit: a wrong association); neither is an exception.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "csf/model/geometry.hpp"
#include "csf/perception/line_extraction.hpp"
#include "csf/perception/scan_lines.hpp"

namespace csf::perception {

struct LineMatchingConfig {
  // Association gates around the current pose (assumed: 15° and 0.3 m are several times what
  // odometry drifts in a 100 ms cycle — 2% of 0.1 m, 5% of a 0.3 rad turn — and less than the
  // 0.42 m by which a robot's face stands off a wall it touches).
  double gate_angle = 0.26;     // rad (15°)
  double gate_distance = 0.3;   // m
  double overlap_margin = 0.3;  // m
  // Gauss-Newton rounds (association + solve) and the step that ends them (assumed).
  int iterations = 6;
  double convergence = 1e-5;  // m and rad
  // Model lines closer than this in direction count as one direction (assumed 20°).
  double parallel_angle = 0.35;  // rad
  // Floor of the per-point σ (the LMS200's 1 cm accuracy, paper II-A).
  double min_sigma = 0.01;  // m
  // Variance reported along an unobservable direction (assumed: σ = 100 m, "unknown").
  double unobservable_variance = 1e4;  // m²
  // A fit worse than this is a wrong association (assumed 5 cm: 5σ of the laser).
  double max_rms = 0.05;  // m

  /// Keys are "line_matching.<key>".
  void validate() const;
};

enum class MatchStatus {
  matched,     // fully constrained: pose and covariance
  degenerate,  // only parallel lines: pose across them and θ; along them unobservable
  no_lines,    // no scan line was associated with a model line: pose is the prediction
  poor_fit,    // associated, but the residuals are too large to trust
};

const char* to_string(MatchStatus status);

/// A scan line (index into the matched lines) paired with a model line (index into the model).
struct LinePair {
  int scan = 0;
  int model = 0;
};

struct MatchResult {
  MatchStatus status = MatchStatus::no_lines;
  model::Pose2D pose;  // global; the predicted pose when nothing was associated
  // (x, y, θ) in m², m·rad, rad²; degenerate: unobservable_variance along the lines.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  // Degenerate only: global unit vector along which the position is unobservable; else zero.
  Eigen::Vector2d unobservable_direction = Eigen::Vector2d::Zero();
  std::vector<LinePair> pairs;  // at the final pose
  int points = 0;               // residuals in the fit
  double rms = 0.0;             // m, of the point-to-line residuals
  int iterations = 0;

  /// Whether a filter may use this result (matched or degenerate).
  bool usable() const {
    return status == MatchStatus::matched || status == MatchStatus::degenerate;
  }
  /// One line for logs, e.g. "degenerate: 2 lines, all parallel to (1.00, 0.00); the position
  /// along them is unobservable".
  std::string describe() const;
};

class LineMatcher {
 public:
  /// Throws csf::Error(config_invalid) for a bad config or a model line of zero length.
  explicit LineMatcher(std::vector<ModelLine> model, const LineMatchingConfig& config = {});

  /// The pose at which the scan lines (robot frame) best fit the model, from `predicted`.
  MatchResult match(const std::vector<ExtractedLine>& lines, const model::Pose2D& predicted) const;

  /// The model line each scan line is associated with under `pose` (−1: none).
  std::vector<int> associate(const std::vector<ExtractedLine>& lines,
                             const model::Pose2D& pose) const;

  const std::vector<ModelLine>& model() const { return model_; }
  const LineMatchingConfig& config() const { return config_; }

 private:
  struct Normal {  // n · p = c, unit n; u along the line from a, length len
    Eigen::Vector2d n, u;
    double c, len;
  };
  std::vector<ModelLine> model_;
  std::vector<Normal> normals_;
  LineMatchingConfig config_;
};

}  // namespace csf::perception
