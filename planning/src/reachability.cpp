#include "reachability.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <vector>

namespace csf::planning::detail {
namespace {

enum Mark : std::uint8_t { unknown = 0, blocked = 1, from_start = 2, from_goal = 4 };

class Grid {
 public:
  Grid(const CollisionChecker& checker, const Block& bounds, double cell)
      : checker_(checker), origin_(bounds.min), cell_(cell) {
    const Eigen::Vector2d size = bounds.max - bounds.min;
    nx_ = std::max(1, static_cast<int>(std::ceil(size.x() / cell)));
    ny_ = std::max(1, static_cast<int>(std::ceil(size.y() / cell)));
    marks_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), unknown);
  }

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  Eigen::Vector2d centre(int i, int j) const {
    return origin_ + cell_ * Eigen::Vector2d(i + 0.5, j + 0.5);
  }
  std::uint8_t& mark(int i, int j) {
    return marks_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
                  static_cast<std::size_t>(i)];
  }
  // Free cells are found lazily: most of a large field is never looked at.
  bool free(int i, int j) {
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return false;
    std::uint8_t& m = mark(i, j);
    if (m == unknown && !checker_.point_free(centre(i, j))) m = blocked;
    return m != blocked;
  }
  int cell_of(double v, double o, int n) const {
    return std::clamp(static_cast<int>(std::floor((v - o) / cell_)), 0, n - 1);
  }
  std::array<int, 2> cell_of(const Eigen::Vector2d& p) const {
    return {cell_of(p.x(), origin_.x(), nx_), cell_of(p.y(), origin_.y(), ny_)};
  }

 private:
  const CollisionChecker& checker_;
  Eigen::Vector2d origin_;
  double cell_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> marks_;
};

struct Fill {
  Mark side;
  std::deque<std::array<int, 2>> frontier;
};

// The free cells around `p` that the robot reaches from `p` in a straight line.
bool seed(Grid& grid, const CollisionChecker& checker, const Eigen::Vector2d& p, Fill& fill) {
  const auto [ci, cj] = grid.cell_of(p);
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      const int i = ci + di, j = cj + dj;
      if (!grid.free(i, j) || !checker.segment_free(p, grid.centre(i, j))) continue;
      grid.mark(i, j) |= fill.side;
      fill.frontier.push_back({i, j});
    }
  }
  return !fill.frontier.empty();
}

}  // namespace

Reachability reachability(const CollisionChecker& checker, const Block& bounds,
                          const Eigen::Vector2d& start, const Eigen::Vector2d& goal, double cell,
                          int max_cells) {
  Grid grid(checker, bounds, cell);
  std::array<Fill, 2> fills{Fill{from_start, {}}, Fill{from_goal, {}}};
  if (!seed(grid, checker, start, fills[0]) || !seed(grid, checker, goal, fills[1]))
    return Reachability::undecided;
  constexpr std::array<std::array<int, 2>, 4> steps{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
  int visited = 0;
  while (visited < max_cells) {
    // Grow the smaller fill: an enclosed end runs dry after few cells.
    Fill& fill = fills[0].frontier.size() <= fills[1].frontier.size() ? fills[0] : fills[1];
    if (fill.frontier.empty()) return Reachability::separated;
    const auto [i, j] = fill.frontier.front();
    fill.frontier.pop_front();
    ++visited;
    const std::uint8_t other = fill.side == from_start ? from_goal : from_start;
    if ((grid.mark(i, j) & other) != 0) return Reachability::connected;
    for (const auto& [di, dj] : steps) {
      const int ni = i + di, nj = j + dj;
      if (!grid.free(ni, nj)) continue;
      std::uint8_t& m = grid.mark(ni, nj);
      if ((m & other) != 0) return Reachability::connected;
      if ((m & fill.side) != 0) continue;
      m |= fill.side;
      fill.frontier.push_back({ni, nj});
    }
  }
  return Reachability::undecided;
}

}  // namespace csf::planning::detail
