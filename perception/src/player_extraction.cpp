// Paper III-A/III-B: player extraction from a laser scan and differentiation of the extracted
// objects' motion. Also the checks of their parameters.
#include "csf/perception/player_extraction.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <csf/error.hpp>

#include "checks.hpp"

namespace csf::perception {
namespace {

const detail::Checks checks("player_extraction");
const detail::Checks goalkeeper_checks("player_extraction.goalkeeper");
const detail::Checks differentiation_checks("player_extraction.differentiation");

double distance_to_segment(const Eigen::Vector2d& p, const StaticSegment& s) {
  const Eigen::Vector2d d = s.b - s.a;
  const double l2 = d.squaredNorm();
  const double u = l2 > 0.0 ? std::clamp((p - s.a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (s.a + u * d)).norm();
}

// The largest distance between two points, or anything above `limit` once it is exceeded
// (such a cluster is dropped, whatever its width): quadratic in the points, so squared
// distances, one square root.
double cluster_width(const std::vector<Eigen::Vector2d>& points, double limit) {
  const double limit2 = limit * limit;
  double w2 = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      w2 = std::max(w2, (points[i] - points[j]).squaredNorm());
    }
    if (w2 > limit2) break;
  }
  return std::sqrt(w2);
}

}  // namespace

Eigen::Vector2d GoalkeeperArea::offset() const {
  const Eigen::Vector2d n(std::cos(goal_direction), std::sin(goal_direction));
  const Eigen::Vector2d left(-n.y(), n.x());
  return into_goal * n + along_line * left;
}

void PlayerExtractionConfig::validate() const {
  checks.non_negative("static_tolerance", static_tolerance);
  checks.positive("cluster_gap", cluster_gap);
  checks.require(min_points >= 1, "min_points", min_points, "at least 1");
  checks.positive("max_width", max_width);
  checks.non_negative("centre_offset", centre_offset);
  if (goalkeeper) {
    const GoalkeeperArea& g = *goalkeeper;
    for (auto [key, v] :
         {std::pair{"x_min", g.x_min}, std::pair{"y_min", g.y_min}, std::pair{"x_max", g.x_max},
          std::pair{"y_max", g.y_max}, std::pair{"goal_direction", g.goal_direction},
          std::pair{"into_goal", g.into_goal}, std::pair{"along_line", g.along_line}}) {
      goalkeeper_checks.require(std::isfinite(v), key, v, "a finite number");
    }
    goalkeeper_checks.require(g.x_max > g.x_min, "x_max", g.x_max,
                              fmt::format("greater than x_min = {}", g.x_min));
    goalkeeper_checks.require(g.y_max > g.y_min, "y_max", g.y_max,
                              fmt::format("greater than y_min = {}", g.y_min));
  }
}

void ObjectDifferentiatorConfig::validate() const {
  differentiation_checks.require(history >= 2, "history", history, "at least 2");
  differentiation_checks.positive("gate_distance", gate_distance);
  differentiation_checks.non_negative("heading_min_speed", heading_min_speed);
}

// --- PlayerExtractor ---------------------------------------------------------------------------

PlayerExtractor::PlayerExtractor(std::vector<StaticSegment> segments,
                                 std::vector<StaticCircle> circles, PlayerExtractionConfig config)
    : segments_(std::move(segments)), circles_(std::move(circles)), config_(std::move(config)) {
  config_.validate();
  for (std::size_t i = 0; i < circles_.size(); ++i) {
    const double r = circles_[i].radius;
    if (!(std::isfinite(r) && r >= 0.0)) {
      throw Error(ErrorCode::config_invalid,
                  fmt::format("player_extraction: circle {} radius = {} must be a non-negative "
                              "finite number",
                              i, r));
    }
  }
  build_index();
}

