// The laser range finder: analytic ray casting against walls, goal walls, poles and robot
// bodies (never the ball), with Gaussian range noise.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sensor_internal.hpp"

namespace csf::sim::sensor_detail {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
// How far beyond its end points a face still counts as hit (rays through a shared corner).
constexpr double kEdgeSlack = 1e-9;

// atan2 to within 1e-5 rad (Abramowitz and Stegun 4.4.49 after reduction to [0, 1]): several
// times cheaper than std::atan2, and far finer than a beam (0.0087 rad; a scan of the maximum
// 100000 beams over 2π still has 6e-5 rad). The beam ranges it selects are padded by a beam on
// each side and every hit is checked exactly, so the approximation never changes a range.
double fast_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = std::max(ax, ay), lo = std::min(ax, ay);
  if (hi == 0.0) return 0.0;
  const double z = lo / hi, z2 = z * z;
  double a =
      z * (0.9998660 + z2 * (-0.3302995 + z2 * (0.1801410 + z2 * (-0.0851330 + z2 * 0.0208351))));
  if (ay > ax) a = std::numbers::pi / 2 - a;
  if (x < 0.0) a = std::numbers::pi - a;
  return y < 0.0 ? -a : a;
}

// Into [0, 2π). The angles here lie within a few turns; the branches are cheaper than floor().
double wrap_2pi(double a) {
  if (a < -2 * kTwoPi || a >= 2 * kTwoPi) a -= kTwoPi * std::floor(a / kTwoPi);
  if (a < 0.0) a += kTwoPi;
  if (a < 0.0) a += kTwoPi;
  if (a >= kTwoPi) a -= kTwoPi;
  if (a >= kTwoPi) a -= kTwoPi;
  return a >= kTwoPi || a < 0.0 ? 0.0 : a;
}

}  // namespace

LaserModel::LaserModel(const World& world, const LaserConfig& config) : config_(config) {
  const Field& field = world.config().field;
  for (const Rect& r : field.wall_blocks()) {
    walls_.push_back({Eigen::Vector2d{r.x_max, r.y_max}, Eigen::Vector2d{r.x_min, r.y_max},
                      Eigen::Vector2d{r.x_min, r.y_min}, Eigen::Vector2d{r.x_max, r.y_min}});
  }
  for (const Pole& p : field.poles()) poles_.push_back({p.centre.x(), p.centre.y(), p.radius});
  const auto n = static_cast<std::size_t>(config_.beams);
  inc_ = config_.fov / (config_.beams - 1);
  local_cos_.resize(n);
  local_sin_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = -config_.fov / 2 + static_cast<double>(i) * inc_;
    local_cos_[i] = std::cos(a);
    local_sin_[i] = std::sin(a);
  }
  dir_x_.resize(n);
  dir_y_.resize(n);
  best_.resize(n);
}

void LaserModel::reset(const csf::model::Pose2D& origin) {
  ox_ = origin.x;
  oy_ = origin.y;
  heading_ = origin.theta;
  const double c = std::cos(heading_), s = std::sin(heading_);
  hx_ = c;
  hy_ = s;
  const std::size_t n = best_.size();
  for (std::size_t i = 0; i < n; ++i) {
    dir_x_[i] = c * local_cos_[i] - s * local_sin_[i];
    dir_y_[i] = s * local_cos_[i] + c * local_sin_[i];
    best_[i] = kInf;
  }
}

double LaserModel::relative_angle(double gx, double gy) const {
  return wrap_2pi(fast_atan2(gy, gx) - heading_ + config_.fov / 2);
}

template <class Range>
void LaserModel::for_beams(double lo, double span, Range&& range) {
  const int last = config_.beams - 1;
  for (double off : {0.0, -kTwoPi, kTwoPi}) {
    const double l = lo + off, h = lo + span + off;
    if (h < -inc_ || l > config_.fov + inc_) continue;
    // Truncation instead of ceil/floor: at worst one more padding beam.
    const int i0 = std::max(0, static_cast<int>(l / inc_) - 1);
    const int i1 = std::min(last, static_cast<int>(h / inc_) + 1);
    if (i0 <= i1) range(static_cast<std::size_t>(i0), static_cast<std::size_t>(i1) + 1);
  }
}

