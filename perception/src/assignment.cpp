// Kuhn–Munkres (Hungarian algorithm), shortest-augmenting-path form with row and column
// potentials: each row is added in turn and a Dijkstra-like search over reduced costs finds the
// cheapest augmenting path. O(n² m). See assignment.hpp for why not dlib.
#include "csf/perception/assignment.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace csf::perception {
namespace {

// rows ≤ cols. result[i] = column of row i.
std::vector<int> hungarian(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows()), m = static_cast<int>(a.cols());
  const double inf = std::numeric_limits<double>::infinity();
  // 1-based: index 0 is the virtual column the search starts from.
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0), minv(m + 1);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);  // p[j]: row matched to column j (0: none)
  std::vector<char> used(m + 1);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {  // flip the augmenting path
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> result(static_cast<std::size_t>(n), -1);
  for (int j = 1; j <= m; ++j) {
    if (p[j] != 0) result[static_cast<std::size_t>(p[j] - 1)] = j - 1;
  }
  return result;
}

}  // namespace

std::vector<int> min_cost_assignment(const Eigen::MatrixXd& cost) {
  if (!cost.allFinite()) throw std::invalid_argument("min_cost_assignment: costs must be finite");
  if (cost.rows() == 0 || cost.cols() == 0) return std::vector<int>(cost.rows(), -1);
  if (cost.rows() <= cost.cols()) return hungarian(cost);
  // More rows than columns: assign every column to a row on the transpose.
  const std::vector<int> by_column = hungarian(cost.transpose());
  std::vector<int> result(static_cast<std::size_t>(cost.rows()), -1);
  for (std::size_t j = 0; j < by_column.size(); ++j) {
    result[static_cast<std::size_t>(by_column[j])] = static_cast<int>(j);
  }
  return result;
}

std::vector<int> gated_assignment(const Eigen::MatrixXd& cost, double max_cost) {
  if (!(std::isfinite(max_cost) && max_cost >= 0.0)) {
    throw std::invalid_argument("gated_assignment: max_cost must be finite and >= 0");
  }
  const Eigen::Index n = cost.rows(), m = cost.cols();
  if (n == 0) return {};
  const double dummy = static_cast<double>(n) * max_cost + 1.0;
  const double forbidden = static_cast<double>(n) * dummy + 1.0;
  Eigen::MatrixXd a = Eigen::MatrixXd::Constant(n, m + n, forbidden);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < m; ++j) {
      const double c = cost(i, j);
      if (c <= max_cost) a(i, j) = c;  // also rejects NaN
    }
    a(i, m + i) = dummy;  // "no track": always available, so a solution without F exists
  }
  std::vector<int> result = hungarian(a);
  for (Eigen::Index i = 0; i < n; ++i) {
    int& j = result[static_cast<std::size_t>(i)];
    if (j >= m || (j >= 0 && !(cost(i, j) <= max_cost))) j = -1;
  }
  return result;
}

}  // namespace csf::perception