void PlayerExtractor::build_index() {
  index_ = {};
  if (segments_.empty() && circles_.empty()) return;
  const double tol = config_.static_tolerance;
  double x_min = std::numeric_limits<double>::infinity(), y_min = x_min;
  double x_max = -x_min, y_max = -x_min;
  const auto grow = [&](const Eigen::Vector2d& p, double r) {
    x_min = std::min(x_min, p.x() - r), x_max = std::max(x_max, p.x() + r);
    y_min = std::min(y_min, p.y() - r), y_max = std::max(y_max, p.y() + r);
  };
  for (const auto& seg : segments_) grow(seg.a, tol), grow(seg.b, tol);
  for (const auto& c : circles_) grow(c.centre, c.radius + tol);
  if (!(std::isfinite(x_min) && std::isfinite(x_max) && std::isfinite(y_min) &&
        std::isfinite(y_max))) {
    return;  // no index: is_static tests every obstacle
  }
  // 0.25 m cells, coarser for a huge extent: at most ~64k cells.
  constexpr double kCell = 0.25;
  constexpr double kMaxCells = 65536.0;
  const double w = x_max - x_min, h = y_max - y_min;
  const double cell = std::max({kCell, std::sqrt(w * h / kMaxCells), 1e-6});
  CellIndex& ix = index_;
  ix.x_min = x_min, ix.y_min = y_min, ix.cell = cell;
  ix.columns = static_cast<int>(std::floor(w / cell)) + 1;
  ix.rows = static_cast<int>(std::floor(h / cell)) + 1;
  // An obstacle belongs to a cell if it can be within the tolerance of some point of it: within
  // tolerance + half the cell's diagonal of its centre (a superset; is_static tests exactly).
  const double reach = tol + cell * std::sqrt(0.5) + 1e-9;
  ix.first.reserve(static_cast<std::size_t>(ix.columns) * ix.rows + 1);
  for (int row = 0; row < ix.rows; ++row) {
    for (int col = 0; col < ix.columns; ++col) {
      ix.first.push_back(static_cast<std::uint32_t>(ix.obstacles.size()));
      const Eigen::Vector2d centre(x_min + (col + 0.5) * cell, y_min + (row + 0.5) * cell);
      for (std::size_t k = 0; k < segments_.size(); ++k) {
        if (distance_to_segment(centre, segments_[k]) <= reach) {
          ix.obstacles.push_back(static_cast<std::uint32_t>(k));
        }
      }
      for (std::size_t k = 0; k < circles_.size(); ++k) {
        if ((centre - circles_[k].centre).norm() - circles_[k].radius <= reach) {
          ix.obstacles.push_back(static_cast<std::uint32_t>(segments_.size() + k));
        }
      }
    }
  }
  ix.first.push_back(static_cast<std::uint32_t>(ix.obstacles.size()));
}

bool PlayerExtractor::is_static(const Eigen::Vector2d& p) const {
  const double tol = config_.static_tolerance;
  const auto near_obstacle = [&](std::size_t k) {
    if (k < segments_.size()) return distance_to_segment(p, segments_[k]) <= tol;
    const StaticCircle& c = circles_[k - segments_.size()];
    return (p - c.centre).norm() - c.radius <= tol;
  };
  const CellIndex& ix = index_;
  if (ix.first.empty()) {
    for (std::size_t k = 0; k < segments_.size() + circles_.size(); ++k) {
      if (near_obstacle(k)) return true;
    }
    return false;
  }
  const double fx = (p.x() - ix.x_min) / ix.cell, fy = (p.y() - ix.y_min) / ix.cell;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < ix.columns && fy < ix.rows)) return false;  // or NaN
  const auto cell =
      static_cast<std::size_t>(static_cast<int>(fy) * ix.columns + static_cast<int>(fx));
  for (std::uint32_t i = ix.first[cell]; i < ix.first[cell + 1]; ++i) {
    if (near_obstacle(ix.obstacles[i])) return true;
  }
  return false;
}

std::vector<model::PlayerPercept> PlayerExtractor::extract_global(
    const model::LaserScan& scan, const model::Pose2D& robot_pose) const {
  const model::Pose2D laser = robot_pose * scan.mount;
  const Eigen::Vector2d origin = laser.position();

  std::vector<std::vector<Eigen::Vector2d>> clusters;
  std::vector<Eigen::Vector2d> current;
  const auto close = [&] {
    if (!current.empty()) clusters.push_back(std::move(current));
    current.clear();
  };
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!(std::isfinite(r) && r > 0.0 && r <= scan.max_range)) continue;
    const double a = laser.theta + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const Eigen::Vector2d p = origin + r * Eigen::Vector2d(std::cos(a), std::sin(a));
    if (is_static(p)) continue;
    if (!current.empty() && (p - current.back()).norm() > config_.cluster_gap) close();
    current.push_back(p);
  }
  close();

  std::vector<model::PlayerPercept> out;
  for (const auto& c : clusters) {
    if (static_cast<int>(c.size()) < config_.min_points) continue;
    const double width = cluster_width(c, config_.max_width);
    if (width > config_.max_width) continue;
    Eigen::Vector2d cog = Eigen::Vector2d::Zero();
    for (const auto& p : c) cog += p;
    cog /= static_cast<double>(c.size());
    Eigen::Vector2d centre;
    if (config_.goalkeeper && config_.goalkeeper->contains(cog)) {
      centre = cog + config_.goalkeeper->offset();
    } else {
      const Eigen::Vector2d sight = cog - origin;
      const double n = sight.norm();
      centre = n > 0.0 ? Eigen::Vector2d(cog + config_.centre_offset / n * sight) : cog;
    }
    out.push_back({.position = centre, .width = width});
  }
  return out;
}

