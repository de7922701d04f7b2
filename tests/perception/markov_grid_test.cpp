// Eqs. (12)–(15): the ball's position probability grid.
#include "csf/perception/markov_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace csf::perception {
namespace {

// 9 × 5 m field plus 0.5 m: 10 × 6 m, 100 × 60 cells of 10 cm.
GridArea field() {
  return GridArea::field(9.0, 5.0, 0.5);
}

std::vector<double> delta(const MarkovGrid& g, int ix, int iy) {
  std::vector<double> p(g.probabilities().size(), 0.0);
  p[static_cast<std::size_t>(iy * g.columns() + ix)] = 1.0;
  return p;
}

struct Moments {
  double mx = 0, my = 0, vx = 0, vy = 0, total = 0;
};
Moments moments(const MarkovGrid& g) {
  Moments m;
  for (int iy = 0; iy < g.rows(); ++iy) {
    for (int ix = 0; ix < g.columns(); ++ix) {
      const double p = g.at(ix, iy);
      const Eigen::Vector2d c = g.centre(ix, iy);
      m.total += p;
      m.mx += p * c.x();
      m.my += p * c.y();
      m.vx += p * c.x() * c.x();
      m.vy += p * c.y() * c.y();
    }
  }
  m.mx /= m.total;
  m.my /= m.total;
  m.vx = m.vx / m.total - m.mx * m.mx;
  m.vy = m.vy / m.total - m.my * m.my;
  return m;
}

TEST(MarkovGrid, StartsUniformAndNormalised) {
  const MarkovGrid g(field());
  EXPECT_EQ(g.columns(), 100);
  EXPECT_EQ(g.rows(), 60);
  EXPECT_NEAR(g.total(), 1.0, 1e-12);
  for (double p : g.probabilities()) EXPECT_DOUBLE_EQ(p, 1.0 / 6000);
  // A disc of radius 1 m holds ≈ π/60 of the uniform mass (cell-centre counting: ±2%).
  EXPECT_NEAR(g.probability_in_disc({0.05, 0.05}, 1.0), std::numbers::pi / 60, 0.02 * 0.05);
}

TEST(MarkovGrid, PredictionSpreadsADeltaToSigmaVSquaredTimesT) {
  MarkovGridConfig c;
  c.floor_rate = 0.0;                         // measure the convolution alone
  for (double t : {0.001, 0.04, 0.3, 0.6}) {  // σ from 0.3 to 7.7 cells, 3σ inside the grid
    MarkovGrid g(field(), c);
    g.assign(delta(g, 50, 30));
    g.predict(t);
    const Moments m = moments(g);
    // Mass is conserved exactly (the kernel is renormalised per source cell, see the source).
    EXPECT_NEAR(m.total, 1.0, 1e-12);
    EXPECT_NEAR(m.mx, g.centre(50, 30).x(), 1e-9);
    EXPECT_NEAR(m.my, g.centre(50, 30).y(), 1e-9);
    // Variance σ_v² t per axis; tolerance the in-cell variance c²/12 of the discretisation
    // (the kernel is even matched to the variance exactly, so the error is far smaller).
    const double tol = c.cell_size * c.cell_size / 12;
    EXPECT_NEAR(m.vx, c.sigma_v * c.sigma_v * t, tol) << t;
    EXPECT_NEAR(m.vy, c.sigma_v * c.sigma_v * t, tol) << t;
  }
}

TEST(MarkovGrid, RepeatedSmallPredictionsAddUpLikeOneLarge) {
  MarkovGridConfig c;
  c.floor_rate = 0.0;
  MarkovGrid a(field(), c), b(field(), c);
  a.assign(delta(a, 50, 30));
  b.assign(delta(b, 50, 30));
  // Steps of 0.1 ms have σ = 1 cm, below min_sigma_cells·c = 2.5 cm: the variance accumulates
  // (pending_variance) and is convolved every 7th step instead of being lost.
  for (int i = 0; i < 3000; ++i) a.predict(0.0001);
  b.predict(0.3);
  const Moments ma = moments(a), mb = moments(b);
  EXPECT_NEAR(ma.vx + a.pending_variance(), mb.vx, 1e-9);
  EXPECT_NEAR(mb.vx, 0.3, 1e-9);
  EXPECT_NEAR(ma.total, 1.0, 1e-12);
}

TEST(MarkovGrid, MassStaysOnTheGridAtTheEdge) {
  MarkovGridConfig c;
  c.floor_rate = 0.0;
  MarkovGrid g(field(), c);
  g.assign(delta(g, 0, 0));  // the corner
  g.predict(1.0);            // σ = 1 m = 10 cells: most of the kernel would fall off
  EXPECT_NEAR(g.total(), 1.0, 1e-12);
  EXPECT_GT(g.at(0, 0), g.at(5, 5));
}

TEST(MarkovGrid, UpdateMovesTheMaximumToTheObservation) {
  MarkovGrid g(field());
  const Eigen::Vector2d z(2.34, -1.26);
  EXPECT_EQ(g.update(z, Eigen::Matrix2d::Identity() * 0.01), MarkovGrid::Update::normal);
  EXPECT_NEAR(g.total(), 1.0, 1e-12);
  const MarkovGrid::Cell best = g.most_likely();
  // The best cell is the one containing z (its centre is within half a cell diagonal).
  EXPECT_LE((g.centre(best.ix, best.iy) - z).norm(), 0.5 * std::sqrt(2.0) * g.cell_size());
  // With a first peak at (−2, 1), three sightings at z move it.
  g.reset_uniform();
  g.update({-2, 1}, Eigen::Matrix2d::Identity() * 0.01);
  for (int i = 0; i < 3; ++i) {
    g.predict(0.1);
    g.update(z, Eigen::Matrix2d::Identity() * 0.01);
  }
  const MarkovGrid::Cell moved = g.most_likely();
  EXPECT_LE((g.centre(moved.ix, moved.iy) - z).norm(), 0.1);
}

TEST(MarkovGrid, TheFloorLetsTheGridRecoverFromAWrongPeak) {
  // A peak at A believed for 30 s of sightings (10 per second), then the ball is seen at B.
  MarkovGrid g(field());
  const Eigen::Vector2d a(-3, -1.5), b(3, 1.5);
  const Eigen::Matrix2d sharp = Eigen::Matrix2d::Identity() * 0.0004;  // σ = 2 cm
  for (int i = 0; i < 300; ++i) {
    g.predict(0.1);
    g.update(a, sharp);
  }
  // The floor keeps every cell above (1 − e^(−rate·0.1))/N ≈ 1.7·10⁻⁸ after a prediction.
  g.predict(0.1);
  const MarkovGrid::Cell at_b = g.cell_at(b);
  EXPECT_GT(at_b.probability, 1e-8);
  int steps = 0;
  for (; steps < 10; ++steps) {
    g.update(b, sharp);
    const MarkovGrid::Cell best = g.most_likely();
    if ((g.centre(best.ix, best.iy) - b).norm() < 0.1) break;
    g.predict(0.1);
  }
  EXPECT_LE(steps + 1, 3) << "sightings at B until it is the most likely cell";

  // Without floor and outlier share, the wrong peak is the only mass left: nothing recovers it
  // but the underflow guard.
  MarkovGridConfig strict;
  strict.floor_rate = 0.0;
  strict.outlier_probability = 0.0;
  MarkovGrid s(field(), strict);
  s.assign(delta(s, 20, 15));
  EXPECT_EQ(s.update(b, sharp), MarkovGrid::Update::recovered);
}

TEST(MarkovGrid, UnderflowKeepsHalfThePriorAndHalfTheSighting) {
  MarkovGridConfig strict;
  strict.floor_rate = 0.0;
  strict.outlier_probability = 0.0;  // the paper's plain eq. 15
  MarkovGrid g(field(), strict);
  g.assign(delta(g, 10, 10));  // all mass at (−4.45, −1.95)
  const Eigen::Vector2d z(3.05, 1.05);
  // 7.5 m away with σ ≈ 3 cm: every product underflows to exactly 0.
  EXPECT_EQ(g.update(z, Eigen::Matrix2d::Identity() * 1e-4), MarkovGrid::Update::recovered);
  EXPECT_NEAR(g.total(), 1.0, 1e-12);
  for (double p : g.probabilities()) EXPECT_TRUE(std::isfinite(p));
  EXPECT_NEAR(g.at(10, 10), 0.5, 1e-12);
  EXPECT_NEAR(g.probability_in_disc(z, 0.3), 0.5, 1e-6);
}

TEST(MarkovGrid, TinyStepsAreDeferredNotLost) {
  MarkovGridConfig c;
  c.floor_rate = 0.0;
  MarkovGrid g(field(), c);
  g.assign(delta(g, 50, 30));
  g.predict(1e-4);  // σ = 1 cm < 0.25 cell: no convolution yet
  EXPECT_DOUBLE_EQ(g.at(50, 30), 1.0);
  EXPECT_NEAR(g.pending_variance(), 1e-4, 1e-18);
  g.predict(1e-3);  // σ² = 1.1·10⁻³ m² > (2.5 cm)²: convolved, pending cleared
  EXPECT_LT(g.at(50, 30), 1.0);
  EXPECT_EQ(g.pending_variance(), 0.0);
}

}  // namespace
}  // namespace csf::perception
