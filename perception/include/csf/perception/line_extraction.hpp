#pragma once
// Line segments from a laser scan, for self-localization on the walled field (paper III-A: "a
// robot first localizes itself by extracting line segments from a scan taken by the range finder
// ... Only lines of a certain minimum extent are taken into account to discard other players
// present in the sensor's field of view").
//
// LineExtractor::extract, per scan:
//  1. every echo (0 < range <= max_range; 0 is no echo) becomes a point in the robot frame,
//     through the laser's mount pose (LaserScan::mount: the goalkeeper's laser looks to the side);
//  2. the points are cut into runs in beam order wherever two consecutive points are more than
//     max_gap apart (a range jump: a robot in front of a wall, the wall's end);
//  3. each run is split recursively at the point farthest from the chord of its first and last
//     point while that point is more than split_distance off (iterative end-point fit, the "split"
//     of split-and-merge), stopping at pieces of fewer than 2 points;
//  4. each piece gets a total-least-squares line (through the centroid, along the principal axis
//     of the points' scatter: it minimises the perpendicular distances, which is what the laser's
//     range error perturbs); any two pieces of at least 3 points — neighbours or not, as a wall
//     seen on both sides of a robot's shadow — are merged while the merged fit keeps every point
//     within split_distance and its direction within merge_angle of both pieces' (pieces of 1–2
//     points are dropped: their direction is undefined and they could bridge unrelated lines);
//  5. a line is kept if it has at least min_points points and its longest contiguous piece (first
//     to last point of a piece from step 3) is at least min_length: robot bodies (0.45 × 0.42 m)
//     are shorter, walls beside the goal are 1.5 m, the goal's back wall 2 m. The longest piece,
//     not the merged extent, so that collinear faces of two robots do not add up to a wall.
// The kept lines come in beam order with their points, which line matching uses.
#include <Eigen/Core>
#include <vector>

#include "csf/model/sensors.hpp"
#include "csf/perception/scan_lines.hpp"

namespace csf::perception {

struct LineExtractionConfig {
  // Consecutive points farther apart than this start a new run (assumed 0.3 m: a wall at 8 m seen
  // head-on has 7 cm between beams, at 4 m and 15° incidence 13 cm; a robot 0.3 m or more in front
  // of a wall breaks the run).
  double max_gap = 0.3;  // m
  // A point farther than this from the line of its piece splits it (assumed 5 cm: 5σ of the
  // laser's 1 cm range noise, so noise alone practically never splits a wall).
  double split_distance = 0.05;  // m
  // Neighbouring pieces whose directions differ by more than this are not merged (assumed 5°).
  double merge_angle = 0.0873;  // rad
  // Lines shorter than this are not used: the paper's "certain minimum extent" (no figure given;
  // assumed 0.6 m: longer than a 0.45 m robot's longest face, shorter than the 1.5 m end walls).
  double min_length = 0.6;  // m
  // Lines with fewer points are not used (assumed 10: a fit of fewer points is too noisy in
  // direction; a 0.6 m wall at 4 m head-on has 17 beams).
  int min_points = 10;

  /// Keys are "line_extraction.<key>".
  void validate() const;
};

/// One line of a scan with the points it was fitted to (robot frame).
struct ExtractedLine {
  ScanLine line;  // a, b: the first and last point (beam order) projected onto the fit
  std::vector<Eigen::Vector2d> points;  // empty for lines given without points (e.g. poles)
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();  // unit, of the fitted line
  double offset = 0.0;                                // normal · p = offset on the line
  double rms = 0.0;                                   // m, of the perpendicular residuals
};

/// The echoes of a scan as points in the robot frame, through the mount, in beam order.
std::vector<Eigen::Vector2d> scan_points(const model::LaserScan& scan);

/// A total-least-squares line through points (at least 2). The segment runs from the first point's
/// projection to the last one's.
ExtractedLine fit_line(std::vector<Eigen::Vector2d> points);

/// Lines given without their points (e.g. candidate lines from the poles): the normal form from
/// the end points, rms 0, no points.
std::vector<ExtractedLine> from_scan_lines(const std::vector<ScanLine>& lines);

class LineExtractor {
 public:
  /// Throws csf::Error(config_invalid) for a bad config.
  explicit LineExtractor(const LineExtractionConfig& config = {});

  /// The lines of one scan (robot frame), in beam order; empty if there are none.
  std::vector<ExtractedLine> extract(const model::LaserScan& scan) const;
  /// The same from points already in the robot frame, in beam order.
  std::vector<ExtractedLine> extract(const std::vector<Eigen::Vector2d>& points) const;

  const LineExtractionConfig& config() const { return config_; }

 private:
  LineExtractionConfig config_;
};

}  // namespace csf::perception