model::PlayerPercepts PlayerExtractor::extract(const model::LaserScan& scan,
                                               const model::Pose2D& robot_pose) const {
  model::PlayerPercepts out;
  out.stamp = scan.stamp;
  for (auto p : extract_global(scan, robot_pose)) {
    p.position = robot_pose.to_local(p.position);
    out.players.push_back(p);
  }
  return out;
}

// --- ObjectDifferentiator ----------------------------------------------------------------------

model::TrackedObject DifferentiatedObject::to_tracked_object() const {
  model::TrackedObject o;
  o.id = id;
  o.stamp = stamp;
  o.state << position.x(), position.y(), heading.value_or(0.0), speed, turn_rate.value_or(0.0);
  return o;
}

ObjectDifferentiator::ObjectDifferentiator(const ObjectDifferentiatorConfig& config)
    : config_(config) {
  config_.validate();
}

std::vector<DifferentiatedObject> ObjectDifferentiator::update(
    const std::vector<Eigen::Vector2d>& positions, TimePoint t) {
  if (last_ && t <= *last_) return {};
  last_ = t;
  const double ts = seconds(t);

  // Greedy nearest-pair association with the previous frame's objects within the gate.
  struct Pair {
    double d;
    std::size_t obs, obj;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    for (std::size_t j = 0; j < objects_.size(); ++j) {
      const double d = (positions[i] - objects_[j].samples.back().p).norm();
      if (d <= config_.gate_distance) pairs.push_back({d, i, j});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.d != b.d ? a.d < b.d : (a.obs != b.obs ? a.obs < b.obs : a.obj < b.obj);
  });
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> match(positions.size(), none);
  std::vector<bool> taken(objects_.size(), false);
  for (const auto& p : pairs) {
    if (match[p.obs] != none || taken[p.obj]) continue;
    match[p.obs] = p.obj;
    taken[p.obj] = true;
  }

  std::vector<Object> next;
  std::vector<DifferentiatedObject> out;
  next.reserve(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    Object o = match[i] != none ? std::move(objects_[match[i]]) : Object{next_id_++, {}, {}, 0.0};
    o.samples.push_back({ts, positions[i]});
    while (static_cast<int>(o.samples.size()) > config_.history) o.samples.pop_front();
    out.push_back(estimate(o, t));
    next.push_back(std::move(o));
  }
  objects_ = std::move(next);
  return out;
}

DifferentiatedObject ObjectDifferentiator::estimate(Object& o, TimePoint t) const {
  DifferentiatedObject e;
  e.id = o.id;
  e.stamp = t;
  e.position = o.samples.back().p;
  e.observations = static_cast<int>(o.samples.size());
  if (o.samples.size() >= 2) {
    // Least-squares slope of x(t) and y(t); times relative to their mean for conditioning.
    double tm = 0.0;
    Eigen::Vector2d pm = Eigen::Vector2d::Zero();
    for (const auto& s : o.samples) {
      tm += s.t;
      pm += s.p;
    }
    const auto n = static_cast<double>(o.samples.size());
    tm /= n;
    pm /= n;
    double stt = 0.0;
    Eigen::Vector2d stp = Eigen::Vector2d::Zero();
    for (const auto& s : o.samples) {
      stt += (s.t - tm) * (s.t - tm);
      stp += (s.t - tm) * (s.p - pm);
    }
    if (stt > 0.0) e.velocity = stp / stt;
  }
  e.speed = e.velocity.norm();
  const double ts = seconds(t);
  if (e.observations >= 2 && e.speed >= config_.heading_min_speed) {
    const double h = std::atan2(e.velocity.y(), e.velocity.x());
    if (o.heading && ts > o.heading_t) {
      e.turn_rate = model::normalize_angle(h - *o.heading) / (ts - o.heading_t);
    }
    e.heading = h;
    o.heading = h;
    o.heading_t = ts;
  } else {
    o.heading.reset();
  }
  return e;
}

}  // namespace csf::perception
