#pragma once
// Line segments from a laser scan of the 2002 field, where the walls were replaced by poles
// (paper III-A): "a scan is clustered and a 'virtual line' is recorded if the distance between
// two clusters matches the known pole distance. Virtual lines lying on the same indefinite line
// are then merged to 'candidate lines' for being matched with the field outline. However, only
// those candidate lines are matched which have a certain minimum length and consist of a
// sufficient number of virtual lines. Additionally, a candidate line is filtered away if it is
// partially or completely covered by a candidate line closer to the scan's center (see Figure 6)."
//
// The extractor needs no pose: everything is in the robot frame, through LaserScan::mount. The
// candidate lines lie on the lines through the POLE CENTRES (in the simulator's field, a
// rectangle pole_offset outside the white lines), which is what a line matcher must compare them
// with.
//
// PoleLineExtractor::extract, per scan:
//  1. Points. Every echo (0 < range <= max_range; 0 is no echo) becomes a point in the robot
//     frame, at bearing mount.theta + angle_min + i·angle_increment from the laser's position.
//  2. Clusters. Points are grouped in beam order; a cluster ends where consecutive echoes are
//     more than cluster_gap apart or a beam has no echo.
//  3. Poles. A cluster is taken for a pole if its width (largest distance between two of its
//     points) is at most max_cluster_width — a robot's face is wider — and its silhouette is not
//     cut: if the beam just before its first or just after its last point has an echo nearer
//     than the cluster's nearest point, something in front hides part of the pole, the visible
//     part is off-centre and the estimate would be biased sideways by up to a radius, so the
//     cluster is not used; so is one on the first or last beam (the field of view may cut it).
//     A single point is a pole (far poles give one).
//     A pole's POSITION is the estimate of its centre, so that candidate lines lie on the line
//     through the pole centres. For a centre at bearing β (from the laser) and distance D, each
//     hit (θ, ρ) is pushed back along its beam to the centre of a circle of radius
//     r = pole_radius: D(β) = mean of ρ·cos(θ−β) + √(r² − (ρ·sin(θ−β))²) (a hit seen head-on is
//     pushed back by r, one at the silhouette's edge by 0). β is searched on 9 points of the
//     interval the beams leave it: the first and last beams that hit lie inside the silhouette
//     [β − α, β + α] (α = asin(r/D)), their outer neighbours outside. The β whose circle best
//     predicts the measured ranges wins (a hit near the silhouette's edge is up to r farther
//     than one in its middle), ties going to the interval's middle — the mean bearing of the
//     hits, which is also used when the interval is empty (noise) or r = 0.
//  4. Virtual lines. For every pair of poles whose centres are pole_spacing ± spacing_tolerance
//     apart, a virtual line from the one earlier in the scan to the later one. Only neighbours on
//     a row of poles are that far apart: two poles with a hidden one between are 2·spacing apart
//     and give none, and a pole across a corner (the sides meet at a right angle) is √2·spacing
//     away. The gap in the middle of a side line that differs from the spacing (0.3 m in the
//     simulator's field) gives none either. Robots give no poles (too wide), or, as a fragment,
//     rarely one at the spacing from a pole; such a single virtual line does not pass step 6.
//  5. Candidate lines. Virtual lines are groups of pole centres; two groups are merged when the
//     total-least-squares line through the union of their centres passes within merge_distance
//     of every centre and each group's own direction is within merge_angle of it. The pair with
//     the smallest largest distance is merged first, until no pair qualifies. So the virtual lines
//     on either side of a hidden pole (or of the goal on an end line) merge into one candidate:
//     the line is "indefinite". A candidate line is that fitted line from the projection of its
//     first to that of its last centre (a before b counter-clockwise as seen from the laser);
//     ScanLine::support is the number of its virtual lines.
//  6. Filter. A candidate is filtered if it is shorter than min_length or has fewer than
//     min_virtual_lines virtual lines. Of the rest, a candidate is filtered if it is COVERED:
//     seen from the laser, its angular interval [bearing of a, bearing of b] overlaps that of
//     another remaining candidate by more than cover_tolerance, and along the bisector of the
//     overlap the other candidate's line is nearer to the laser. Candidates filtered for length
//     or count do not cover others (a short false candidate in front must not remove a true
//     line). From inside the field the four sides of the (convex) outline never overlap — the
//     intervals of two sides only touch at their common corner pole — so covering removes what
//     is seen behind a line: goal walls, the hall, rows of poles of another field.
// The matched candidates go to the line matcher; the filtered ones are kept for pictures like
// the paper's Fig. 6.
#include <Eigen/Core>
#include <vector>