void LaserModel::add_polygon(const Eigen::Vector2d* corners, int n) {
  // Only faces turned towards the origin can be hit first; each covers the beams between its
  // corners' directions.
  const double max2 = config_.max_range * config_.max_range;
  const bool half_plane = config_.fov <= std::numbers::pi;
  const double hx = hx_, hy = hy_;
  double wx[8], wy[8], angle[8];
  bool behind = true;
  for (int k = 0; k < n; ++k) {
    wx[k] = corners[k].x() - ox_;
    wy[k] = corners[k].y() - oy_;
    angle[k] = -1.0;  // not computed yet
    if (wx[k] * hx + wy[k] * hy >= 0.0) behind = false;
  }
  if (half_plane && behind) return;  // every beam points into the half plane ahead
  auto angle_of = [&](int k) {
    if (angle[k] < 0.0) angle[k] = relative_angle(wx[k], wy[k]);
    return angle[k];
  };
  for (int k = 0; k < n; ++k) {
    const int k1 = k + 1 == n ? 0 : k + 1;
    const double ex = corners[k1].x() - corners[k].x(), ey = corners[k1].y() - corners[k].y();
    const double t_num = wx[k] * ey - wy[k] * ex;  // cross(w, e) < 0: the face looks at us
    if (t_num >= 0.0) continue;
    if (t_num * t_num > max2 * (ex * ex + ey * ey)) continue;  // its line is out of range
    // Seen from the origin the face runs clockwise from corner k to corner k1.
    double span = wrap_2pi(angle_of(k) - angle_of(k1));
    if (span > std::numbers::pi) span = 0.0;  // rounding at a grazing face; padding covers it
    const double px = wx[k], py = wy[k];
    const double* dir_x = dir_x_.data();
    const double* dir_y = dir_y_.data();
    double* best = best_.data();
    for_beams(angle_of(k1), span, [&](std::size_t begin, std::size_t end) {
      // t = cross(w, e) / cross(d, e) and s = cross(w, d) / cross(d, e). With cross(w, e) < 0
      // a hit (t > 0) needs cross(d, e) < 0, and s in [0, 1] then reads
      // denom <= s_num <= 0 (with a little slack). Branch-free, so that it vectorises.
      for (std::size_t i = begin; i < end; ++i) {
        const double dx = dir_x[i], dy = dir_y[i];
        const double denom = dx * ey - dy * ex;
        const double s_num = px * dy - py * dx;
        const double t = t_num / denom;
        const bool hit = denom < 0.0 && s_num <= -kEdgeSlack * denom &&
                         s_num >= (1.0 + kEdgeSlack) * denom && t < best[i];
        best[i] = hit ? t : best[i];
      }
    });
  }
}

void LaserModel::add_circle(const Circle& c) {
  const double wx = c.cx - ox_, wy = c.cy - oy_;
  const double d2 = wx * wx + wy * wy, r2 = c.r * c.r;
  if (d2 <= r2) return;  // the origin is inside: no echo from it
  if (config_.fov <= std::numbers::pi && wx * hx_ + wy * hy_ < -c.r) {
    return;  // wholly behind
  }
  const double d = std::sqrt(d2);
  if (d - c.r > config_.max_range) return;
  const double half = std::asin(c.r / d);
  const double centre = relative_angle(wx, wy);
  const double c2 = d2 - r2;
  const double* dir_x = dir_x_.data();
  const double* dir_y = dir_y_.data();
  double* best = best_.data();
  for_beams(wrap_2pi(centre - half), 2.0 * half, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const double b = dir_x[i] * wx + dir_y[i] * wy;
      const double disc = b * b - c2;
      if (b <= 0.0 || disc < 0.0) continue;
      const double t = b - std::sqrt(disc);
      if (t > 0.0 && t < best[i]) best[i] = t;
    }
  });
}

csf::model::LaserScan LaserModel::scan(const World& world, int robot,
                                       const csf::model::Pose2D& mount, Rng& rng, TimePoint now) {
  const csf::model::Pose2D pose = world.robot(robot).pose;
  csf::model::Pose2D origin = pose * mount;
  origin.theta = csf::model::normalize_angle(origin.theta);
  reset(origin);
  for (const auto& w : walls_) add_polygon(w.data(), 4);
  for (const Circle& c : poles_) add_circle(c);
  for (int j = 0; j < world.robot_count(); ++j) {
    if (j == robot) continue;  // its own body: the laser looks out over it
    const RobotConfig& rc = world.robot_config(j);
    const Body b = body_of(world.robot(j).pose, rc.length, rc.width);
    add_polygon(b.corners.data(), 4);
  }

  csf::model::LaserScan out;
  out.stamp = now;
  out.mount = mount;
  out.angle_min = -config_.fov / 2;
  out.angle_increment = inc_;
  out.max_range = config_.max_range;
  out.ranges.resize(best_.size());
  const double sigma = config_.range_sigma, max_range = config_.max_range;
  const std::size_t n = best_.size();
  float* ranges = out.ranges.data();
  if (sigma > 0.0) {
    Rng local = rng;  // a local copy keeps the generator's state in registers
    for (std::size_t i = 0; i < n; ++i) {
      // One draw per beam whatever it hits, so a beam's noise does not depend on the others.
      const double noise = sigma * local.normal();
      const double t = best_[i];
      ranges[i] = t > max_range ? 0.0f : static_cast<float>(std::clamp(t + noise, 0.0, max_range));
    }
    rng = local;
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      ranges[i] = best_[i] > max_range ? 0.0f : static_cast<float>(best_[i]);
    }
  }
  return out;
}

}  // namespace csf::sim::sensor_detail
