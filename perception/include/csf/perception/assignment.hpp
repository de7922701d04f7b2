#pragma once
// Optimal assignment for the data association of the player tracker (paper III-C: "assigns
// measurements to tracks by minimizing the sum of squared error distances").
//
// Why our own Hungarian algorithm and not dlib: Debian 12 packages dlib (libdlib-dev 19.24,
// with dlib/optimization/max_cost_assignment.h), but libdlib-dev depends on libopencv-core-dev,
// pybind11-dev, libx11-dev, libsqlite3-dev and libpng-dev — ≈ 23 MB for dlib's own two packages
// plus OpenCV's development files on every build machine — for one header-only function of ~60
// lines. Its interface also takes a square matrix of *integer* profits, so squared distances
// would have to be scaled, rounded and negated (rounding ties decide associations of robots a
// few millimetres apart). Kuhn–Munkres in the shortest-augmenting-path form with potentials is
// short, exact on doubles and O(n² m); tests/perception/player_tracker_test.cpp checks it
// against brute force on random matrices.
#include <Eigen/Core>
#include <vector>

namespace csf::perception {

/// Minimum-cost assignment (Hungarian / Kuhn–Munkres, O(n² m) for n ≤ m). Every row is assigned
/// to a distinct column if rows ≤ cols, every column to a distinct row otherwise. Returns, for
/// each row, its column or −1 (only when rows > cols). Costs must be finite
/// (std::invalid_argument otherwise). An empty matrix gives an empty result.
std::vector<int> min_cost_assignment(const Eigen::MatrixXd& cost);

/// Gated assignment: a pair whose cost exceeds max_cost is never chosen; a row may stay
/// unassigned (−1). Among the assignments using only gated-in pairs it maximises the number of
/// assigned rows first and minimises the sum of their costs second: an observation that could
/// be associated is never left over (it would become a ghost track) just to make the sum
/// smaller. Implemented as min_cost_assignment on [cost | D·I] with forbidden pairs at F, where
/// D = n·max_cost + 1 (one more assignment always pays) and F = n·D + 1 (never pays).
/// Costs are ≥ 0 (squared distances); max_cost must be finite and ≥ 0 (std::invalid_argument
/// otherwise); entries above it, infinite or NaN are "forbidden".
std::vector<int> gated_assignment(const Eigen::MatrixXd& cost, double max_cost);

}  // namespace csf::perception
