// Line segments from a laser scan (paper III-A): points through the mount, runs cut at range
// jumps, iterative end-point split, total-least-squares fits, merging of collinear pieces, and
// the minimum extent that discards robots. See line_extraction.hpp.
#include "csf/perception/line_extraction.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <utility>

#include "checks.hpp"

namespace csf::perception {
namespace {

const detail::Checks checks("line_extraction");

using Points = std::vector<Eigen::Vector2d>;
using Indices = std::vector<std::size_t>;

// The normal form of the total-least-squares line through the points at `indices`: the line
// through the centroid along the principal axis of the scatter matrix.
struct Fit {
  Eigen::Vector2d centroid, direction, normal;
  double max_residual = 0.0;
};

Fit fit_of(const Points& points, const Indices& indices) {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (std::size_t i : indices) m += points[i];
  m /= static_cast<double>(indices.size());
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (std::size_t i : indices) {
    const Eigen::Vector2d d = points[i] - m;
    sxx += d.x() * d.x();
    syy += d.y() * d.y();
    sxy += d.x() * d.y();
  }
  // Angle of the principal axis: the eigenvector of the larger eigenvalue of [[sxx, sxy], [sxy,
  // syy]] (closed form, no iteration, exact for any orientation).
  const double alpha = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  Fit f{m, {std::cos(alpha), std::sin(alpha)}, {-std::sin(alpha), std::cos(alpha)}, 0.0};
  for (std::size_t i : indices) {
    f.max_residual = std::max(f.max_residual, std::abs(f.normal.dot(points[i] - m)));
  }
  return f;
}

double angle_between_lines(const Eigen::Vector2d& d1, const Eigen::Vector2d& d2) {
  return std::acos(std::min(1.0, std::abs(d1.dot(d2))));  // undirected: [0, π/2]
}

// Iterative end-point fit of points[lo..hi] (inclusive): split at the point farthest from the
// chord while it is more than `limit` off. An explicit stack keeps the pieces in beam order.
void split(const Points& points, std::size_t lo, std::size_t hi, double limit,
           std::vector<Indices>& out) {
  std::vector<std::pair<std::size_t, std::size_t>> stack{{lo, hi}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    std::size_t worst = a;
    double worst_distance = 0.0;
    const Eigen::Vector2d chord = points[b] - points[a];
    const double length = chord.norm();
    for (std::size_t k = a + 1; k < b; ++k) {
      const Eigen::Vector2d d = points[k] - points[a];
      const double dist =
          length > 0.0 ? std::abs(chord.x() * d.y() - chord.y() * d.x()) / length : d.norm();
      if (dist > worst_distance) worst_distance = dist, worst = k;
    }
    if (worst_distance > limit) {
      // The second half first on the stack so the first half is taken next: beam order.
      stack.push_back({worst + 1, b});
      stack.push_back({a, worst});
      continue;
    }
    Indices piece(b - a + 1);
    for (std::size_t k = a; k <= b; ++k) piece[k - a] = k;
    out.push_back(std::move(piece));
  }
}

Indices merged(const Indices& x, const Indices& y) {
  Indices out;
  out.reserve(x.size() + y.size());
  std::merge(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(out));
  return out;
}

}  // namespace

void LineExtractionConfig::validate() const {
  checks.positive("max_gap", max_gap);
  checks.positive("split_distance", split_distance);
  checks.require(std::isfinite(merge_angle) && merge_angle > 0.0 && merge_angle < 1.5707963,
                 "merge_angle", merge_angle, "in (0, π/2) rad");
  checks.positive("min_length", min_length);
  checks.require(min_points >= 2, "min_points", min_points, "at least 2");
}

std::vector<Eigen::Vector2d> scan_points(const model::LaserScan& scan) {
  Points out;
  out.reserve(scan.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!(r > 0.0) || !std::isfinite(r) || (scan.max_range > 0.0 && r > scan.max_range)) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    out.push_back((scan.mount * model::Pose2D{r * std::cos(a), r * std::sin(a), 0.0}).position());
  }
  return out;
}

