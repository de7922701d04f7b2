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

  /// Keys are "likelihood_field.<key>".
  void validate() const;
};

class LikelihoodField {
 public:
  /// Throws csf::Error(config_invalid) for a bad config, a non-finite obstacle, a negative circle
  /// radius, no obstacles at all, or a grid of more than 50 million cells.
  LikelihoodField(const std::vector<StaticSegment>& segments,
                  const std::vector<StaticCircle>& circles, LikelihoodFieldConfig config = {});

  /// Distance (m) from a global point to the nearest obstacle surface, bilinear between grid
  /// nodes, clamped to max_distance.
  double distance(const Eigen::Vector2d& p) const { return distance(p.x(), p.y()); }
  double distance(double x, double y) const;
  /// The exact distance, computed from the obstacles (not the grid), clamped to max_distance.
  double exact_distance(const Eigen::Vector2d& p) const;
  /// p(z | x, m) of one beam whose end point lies at global p (a density, 1/m).
  double beam_likelihood(const Eigen::Vector2d& p) const {
    return likelihood_of_distance(distance(p));
  }
  double likelihood_of_distance(double d) const;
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
  LikelihoodFieldConfig config_;
  double x0_ = 0.0, y0_ = 0.0, inv_resolution_ = 1.0;
  int columns_ = 0, rows_ = 0;
  std::vector<float> distances_;  // row-major, rows_ × columns_
  double hit_norm_ = 0.0, hit_exponent_ = 0.0, rand_density_ = 0.0;
  double inv_table_step_ = 0.0;
  std::vector<double> table_, log_table_;  // p and log p at d = k · step
};

}  // namespace csf::perception
