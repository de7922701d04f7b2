// Eqs. (12)–(15): the ball's position probability grid.
#include "csf/perception/markov_grid.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace csf::perception {
namespace {

// Squared Mahalanobis distance beyond which the Gaussian part of the likelihood is not
// evaluated when α > 0: e^(−40) times the peak is below 10⁻¹⁴ of α/A for every α ≥ 10⁻⁹ and
// every cell ≥ 1 mm, i.e. below double rounding of the sum it is added to.
constexpr double kWindowMahalanobis2 = 80.0;
constexpr double kMinWindowAlpha = 1e-9;

// 1 / (the kernel mass that stays inside a line of n cells) for each cell: a source cell near the
// edge sends all its mass to the cells it can reach, so the ball cannot leave the grid and the
// mass is conserved exactly (the walls of the 2001 field keep the ball in, and the margin covers
// the area behind the goal lines).
std::vector<double> edge_norms(int n, const std::vector<double>& w, int radius) {
  std::vector<double> inv_norm(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int k = std::max(-radius, -i); k <= std::min(radius, n - 1 - i); ++k) {
      s += w[static_cast<std::size_t>(k + radius)];
    }
    inv_norm[static_cast<std::size_t>(i)] = 1.0 / s;
  }
  return inv_norm;
}

// The prediction's inner loops, compiled twice where the compiler can (GCC's target_clones):
// for AVX2 (4 doubles a step) and for the baseline x86-64 (2), picked at load time. AVX2 without
// FMA, so both give the same roundings (separate multiply and add, the same order) and results
// do not depend on the machine.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(__SANITIZE_ADDRESS__)
#define CSF_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define CSF_VECTOR_CLONES
#endif

// out[i] += f·in[i] for i in [0, n).
CSF_VECTOR_CLONES void add_scaled(double* out, const double* in, double f, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] += f * in[i];
}

// out[i] = Σ_k w[k]·q[i − k] over the k that keep i − k inside [0, n): the scatter of q with the
// symmetric kernel, written as one contiguous multiply-add per tap so that it vectorises.
CSF_VECTOR_CLONES void convolve_row(const double* q, double* out, int n, const double* w,
                                    int radius) {
  std::fill(out, out + n, 0.0);
  for (int k = -radius; k <= radius; ++k) {
    const double wk = w[k + radius];
    const int i0 = std::max(0, k), i1 = std::min(n, n + k);
    for (int i = i0; i < i1; ++i) out[i] += wk * q[i - k];
  }
}

}  // namespace

const std::vector<double>& MarkovGrid::kernel(double target, int radius) {
  // The same prediction period recurs (one per sighting cycle): keep the last kernel.
  if (kernel_target_ == target && kernel_radius_ == radius) return kernel_;
  kernel_.assign(static_cast<std::size_t>(2 * radius + 1), 0.0);
  std::vector<double>& w = kernel_;
  // The kernel is sampled at the cell offsets, truncated at kernel_sigmas·σ and renormalised.
  // Sampling and truncation change its variance (truncation at 3σ alone loses 2.7%; a kernel of
  // σ = 0.3 cell sampled at −1, 0, 1 has variance 0.004 cells², not 0.09), so the kernel's σ is
  // found by bisection such that the discrete kernel's variance is exactly σ_v² t: repeated
  // predictions then add up as eq. 13 says (variances of independent steps add). The discrete
  // variance grows monotonically with σ, from 0 to radius(radius + 1)/3 ≥ 3·target.
  const auto fill = [&](double sigma) {
    double sum = 0.0, m2 = 0.0;
    for (int k = -radius; k <= radius; ++k) {
      const double v = std::exp(-0.5 * k * k / (sigma * sigma));
      w[static_cast<std::size_t>(k + radius)] = v;
      sum += v;
      m2 += v * k * k;
    }
    for (double& v : w) v /= sum;
    return m2 / sum;
  };
  double lo = 0.0, hi = 4.0 * std::sqrt(target) + 1.0;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    (fill(mid) < target ? lo : hi) = mid;
    if (hi - lo <= 1e-12 * hi) break;
  }
  fill(0.5 * (lo + hi));
  kernel_target_ = target;
  kernel_radius_ = radius;
  inv_norm_x_ = edge_norms(nx_, w, radius);
  inv_norm_y_ = edge_norms(ny_, w, radius);
  return kernel_;
}

MarkovGrid::MarkovGrid(const GridArea& area, const MarkovGridConfig& config)
    : area_(area), config_(config) {
  config_.validate();
  if (!(area.x_max > area.x_min) || !(area.y_max > area.y_min)) {
    throw std::invalid_argument("MarkovGrid: the area must have x_max > x_min and y_max > y_min");
  }
  nx_ =
      std::max(1, static_cast<int>(std::ceil((area.x_max - area.x_min) / config.cell_size - 1e-9)));
  ny_ =
      std::max(1, static_cast<int>(std::ceil((area.y_max - area.y_min) / config.cell_size - 1e-9)));
  p_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  scratch_.resize(p_.size());
  reset_uniform();
}