ExtractedLine fit_line(std::vector<Eigen::Vector2d> points) {
  ExtractedLine out;
  if (points.size() < 2) return out;
  Indices all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  const Fit f = fit_of(points, all);
  out.normal = f.normal;
  out.offset = f.normal.dot(f.centroid);
  if (out.offset < 0.0) out.normal = -out.normal, out.offset = -out.offset;  // from the robot
  double sum = 0.0;
  for (const auto& p : points) sum += std::pow(out.normal.dot(p) - out.offset, 2);
  out.rms = std::sqrt(sum / static_cast<double>(points.size()));
  auto project = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(f.centroid + f.direction * f.direction.dot(p - f.centroid));
  };
  out.line.a = project(points.front());
  out.line.b = project(points.back());
  out.line.support = static_cast<int>(points.size());
  out.points = std::move(points);
  return out;
}

std::vector<ExtractedLine> from_scan_lines(const std::vector<ScanLine>& lines) {
  std::vector<ExtractedLine> out;
  out.reserve(lines.size());
  for (const ScanLine& l : lines) {
    ExtractedLine e;
    e.line = l;
    const Eigen::Vector2d d = l.b - l.a;
    if (d.norm() > 0.0) e.normal = Eigen::Vector2d(-d.y(), d.x()).normalized();
    e.offset = e.normal.dot(l.a);
    if (e.offset < 0.0) e.normal = -e.normal, e.offset = -e.offset;
    out.push_back(std::move(e));
  }
  return out;
}

LineExtractor::LineExtractor(const LineExtractionConfig& config) : config_(config) {
  config_.validate();
}

std::vector<ExtractedLine> LineExtractor::extract(const model::LaserScan& scan) const {
  return extract(scan_points(scan));
}

std::vector<ExtractedLine> LineExtractor::extract(
    const std::vector<Eigen::Vector2d>& points) const {
  // Runs at range jumps, then the split.
  std::vector<Indices> pieces;
  std::size_t start = 0;
  for (std::size_t i = 1; i <= points.size(); ++i) {
    if (i == points.size() || (points[i] - points[i - 1]).norm() > config_.max_gap) {
      split(points, start, i - 1, config_.split_distance, pieces);
      start = i;
    }
  }
  // Merge: any two pieces whose lines agree, not only neighbours, so a wall interrupted by a
  // robot's shadow is one line again. Pieces of fewer than 3 points have no reliable direction
  // and could bridge unrelated lines: left out. Each group remembers its longest contiguous piece.
  struct Group {
    Indices indices;
    Fit fit;
    double longest;
  };
  std::vector<Group> groups;
  for (auto& piece : pieces) {
    if (piece.size() < 3) continue;
    const double extent = (points[piece.back()] - points[piece.front()]).norm();
    Fit f = fit_of(points, piece);
    groups.push_back({std::move(piece), f, extent});
  }
  for (bool joined = true; joined;) {
    joined = false;
    for (std::size_t i = 0; i < groups.size() && !joined; ++i) {
      for (std::size_t j = i + 1; j < groups.size() && !joined; ++j) {
        const Fit& fi = groups[i].fit;
        const Fit& fj = groups[j].fit;
        // Cheap tests first: directions, and the other centroid near this line.
        if (angle_between_lines(fi.direction, fj.direction) > config_.merge_angle ||
            std::abs(fi.normal.dot(fj.centroid - fi.centroid)) > config_.split_distance) {
          continue;
        }
        Indices both = merged(groups[i].indices, groups[j].indices);
        const Fit f = fit_of(points, both);
        if (f.max_residual > config_.split_distance ||
            angle_between_lines(f.direction, fi.direction) > config_.merge_angle ||
            angle_between_lines(f.direction, fj.direction) > config_.merge_angle) {
          continue;
        }
        groups[i] = {std::move(both), f, std::max(groups[i].longest, groups[j].longest)};
        groups.erase(groups.begin() + static_cast<std::ptrdiff_t>(j));
        joined = true;
      }
    }
  }
  std::sort(groups.begin(), groups.end(),
            [](const Group& x, const Group& y) { return x.indices.front() < y.indices.front(); });

  std::vector<ExtractedLine> out;
  for (const Group& g : groups) {
    if (static_cast<int>(g.indices.size()) < config_.min_points) continue;
    // The extent that counts is that of the longest contiguous piece: two 0.45 m robot faces that
    // happen to be collinear must not add up to a wall.
    if (g.longest < config_.min_length) continue;
    Points own;
    own.reserve(g.indices.size());
    for (std::size_t i : g.indices) own.push_back(points[i]);
    out.push_back(fit_line(std::move(own)));
  }
  return out;
}

}  // namespace csf::perception
