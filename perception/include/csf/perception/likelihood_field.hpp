#pragma once
// The "likelihood field" beam model for Monte-Carlo localization (Thrun, Burgard, Fox,
// Probabilistic Robotics, 2005, sec. 6.4): a beam's end point, projected into the map from a
// particle's pose, is scored only by its distance d to the nearest obstacle surface,
//   p(z | x, m) = z_hit · N(d; 0, σ_hit²) + z_rand / max_range,
// a Gaussian for a beam that hit the mapped surface, mixed with a uniform density over the
// sensor's range for what the map does not hold (other robots, people beside the field). Beams
// without an echo (range 0) carry no likelihood here: the model ignores max-range readings (sec.
// 6.4.1), which is also right for a field whose poles the beam may pass between. The paper (III-A)
// names Monte-Carlo localization [Thrun et al., "Robust Monte Carlo localization for mobile
// robots"]; the beam model is not given there, so this standard one is assumed.
//
// The distances are precomputed on a grid (cell size `resolution`) covering the obstacles with a
// margin of max_distance on every side: each grid node holds the exact distance to the nearest
// segment or circle surface, clamped to max_distance; distance() interpolates the four nodes
// around a point bilinearly. Outside the grid every point is at least max_distance from every
// obstacle, so the clamped answer there (max_distance) is exact too.
//
// Behind a surface (an assumed refinement): a laser cannot see into a wall or behind it, but the
// plain likelihood field scores an end point 10 cm behind a wall face as well as one 10 cm in
// front, so a robot's face near a wall, scored from a pose shifted into the wall, fits (measured:
// 0.2 m off for tens of seconds with an opponent pinned at the side wall in front of the laser).
// With a MapSpace given — the free regions a beam can end in (where a robot can be: the playing
// area and the goals' inside on the walled field, the hall on the pole field) and the solid ones
// (wall blocks) — every point outside all free regions, inside a solid one or inside a circle is
// behind a surface, and its distance beyond behind_tolerance is scored × σ_hit / σ_behind:
// d' = t + (d − t) · σ_hit / σ_behind for d > t. A real hit's centimetre of noise behind the face
// costs nothing, a pose shifted into the wall a lot. distance() returns that scored distance.
//
// The obstacles are plain data in the global frame (the wall faces and poles, as for player
// extraction), so this library does not depend on the simulator.
#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "csf/perception/player_extraction.hpp"

namespace csf::perception {

struct LikelihoodFieldConfig {
  // Grid cell (assumed 2 cm: twice the laser's 1 cm accuracy; the bilinear error on a straight
  // face is 0, next to a 5 cm pole below a millimetre).
  double resolution = 0.02;  // m
  // Distances are clamped here (assumed 1 m: beyond 3 σ_hit the Gaussian is gone, and the grid
  // margin is this much).
  double max_distance = 1.0;  // m
  // Spread of a hit around the surface (assumed 10 cm: far wider than the laser's 1 cm, as
  // Probabilistic Robotics advises, since the beams are not independent and the particles lie
  // centimetres apart. Measured: with 5 cm the likelihood over 30 beams is so sharp that the
  // cloud of a global start on the 2002 field collapsed onto a pose 0.4 m off — one pole spacing —
  // and needed 16 s to leave it; with 10 cm it settles within a second, tracking errors ~5 mm.)
  double sigma_hit = 0.10;  // m
  // Mixture weights (assumed, the usual proportions of Probabilistic Robotics' examples):
  // a hit, and a random reading uniform over [0, max_range).
  double z_hit = 0.9;
  double z_rand = 0.1;
  // The sensor's range, for the uniform density (SICK LMS200: 8 m in its 1 cm mode).
  double max_range = 8.0;  // m
  // Spread of a hit behind a surface, where only noise puts end points (assumed 2 cm: twice the
  // laser's 1 cm). Used only with a free space.
  double sigma_behind = 0.02;  // m
  // Up to this far behind a surface the distance is not scaled (assumed 3 cm, 3 × the laser's
  // 1 cm): the laser's noise puts real hits on both sides of the face, and scaling those would
  // bias the pose away from the wall (measured: 2.2 cm mean error with 0, 0.4 cm with 3 cm).
  double behind_tolerance = 0.03;  // m