void MarkovGrid::reset_uniform() {
  std::fill(p_.begin(), p_.end(), 1.0 / static_cast<double>(p_.size()));
  pending_variance_ = 0.0;
}

Eigen::Vector2d MarkovGrid::centre(int ix, int iy) const {
  return {area_.x_min + (ix + 0.5) * config_.cell_size,
          area_.y_min + (iy + 0.5) * config_.cell_size};
}

MarkovGrid::Cell MarkovGrid::cell_at(const Eigen::Vector2d& p) const {
  const int ix = std::clamp(static_cast<int>(std::floor((p.x() - area_.x_min) / config_.cell_size)),
                            0, nx_ - 1);
  const int iy = std::clamp(static_cast<int>(std::floor((p.y() - area_.y_min) / config_.cell_size)),
                            0, ny_ - 1);
  return {ix, iy, at(ix, iy)};
}

double MarkovGrid::total() const {
  double s = 0.0;
  for (double v : p_) s += v;
  return s;
}

void MarkovGrid::normalise() {
  const double s = total();
  const double inv = 1.0 / s;
  for (double& v : p_) v *= inv;
}

void MarkovGrid::assign(std::vector<double> p) {
  if (p.size() != p_.size()) throw std::invalid_argument("MarkovGrid::assign: wrong size");
  p_ = std::move(p);
  normalise();
}

void MarkovGrid::mix_uniform(double share) {
  const double u = share / static_cast<double>(p_.size());
  for (double& v : p_) v = (1.0 - share) * v + u;
}

void MarkovGrid::convolve(double variance) {
  const double target = variance / (config_.cell_size * config_.cell_size);  // in cells²
  const int radius =
      std::max(1, static_cast<int>(std::ceil(config_.kernel_sigmas * std::sqrt(target))));
  const std::vector<double>& w = kernel(target, radius);
  // Rows (along x), then columns (along y): N(0, σ²I) is the product of two 1-D Gaussians, so
  // the 2-D convolution costs (2·radius + 1)·2 per cell instead of (2·radius + 1)².
  const auto nx = static_cast<std::size_t>(nx_);
  std::vector<double> q(nx);
  for (int iy = 0; iy < ny_; ++iy) {
    const double* in = p_.data() + static_cast<std::size_t>(iy) * nx;
    for (std::size_t ix = 0; ix < nx; ++ix) q[ix] = in[ix] * inv_norm_x_[ix];
    convolve_row(q.data(), scratch_.data() + static_cast<std::size_t>(iy) * nx, nx_, w.data(),
                 radius);
  }
  // Along y whole rows at a time: output row j gathers w[k] times source row j − k, scaled by
  // that row's edge norm; contiguous multiply-adds again.
  std::fill(p_.begin(), p_.end(), 0.0);
  for (int j = 0; j < ny_; ++j) {
    double* out = p_.data() + static_cast<std::size_t>(j) * nx;
    for (int k = std::max(-radius, j - ny_ + 1); k <= std::min(radius, j); ++k) {
      const int src = j - k;
      const double f =
          w[static_cast<std::size_t>(k + radius)] * inv_norm_y_[static_cast<std::size_t>(src)];
      add_scaled(out, scratch_.data() + static_cast<std::size_t>(src) * nx, f, nx);
    }
  }
}

void MarkovGrid::predict(double t) {
  if (!(t > 0.0)) return;
  pending_variance_ += config_.sigma_v * config_.sigma_v * t;  // eq. 13: σ_v² t per axis
  const double min_sigma = config_.min_sigma_cells * config_.cell_size;
  if (pending_variance_ >= min_sigma * min_sigma) {
    convolve(pending_variance_);  // eq. 12
    pending_variance_ = 0.0;
  }
  mix_uniform(-std::expm1(-config_.floor_rate * t));
}

