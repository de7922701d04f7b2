// Paper III-A, the 2002 extension: candidate lines from the gaps between neighbouring poles.
// The steps are those of the header's comment, one function each.
#include "csf/perception/pole_lines.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include <csf/error.hpp>

#include "checks.hpp"

namespace csf::perception {
namespace {

const detail::Checks checks("pole_lines");

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Into [-π, π].
double wrap(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

// One echo, robot frame.
struct Echo {
  bool valid = false;
  double range = 0.0;
  double bearing = 0.0;  // from the laser's position, robot frame
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
};

std::vector<Echo> echoes_of(const model::LaserScan& scan) {
  const Eigen::Vector2d origin = scan.mount.position();
  std::vector<Echo> out(scan.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!(std::isfinite(r) && r > 0.0 && r <= scan.max_range)) continue;
    Echo& e = out[i];
    e.valid = true;
    e.range = r;
    e.bearing = scan.mount.theta + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    e.point = origin + r * Eigen::Vector2d(std::cos(e.bearing), std::sin(e.bearing));
  }
  return out;
}

// Step 2: runs [first, last] of beams with echoes, consecutive points within the gap.
struct Run {
  std::size_t first = 0, last = 0;
};

std::vector<Run> clusters_of(const std::vector<Echo>& echoes, double gap) {
  std::vector<Run> out;
  std::optional<Run> current;
  for (std::size_t i = 0; i < echoes.size(); ++i) {
    if (!echoes[i].valid) {
      if (current) out.push_back(*current);
      current.reset();
      continue;
    }
    if (current && (echoes[i].point - echoes[current->last].point).norm() > gap) {
      out.push_back(*current);
      current.reset();
    }
    if (!current) current = Run{i, i};
    current->last = i;
  }
  if (current) out.push_back(*current);
  return out;
}

// Step 3: whether a run is narrow enough for a pole (largest pairwise distance, stopping early).
bool narrow(const std::vector<Echo>& echoes, const Run& run, double max_width) {
  if ((echoes[run.first].point - echoes[run.last].point).norm() > max_width) return false;
  for (std::size_t i = run.first; i <= run.last; ++i) {
    for (std::size_t j = i + 1; j <= run.last; ++j) {
      if ((echoes[i].point - echoes[j].point).norm() > max_width) return false;
    }
  }
  return true;
}

// Step 3: an echo on a neighbouring beam nearer than the run's nearest point hides part of it,
// and so may the edge of the field of view.
bool cut(const std::vector<Echo>& echoes, const Run& run) {
  if (run.first == 0 || run.last + 1 == echoes.size()) return true;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = run.first; i <= run.last; ++i) nearest = std::min(nearest, echoes[i].range);
  const auto hides = [&](std::size_t i) { return echoes[i].valid && echoes[i].range < nearest; };
  return hides(run.first - 1) || hides(run.last + 1);
}

// Step 3: the distance of a circle's centre at bearing beta from its hit points, each pushed back
// along its beam to the centre.
double centre_distance(const std::vector<Echo>& echoes, const Run& run, double beta,
                       double radius) {
  double sum = 0.0;
  for (std::size_t i = run.first; i <= run.last; ++i) {
    const double d = echoes[i].bearing - beta;
    const double along = echoes[i].range * std::cos(d), side = echoes[i].range * std::sin(d);
    sum += along + std::sqrt(std::max(0.0, radius * radius - side * side));
  }
  return sum / static_cast<double>(run.last - run.first + 1);
}

// Step 3: the pole's centre from its hit points. The bearing is searched in the interval the
// beams that hit and the two that missed leave for it; in it, the bearing whose circle predicts
// the measured ranges best wins (a hit near the silhouette's edge is up to a radius farther
// than one near its middle, which tells where the middle is).
Eigen::Vector2d pole_centre(const std::vector<Echo>& echoes, const Run& run,
                            const Eigen::Vector2d& origin, double radius, double increment) {
  const double first = echoes[run.first].bearing, last = echoes[run.last].bearing;
  const double mean_bearing = (first + last) / 2;
  const double d0 = centre_distance(echoes, run, mean_bearing, radius);
  const double half = std::asin(std::min(1.0, radius / std::max(d0, radius)));
  const double lo = std::max(last - half, first - increment + half);
  const double hi = std::min(first + half, last + increment - half);
  if (!(hi > lo) || radius == 0.0) {
    return origin + d0 * Eigen::Vector2d(std::cos(mean_bearing), std::sin(mean_bearing));
  }
  constexpr int kSteps = 8;
  double best_beta = mean_bearing, best_distance = d0;
  double best_error = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= kSteps; ++k) {
    const double beta = lo + (hi - lo) * k / kSteps;
    const double dist = centre_distance(echoes, run, beta, radius);
    double error = 0.0;
    for (std::size_t i = run.first; i <= run.last; ++i) {
      const double d = echoes[i].bearing - beta;
      const double side = dist * std::sin(d);
      const double predicted =
          dist * std::cos(d) - std::sqrt(std::max(0.0, radius * radius - side * side));
      error += (echoes[i].range - predicted) * (echoes[i].range - predicted);
    }
    // Ties (one point, symmetric hits) go to the middle of the interval.
    const double middle = std::abs(beta - (lo + hi) / 2);
    if (error < best_error - 1e-12 ||
        (error <= best_error + 1e-12 && middle < std::abs(best_beta - (lo + hi) / 2))) {
      best_error = error;
      best_beta = beta;
      best_distance = dist;
    }
  }
  return origin + best_distance * Eigen::Vector2d(std::cos(best_beta), std::sin(best_beta));
}