  /// Keys are "likelihood_field.<key>".
  void validate() const;
};

/// An axis-aligned rectangle of the map, [x_min, x_max] × [y_min, y_max].
struct MapRect {
  double x_min = 0.0, y_min = 0.0, x_max = 0.0, y_max = 0.0;
  bool contains(double x, double y) const {
    return x >= x_min && x <= x_max && y >= y_min && y <= y_max;
  }
};

/// Where beams can end (see "Behind a surface" above). Both empty: nowhere is behind a surface.
struct MapSpace {
  std::vector<MapRect> free;   // a point in none of them is behind a surface (if any is given)
  std::vector<MapRect> solid;  // a point in one of them is behind a surface
};

class LikelihoodField {
 public:
  /// Throws csf::Error(config_invalid) for a bad config, a non-finite obstacle, a negative circle
  /// radius, no obstacles at all, or a grid of more than 50 million cells.
  /// An empty `space`: no point is behind a surface (the plain likelihood field). Also throws
  /// config_invalid for a rectangle of `space` that is not finite or has max < min.
  LikelihoodField(const std::vector<StaticSegment>& segments,
                  const std::vector<StaticCircle>& circles, LikelihoodFieldConfig config = {},
                  MapSpace space = {});

  /// Distance (m) from a global point to the nearest obstacle surface, bilinear between grid
  /// nodes, clamped to max_distance; behind a surface, scaled by σ_hit / σ_behind.
  double distance(const Eigen::Vector2d& p) const { return distance(p.x(), p.y()); }
  double distance(double x, double y) const;
  /// The exact distance, computed from the obstacles (not the grid), scaled behind a surface as
  /// distance() is, clamped to max_distance.
  double exact_distance(const Eigen::Vector2d& p) const;
  /// Whether a point lies behind a surface: outside every free region, inside a solid one or
  /// inside a circle (never, with an empty MapSpace).
  bool behind_surface(double x, double y) const;
  /// p(z | x, m) of one beam whose end point lies at global p (a density, 1/m).
  double beam_likelihood(const Eigen::Vector2d& p) const {
    return likelihood_of_distance(distance(p));
  }
  double likelihood_of_distance(double d) const;
  /// The scored distance of a point `d` behind a surface (see behind_tolerance).
  double behind_distance(double d) const;
  /// log p(z | x, m) at distance d, from a table over [0, max_distance] at 0.5 mm steps
  /// (linear between entries; relative error below 1e-4 at σ_hit ≥ 5 cm): the filter's inner
  /// loop, where std::log and std::exp per beam would cost most of the update.
  double log_likelihood_of_distance(double d) const {
    const double f = std::min(std::max(d, 0.0), config_.max_distance) * inv_table_step_;
    const auto i = static_cast<std::size_t>(f);
    if (i + 1 >= log_table_.size()) return log_table_.back();
    return log_table_[i] + (f - static_cast<double>(i)) * (log_table_[i + 1] - log_table_[i]);
  }
  /// p(z | x, m) at distance d from the same kind of table.
  double tabled_likelihood_of_distance(double d) const {
    const double f = std::min(std::max(d, 0.0), config_.max_distance) * inv_table_step_;
    const auto i = static_cast<std::size_t>(f);
    if (i + 1 >= table_.size()) return table_.back();
    return table_[i] + (f - static_cast<double>(i)) * (table_[i + 1] - table_[i]);
  }

  const LikelihoodFieldConfig& config() const { return config_; }
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  /// Global position of grid node (0, 0); node (i, j) is at origin + resolution·(i, j).
  Eigen::Vector2d origin() const { return {x0_, y0_}; }

 private:
  std::vector<StaticSegment> segments_;
  std::vector<StaticCircle> circles_;
  MapSpace space_;
  LikelihoodFieldConfig config_;
  double x0_ = 0.0, y0_ = 0.0, inv_resolution_ = 1.0;
  int columns_ = 0, rows_ = 0;
  std::vector<float> distances_;  // row-major, rows_ × columns_
  double hit_norm_ = 0.0, hit_exponent_ = 0.0, rand_density_ = 0.0;
  double inv_table_step_ = 0.0;
  std::vector<double> table_, log_table_;  // p and log p at d = k · step
};

}  // namespace csf::perception