MarkovGrid::Update MarkovGrid::update(const Eigen::Vector2d& z, const Eigen::Matrix2d& cov) {
  const double c = config_.cell_size;
  Eigen::Matrix2d s = (0.5 * (cov + cov.transpose())).eval();
  s.diagonal().array() += c * c / 12.0;  // in-cell position variance, see the header
  const Eigen::Matrix2d inv = s.inverse();
  const double peak = 1.0 / (2.0 * std::numbers::pi * std::sqrt(s.determinant()));
  const double alpha = config_.outlier_probability;
  const double area = static_cast<double>(p_.size()) * c * c;
  const double outlier_density = alpha / area;  // α/A, the outlier part of p(z_b|z)
  const double gain = (1.0 - alpha) * peak;     // (1 − α) times the Gaussian's peak density

  if (alpha >= kMinWindowAlpha) {
    // With an outlier share the likelihood is α/A everywhere plus the Gaussian near z_b. A
    // constant factor cancels in eq. 14's normalisation, so divide by α/A: cells outside the
    // Gaussian's window keep their value and only the window is touched before normalising.
    const double hx = std::sqrt(kWindowMahalanobis2 * s(0, 0));
    const double hy = std::sqrt(kWindowMahalanobis2 * s(1, 1));
    const int x0 = std::max(0, static_cast<int>(std::floor((z.x() - hx - area_.x_min) / c)));
    const int x1 = std::min(nx_ - 1, static_cast<int>(std::floor((z.x() + hx - area_.x_min) / c)));
    const int y0 = std::max(0, static_cast<int>(std::floor((z.y() - hy - area_.y_min) / c)));
    const int y1 = std::min(ny_ - 1, static_cast<int>(std::floor((z.y() + hy - area_.y_min) / c)));
    const double relative_gain = gain / outlier_density;
    for (int iy = y0; iy <= y1; ++iy) {
      const double dy = area_.y_min + (iy + 0.5) * c - z.y();
      for (int ix = x0; ix <= x1; ++ix) {
        const double dx = area_.x_min + (ix + 0.5) * c - z.x();
        const double m2 = dx * (inv(0, 0) * dx + 2.0 * inv(0, 1) * dy) + inv(1, 1) * dy * dy;
        p_[index(ix, iy)] *= 1.0 + relative_gain * std::exp(-0.5 * m2);  // eq. 15 over α/A
      }
    }
    normalise();  // eq. 14; the sum is at least the untouched mass, never 0
    return Update::normal;
  }
  scratch_ = p_;  // the prior, for the underflow guard
  // α (almost) 0: eq. 15 as printed, evaluated on every cell.
  double likelihood_sum = 0.0;
  for (int iy = 0; iy < ny_; ++iy) {
    const double dy = area_.y_min + (iy + 0.5) * c - z.y();
    for (int ix = 0; ix < nx_; ++ix) {
      const double dx = area_.x_min + (ix + 0.5) * c - z.x();
      const double m2 = dx * (inv(0, 0) * dx + 2.0 * inv(0, 1) * dy) + inv(1, 1) * dy * dy;
      const double l = outlier_density + gain * std::exp(-0.5 * m2);  // eq. 15
      likelihood_sum += l;
      p_[index(ix, iy)] *= l;  // numerator of eq. 14
    }
  }
  const double norm = total();
  if (std::isfinite(norm) && norm >= 1e-300) {
    for (double& v : p_) v /= norm;  // eq. 14
    return Update::normal;
  }
  // Underflow guard: every product was 0 (or the sum is not finite). Keep half the prior and give
  // half to the sighting (its likelihood normalised over the grid), so the next sightings decide.
  if (std::isfinite(likelihood_sum) && likelihood_sum > 0.0) {
    for (int iy = 0; iy < ny_; ++iy) {
      const double dy = area_.y_min + (iy + 0.5) * c - z.y();
      for (int ix = 0; ix < nx_; ++ix) {
        const double dx = area_.x_min + (ix + 0.5) * c - z.x();
        const double m2 = dx * (inv(0, 0) * dx + 2.0 * inv(0, 1) * dy) + inv(1, 1) * dy * dy;
        const double l = outlier_density + gain * std::exp(-0.5 * m2);
        p_[index(ix, iy)] = 0.5 * scratch_[index(ix, iy)] + 0.5 * l / likelihood_sum;
      }
    }
  } else {
    p_ = scratch_;  // the sighting is off the grid altogether: nothing to learn from it
  }
  normalise();
  return Update::recovered;
}

MarkovGrid::Cell MarkovGrid::most_likely() const {
  const auto it = std::max_element(p_.begin(), p_.end());
  const auto i = static_cast<int>(it - p_.begin());
  return {i % nx_, i / nx_, *it};
}

double MarkovGrid::probability_in_disc(const Eigen::Vector2d& c, double radius) const {
  double s = 0.0;
  const Cell lo = cell_at(c - Eigen::Vector2d(radius, radius));
  const Cell hi = cell_at(c + Eigen::Vector2d(radius, radius));
  for (int iy = lo.iy; iy <= hi.iy; ++iy) {
    for (int ix = lo.ix; ix <= hi.ix; ++ix) {
      if ((centre(ix, iy) - c).squaredNorm() <= radius * radius) s += at(ix, iy);
    }
  }
  return s;
}

std::pair<Eigen::Vector2d, Eigen::Matrix2d> MarkovGrid::local_moments(const Eigen::Vector2d& c,
                                                                      double radius) const {
  double w = 0.0;
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  const Cell lo = cell_at(c - Eigen::Vector2d(radius, radius));
  const Cell hi = cell_at(c + Eigen::Vector2d(radius, radius));
  for (int iy = lo.iy; iy <= hi.iy; ++iy) {
    for (int ix = lo.ix; ix <= hi.ix; ++ix) {
      const Eigen::Vector2d q = centre(ix, iy);
      if ((q - c).squaredNorm() > radius * radius) continue;
      const double p = at(ix, iy);
      w += p;
      m += p * q;
      second += p * q * q.transpose();
    }
  }
  const double cell_var = config_.cell_size * config_.cell_size / 12.0;
  if (!(w > 0.0)) return {c, Eigen::Matrix2d::Identity() * cell_var};
  m /= w;
  Eigen::Matrix2d cov = second / w - m * m.transpose();
  cov = (0.5 * (cov + cov.transpose())).eval();
  cov.diagonal().array() += cell_var;
  return {m, cov};
}

}  // namespace csf::perception