// Sums over a set of points, from which their total-least-squares line follows.
struct Moments {
  double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0;

  void add(const Eigen::Vector2d& p, double w = 1.0) {
    n += w;
    sx += w * p.x();
    sy += w * p.y();
    sxx += w * p.x() * p.x();
    sxy += w * p.x() * p.y();
    syy += w * p.y() * p.y();
  }
  Moments operator+(const Moments& o) const {
    return {n + o.n, sx + o.sx, sy + o.sy, sxx + o.sxx, sxy + o.sxy, syy + o.syy};
  }
};

// A total-least-squares line: centroid and unit direction (the scatter's principal axis, in
// closed form: no trigonometry in the merging loop).
struct Fit {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
};

Fit fit_of(const Moments& m) {
  Fit f;
  f.centroid = {m.sx / m.n, m.sy / m.n};
  const double cxx = m.sxx / m.n - f.centroid.x() * f.centroid.x();
  const double cxy = m.sxy / m.n - f.centroid.x() * f.centroid.y();
  const double cyy = m.syy / m.n - f.centroid.y() * f.centroid.y();
  const double half = (cxx - cyy) / 2;
  const double lambda = (cxx + cyy) / 2 + std::sqrt(half * half + cxy * cxy);
  // Two forms of the same eigenvector; the longer one is the better conditioned.
  const Eigen::Vector2d u(lambda - cyy, cxy), v(cxy, lambda - cxx);
  const Eigen::Vector2d d = u.squaredNorm() >= v.squaredNorm() ? u : v;
  if (d.squaredNorm() > 0.0) f.direction = d.normalized();
  return f;
}

// Step 5: pole centres grouped on one indefinite line.
struct Group {
  std::vector<int> poles;  // indices into the centres, sorted, unique
  int virtual_lines = 0;
  Moments moments;
  Fit fit;
  bool alive = true;
};

class Merger {
 public:
  Merger(const std::vector<Eigen::Vector2d>& centres, const PoleLineConfig& c)
      : centres_(centres),
        max_distance_(c.merge_distance),
        cos_angle_(std::cos(c.merge_angle)),
        cos_twice_angle_(std::cos(2.0 * c.merge_angle)) {}