#include "csf/model/sensors.hpp"
#include "csf/perception/scan_lines.hpp"

namespace csf::perception {

struct PoleLineConfig {
  // The known distance between neighbouring pole centres (the paper gives none; 0.4 m as
  // csf::sim::Field::pole_spacing, assumed).
  double pole_spacing = 0.4;  // m
  // How far two centres may be from the spacing and still count (assumed 6 cm: each centre is
  // off by up to ~2 cm sideways — half a 0.5° beam step at 4.5 m — plus range noise; the 0.3 m
  // middle gap of a side line and √2·0.4 = 0.57 m across a corner stay out).
  double spacing_tolerance = 0.06;  // m
  // The pole's radius, by which hit points are pushed back to its centre (csf::sim::Field's
  // 5 cm, assumed).
  double pole_radius = 0.05;  // m
  // Consecutive echoes farther apart than this start a new cluster (assumed 10 cm: two hits on
  // one 10 cm pole are never farther apart, not even at 8 m where a beam step is 7 cm; the faces
  // of neighbouring poles are 0.3 m apart; and the last pole of an end line stays apart from the
  // goal's side wall, 0.108 m from its surface).
  double cluster_gap = 0.10;  // m
  // Wider clusters are not a pole (assumed 15 cm: the 10 cm diameter plus range noise; a robot's
  // face is 0.42–0.45 m).
  double max_cluster_width = 0.15;  // m
  // Merging (step 5): every centre within this distance of the common line (assumed 5 cm:
  // a few times the ~1.5 cm error of a centre), and each group's direction within this angle of
  // the common direction (assumed 10°: a single 0.4 m virtual line's direction is off by up to
  // atan(2·2 cm / 0.4 m) ≈ 6°; the sides of the field differ by 90°).
  double merge_distance = 0.05;  // m
  double merge_angle = 0.1745;   // rad (10°)
  // Candidates shorter than this, or with fewer virtual lines, are not matched (assumed 1.0 m
  // and 3: an end line beside a goal has 4 poles, 3 virtual lines over 1.2 m, and must pass; a
  // robot's fragment or a coincidence rarely gives three collinear gaps at the spacing).
  double min_length = 1.0;    // m
  int min_virtual_lines = 3;  // virtual lines
  // Two candidates' angular intervals must overlap by more than this for one to cover the other
  // (assumed 1°: the intervals of two sides meeting at a corner pole share only that pole's
  // bearing, up to the ~0.3° error of the estimated corner centres).
  double cover_tolerance = 0.0175;  // rad

  /// Throws csf::Error(config_invalid) naming "pole_lines.<key>" and the bad value.
  void validate() const;
};

/// What one scan gave, robot frame (metres).
struct PoleLines {
  std::vector<Eigen::Vector2d> clusters;  // estimated pole centres (step 3), in scan order
  std::vector<ScanLine> virtual_lines;    // step 4, support = 1, a..b in scan order
  std::vector<ScanLine> matched;          // step 6: candidates for matching with the outline
  std::vector<ScanLine> filtered;         // step 6: too short or too few, then covered
};

class PoleLineExtractor {
 public:
  /// Throws csf::Error(config_invalid) for a bad config.
  explicit PoleLineExtractor(const PoleLineConfig& config = {});

  PoleLines extract(const model::LaserScan& scan) const;
  const PoleLineConfig& config() const { return config_; }

 private:
  PoleLineConfig config_;
};

}  // namespace csf::perception
