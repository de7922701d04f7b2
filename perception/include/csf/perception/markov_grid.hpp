#pragma once
// The 2-D position probability grid used as an observation filter for the ball track (paper
// III-E). Each cell z holds p(z), the probability that the ball is in it. Starts uniform;
// prediction eqs. (12)–(13) convolve with N(0, σ_v² t I); update eqs. (14)–(15) multiply by the
// likelihood of an observation and normalise. The grid is multi-modal, which is what lets it
// tell a consistent majority of sightings from one robot's false ball.
//
// Two additions to the paper, both for robustness of a long-running filter (documented in
// docs/perception.md):
//  * a uniform floor: each prediction mixes a share 1 − exp(−floor_rate·t) of the uniform
//    distribution back in, so no cell's probability decays to 0 and the grid can move its peak
//    when a wrong peak was believed (the ball really was elsewhere);
//  * a robust sensor model: p(z_b|z) = (1 − α)·N(z_b; z, Σ'_b + c²/12·I) + α/A, α the outlier
//    share and A the grid's area. With α = 0 this is eq. 15 (plus the discretisation term c²/12,
//    the variance of a position uniform in a cell of side c, so that a sharp likelihood narrower
//    than a cell still lands on the cell centres). Without α one confident false sighting far
//    from all mass multiplies the true region by e^(−d²/2σ²) ≈ 0 and wins outright, which is the
//    opposite of the behaviour the paper reports for its Fig. 7.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace csf::perception {

/// An axis-aligned rectangle of the field frame, in metres.
struct GridArea {
  double x_min = -5.0, y_min = -3.0, x_max = 5.0, y_max = 3.0;

  /// A field of length × width centred on the centre spot plus `margin` on every side.
  static GridArea field(double length, double width, double margin) {
    return {-0.5 * length - margin, -0.5 * width - margin, 0.5 * length + margin,
            0.5 * width + margin};
  }
};

struct MarkovGridConfig {
  // Cell side. 10 cm: about the ball's radius (0.11 m in the simulator), 5 400 cells on the
  // 2001 field plus margin. The paper gives no figure.
  double cell_size = 0.10;  // m
  // σ_v of eq. 13: the motion model "all directions equally possible, velocities normally
  // distributed with zero mean". Assumed 1 m/s: a ball in play rolls at up to ~2.5 m/s in our
  // simulator, typically much slower.
  double sigma_v = 1.0;  // m/s
  // The convolution kernel is truncated at this many σ and renormalised (0.27% of the mass of a
  // 1-D Gaussian lies beyond 3σ).
  double kernel_sigmas = 3.0;
  // Below this fraction of a cell σ is not convolved yet: the variance accumulates until it is
  // worth a kernel (a 3-tap kernel at σ = 0.25 cell moves 1.6% of a cell's mass per side), so
  // frequent tiny steps neither cost time nor get lost.
  double min_sigma_cells = 0.25;
  // Rate of the uniform floor, per second (assumed): at 30 observations/s a share ≈ 3·10⁻⁵ of
  // the mass is spread uniformly each step; that is small enough that a peak backed by a few
  // observations dwarfs the floor (per cell ≈ 10⁻⁸) and large enough that two observations at a
  // place with only floor mass make it the most likely cell again.
  double floor_rate = 1e-3;  // 1/s
  // α of the robust sensor model (assumed): the share of sightings that are reflections and
  // false blobs. The paper filtered 0.8% of all observations; we take 5% to keep the true peak
  // from being out-weighted by one sharp false sighting near the observer.
  double outlier_probability = 0.05;

  /// Throws csf::Error(config_invalid) naming "ball_filter.grid.<key>", value and rule.
  void validate() const;
};

class MarkovGrid {
 public:
  /// How update() ended. `recovered`: the normaliser Σ p(z_b|z)p(z) was 0 or not finite (only
  /// possible with α = 0, an observation far from all mass, every product underflowed); the grid
  /// then becomes ½ prior + ½ normalised likelihood, so neither the old belief nor the new
  /// sighting is thrown away and the next sightings decide.
  enum class Update { normal, recovered };

  struct Cell {
    int ix = 0, iy = 0;
    double probability = 0.0;
  };

  /// Covers `area` with cells of config.cell_size (the last row/column may extend beyond it).
  MarkovGrid(const GridArea& area, const MarkovGridConfig& config = {});

  /// Uniform, the paper's start state.
  void reset_uniform();
  /// Eqs. 12–13 for t seconds: separable convolution with N(0, σ_v² t), then the uniform floor.
  void predict(double t);
  /// Eqs. 14–15: p(z) ← p(z_b|z) p(z) / Σ p(z_b|z') p(z').
  Update update(const Eigen::Vector2d& z, const Eigen::Matrix2d& covariance);

  /// The cell with the highest probability (the first one in row-major order on ties).
  Cell most_likely() const;
  Eigen::Vector2d centre(int ix, int iy) const;
  /// The cell containing p (clamped to the grid).
  Cell cell_at(const Eigen::Vector2d& p) const;
  /// Σ p(z) over the cells whose centre lies within `radius` of `centre`.
  double probability_in_disc(const Eigen::Vector2d& centre, double radius) const;
  /// Mean and covariance of p restricted to cells whose centre lies within `radius` of
  /// `centre`, plus the in-cell variance c²/12 per axis. Used to re-initialise the track.
  std::pair<Eigen::Vector2d, Eigen::Matrix2d> local_moments(const Eigen::Vector2d& centre,
                                                            double radius) const;

  double total() const;
  int columns() const { return nx_; }
  int rows() const { return ny_; }
  double cell_size() const { return config_.cell_size; }
  const GridArea& area() const { return area_; }
  double at(int ix, int iy) const { return p_[index(ix, iy)]; }
  /// Row-major (iy * columns() + ix), for pictures.
  const std::vector<double>& probabilities() const { return p_; }
  /// Set the distribution (normalised here); for tests and replay.
  void assign(std::vector<double> p);
  /// Variance σ_v² t accumulated but not yet convolved (see min_sigma_cells).
  double pending_variance() const { return pending_variance_; }

 private:
  std::size_t index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(ix);
  }
  void convolve(double variance);
  /// The discrete kernel of variance `target` (cells²) and its edge norms, cached for the last
  /// (target, radius).
  const std::vector<double>& kernel(double target, int radius);
  void mix_uniform(double share);
  void normalise();

  GridArea area_;
  MarkovGridConfig config_;
  int nx_ = 0, ny_ = 0;
  std::vector<double> p_, scratch_;
  double pending_variance_ = 0.0;
  std::vector<double> kernel_, inv_norm_x_, inv_norm_y_;
  double kernel_target_ = -1.0;
  int kernel_radius_ = -1;
};

}  // namespace csf::perception