  std::vector<Group> run(const std::vector<std::pair<int, int>>& pairs) {
    for (auto [i, j] : pairs) {
      Group g;
      g.poles = {i, j};
      g.virtual_lines = 1;
      g.moments.add(at(i));
      g.moments.add(at(j));
      g.fit = fit_of(g.moments);
      groups_.push_back(std::move(g));
    }
    const std::size_t n = groups_.size();
    cost_.assign(n * n, kNever);
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = a + 1; b < n; ++b) cost_[a * n + b] = merge_cost(a, b);
    }
    row_best_.assign(n, 0);
    row_min_.assign(n, kNever);
    for (std::size_t a = 0; a < n; ++a) refresh_row(a);
    for (;;) {
      std::size_t best = 0;
      for (std::size_t a = 1; a < n; ++a) {
        if (row_min_[a] < row_min_[best]) best = a;
      }
      if (n == 0 || !(row_min_[best] < kNever)) break;
      merge(best, row_best_[best]);
    }
    std::vector<Group> out;
    for (Group& g : groups_) {
      if (g.alive) out.push_back(std::move(g));
    }
    // Scan order of their first pole, for an output that reads like the scan.
    std::sort(out.begin(), out.end(),
              [](const Group& x, const Group& y) { return x.poles.front() < y.poles.front(); });
    return out;
  }

 private:
  static constexpr double kNever = std::numeric_limits<double>::infinity();

  const Eigen::Vector2d& at(int k) const { return centres_[static_cast<std::size_t>(k)]; }

  // The largest distance of a centre of a ∪ b from their common line, or kNever if they do not
  // qualify for merging.
  double merge_cost(std::size_t a, std::size_t b) const {
    const Group& ga = groups_[a];
    const Group& gb = groups_[b];
    if (!ga.alive || !gb.alive) return kNever;
    // Cheap rejection first: the sides of the field differ by 90°.
    if (std::abs(ga.fit.direction.dot(gb.fit.direction)) < cos_twice_angle_) return kNever;
    // The union's moments: both sums less the shared centres counted twice.
    Moments m = ga.moments + gb.moments;
    for (std::size_t i = 0, j = 0; i < ga.poles.size() && j < gb.poles.size();) {
      if (ga.poles[i] < gb.poles[j]) {
        ++i;
      } else if (gb.poles[j] < ga.poles[i]) {
        ++j;
      } else {
        m.add(at(ga.poles[i]), -1.0);
        ++i;
        ++j;
      }
    }
    const Fit f = fit_of(m);
    if (std::abs(ga.fit.direction.dot(f.direction)) < cos_angle_ ||
        std::abs(gb.fit.direction.dot(f.direction)) < cos_angle_) {
      return kNever;
    }
    const Eigen::Vector2d normal(-f.direction.y(), f.direction.x());
    double worst = 0.0;
    for (const Group* g : {&ga, &gb}) {
      for (int k : g->poles) {
        worst = std::max(worst, std::abs((at(k) - f.centroid).dot(normal)));
        if (worst > max_distance_) return kNever;
      }
    }
    return worst;
  }

  void merge(std::size_t a, std::size_t b) {
    Group& ga = groups_[a];
    Group& gb = groups_[b];
    std::vector<int> poles;
    std::set_union(ga.poles.begin(), ga.poles.end(), gb.poles.begin(), gb.poles.end(),
                   std::back_inserter(poles));
    ga.poles = std::move(poles);
    ga.moments = {};
    for (int k : ga.poles) ga.moments.add(at(k));
    ga.fit = fit_of(ga.moments);
    ga.virtual_lines += gb.virtual_lines;
    gb.alive = false;
    // Costs change in row and column a (the merged group) and b (gone); the row minima follow.
    const std::size_t n = groups_.size();
    for (std::size_t k = 0; k < n; ++k) {
      cost_[std::min(k, b) * n + std::max(k, b)] = kNever;
      if (k != a) cost_[std::min(k, a) * n + std::max(k, a)] = merge_cost(k, a);
    }
    refresh_row(a);
    refresh_row(b);
    for (std::size_t k = 0; k < std::max(a, b); ++k) {
      if (row_best_[k] == a || row_best_[k] == b) {
        refresh_row(k);
      } else if (k < a) {
        const double c = cost_[k * n + a];
        if (c < row_min_[k] || (c == row_min_[k] && a < row_best_[k])) {
          row_min_[k] = c;
          row_best_[k] = a;
        }
      }
    }
  }

  // The cheapest merge of group a with a later group b > a.
  void refresh_row(std::size_t a) {
    const std::size_t n = groups_.size();
    row_min_[a] = kNever;
    row_best_[a] = a;
    for (std::size_t b = a + 1; b < n; ++b) {
      if (cost_[a * n + b] < row_min_[a]) {
        row_min_[a] = cost_[a * n + b];
        row_best_[a] = b;
      }
    }
  }

  const std::vector<Eigen::Vector2d>& centres_;
  double max_distance_, cos_angle_, cos_twice_angle_;
  std::vector<Group> groups_;
  std::vector<double> cost_;           // n × n, upper triangle: merge_cost(a, b) for a < b
  std::vector<std::size_t> row_best_;  // per row a: the b of its cheapest merge
  std::vector<double> row_min_;        // and its cost
};

// Step 5: the candidate line of a group, a before b counter-clockwise from the laser.
ScanLine candidate_of(const Group& g, const std::vector<Eigen::Vector2d>& centres,
                      const Eigen::Vector2d& origin) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int k : g.poles) {
    const double t = (centres[static_cast<std::size_t>(k)] - g.fit.centroid).dot(g.fit.direction);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  ScanLine line;
  line.a = g.fit.centroid + lo * g.fit.direction;
  line.b = g.fit.centroid + hi * g.fit.direction;
  if (cross(line.a - origin, line.b - origin) < 0.0) std::swap(line.a, line.b);
  line.support = g.virtual_lines;
  return line;
}

// Step 6: the bearings a line's ends are seen at, lo <= hi (a before b counter-clockwise).
struct Interval {
  double lo = 0.0, hi = 0.0;
};

Interval interval_of(const ScanLine& l, const Eigen::Vector2d& origin) {
  const Eigen::Vector2d da = l.a - origin, db = l.b - origin;
  const double lo = std::atan2(da.y(), da.x());
  return {lo, lo + std::max(0.0, wrap(std::atan2(db.y(), db.x()) - lo))};
}

// Distance from the origin along the ray at `bearing` to the indefinite line of l; infinite if
// the ray runs parallel to it or away from it.
double distance_along(const ScanLine& l, const Eigen::Vector2d& origin, double bearing) {
  const Eigen::Vector2d d(std::cos(bearing), std::sin(bearing));
  const Eigen::Vector2d u = l.b - l.a;
  const double den = cross(d, u);
  if (std::abs(den) < 1e-12 * u.norm()) return std::numeric_limits<double>::infinity();
  const double t = cross(l.a - origin, u) / den;
  return t > 0.0 ? t : std::numeric_limits<double>::infinity();
}

// Whether `near` covers `far`: their intervals overlap by more than the tolerance, and along the
// bisector of the overlap `near` is nearer to the laser.
bool covers(const ScanLine& near, const ScanLine& far, const Eigen::Vector2d& origin,
            double tolerance) {
  Interval n = interval_of(near, origin);
  const Interval f = interval_of(far, origin);
  const double shift = 2.0 * std::numbers::pi *
                       std::round(((f.lo + f.hi) - (n.lo + n.hi)) / (4.0 * std::numbers::pi));
  n.lo += shift;
  n.hi += shift;
  const double lo = std::max(n.lo, f.lo), hi = std::min(n.hi, f.hi);
  if (hi - lo <= tolerance) return false;
  const double bisector = (lo + hi) / 2;
  return distance_along(near, origin, bisector) < distance_along(far, origin, bisector);
}

}  // namespace

void PoleLineConfig::validate() const {
  checks.positive("pole_spacing", pole_spacing);
  checks.non_negative("spacing_tolerance", spacing_tolerance);
  checks.require(spacing_tolerance < pole_spacing / 2, "spacing_tolerance", spacing_tolerance,
                 fmt::format("less than half of pole_spacing = {}", pole_spacing));
  checks.non_negative("pole_radius", pole_radius);
  checks.require(pole_radius < pole_spacing / 2, "pole_radius", pole_radius,
                 fmt::format("less than half of pole_spacing = {}", pole_spacing));
  checks.positive("cluster_gap", cluster_gap);
  checks.positive("max_cluster_width", max_cluster_width);
  checks.positive("merge_distance", merge_distance);
  checks.require(
      std::isfinite(merge_angle) && merge_angle > 0.0 && merge_angle < std::numbers::pi / 4,
      "merge_angle", merge_angle, "in (0, π/4) rad");
  checks.non_negative("min_length", min_length);
  checks.require(min_virtual_lines >= 1, "min_virtual_lines", min_virtual_lines, "at least 1");
  checks.require(std::isfinite(cover_tolerance) && cover_tolerance >= 0.0 &&
                     cover_tolerance < std::numbers::pi,
                 "cover_tolerance", cover_tolerance, "in [0, π) rad");
}

PoleLineExtractor::PoleLineExtractor(const PoleLineConfig& config) : config_(config) {
  config_.validate();
}

PoleLines PoleLineExtractor::extract(const model::LaserScan& scan) const {
  const PoleLineConfig& c = config_;
  const Eigen::Vector2d origin = scan.mount.position();
  PoleLines out;

  // Steps 1–3.
  const std::vector<Echo> echoes = echoes_of(scan);
  for (const Run& run : clusters_of(echoes, c.cluster_gap)) {
    if (!narrow(echoes, run, c.max_cluster_width) || cut(echoes, run)) continue;
    out.clusters.push_back(pole_centre(echoes, run, origin, c.pole_radius, scan.angle_increment));
  }

  // Step 4.
  std::vector<std::pair<int, int>> pairs;
  const int n = static_cast<int>(out.clusters.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const Eigen::Vector2d& p = out.clusters[static_cast<std::size_t>(i)];
      const Eigen::Vector2d& q = out.clusters[static_cast<std::size_t>(j)];
      if (std::abs((q - p).norm() - c.pole_spacing) > c.spacing_tolerance) continue;
      pairs.emplace_back(i, j);
      out.virtual_lines.push_back({p, q, 1});
    }
  }

  // Steps 5–6.
  std::vector<ScanLine> qualified;
  for (const Group& g : Merger(out.clusters, c).run(pairs)) {
    const ScanLine line = candidate_of(g, out.clusters, origin);
    const bool enough = line.length() >= c.min_length && line.support >= c.min_virtual_lines;
    (enough ? qualified : out.filtered).push_back(line);
  }
  for (std::size_t i = 0; i < qualified.size(); ++i) {
    bool covered = false;
    for (std::size_t j = 0; j < qualified.size() && !covered; ++j) {
      covered = j != i && covers(qualified[j], qualified[i], origin, c.cover_tolerance);
    }
    (covered ? out.filtered : out.matched).push_back(qualified[i]);
  }
  return out;
}

}  // namespace csf::perception
