// The likelihood-field beam model: a grid of exact distances to the static obstacles, filled
// obstacle by obstacle over the window each can influence (within max_distance of it), so the
// cost is the obstacles' area of influence, not grid cells × obstacles.
#include "csf/perception/likelihood_field.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <csf/error.hpp>

#include "checks.hpp"

namespace csf::perception {
namespace {

double segment_distance(const StaticSegment& s, double x, double y) {
  const double dx = s.b.x() - s.a.x(), dy = s.b.y() - s.a.y();
  const double px = x - s.a.x(), py = y - s.a.y();
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? (px * dx + py * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = px - t * dx, ey = py - t * dy;
  return std::sqrt(ex * ex + ey * ey);
}

double circle_distance(const StaticCircle& c, double x, double y) {
  return std::abs(std::hypot(x - c.centre.x(), y - c.centre.y()) - c.radius);
}

bool finite(const Eigen::Vector2d& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

// Bounding box of one obstacle's surface.
struct Box {
  double x_min, y_min, x_max, y_max;
};
Box box_of(const StaticSegment& s) {
  return {std::min(s.a.x(), s.b.x()), std::min(s.a.y(), s.b.y()), std::max(s.a.x(), s.b.x()),
          std::max(s.a.y(), s.b.y())};
}
Box box_of(const StaticCircle& c) {
  return {c.centre.x() - c.radius, c.centre.y() - c.radius, c.centre.x() + c.radius,
          c.centre.y() + c.radius};
}

}  // namespace

void LikelihoodFieldConfig::validate() const {
  const detail::Checks c("likelihood_field");
  c.positive("resolution", resolution);
  c.positive("max_distance", max_distance);
  c.require(max_distance >= resolution, "max_distance", max_distance,
            fmt::format("at least likelihood_field.resolution = {}", resolution));
  c.positive("sigma_hit", sigma_hit);
  c.non_negative("z_hit", z_hit);
  c.non_negative("z_rand", z_rand);
  c.require(z_rand > 0.0 || z_hit > 0.0, "z_rand", z_rand,
            "positive when likelihood_field.z_hit is 0");
  c.positive("max_range", max_range);
  c.positive("sigma_behind", sigma_behind);
  c.non_negative("behind_tolerance", behind_tolerance);
}

LikelihoodField::LikelihoodField(const std::vector<StaticSegment>& segments,
                                 const std::vector<StaticCircle>& circles,
                                 LikelihoodFieldConfig config, MapSpace space)
    : segments_(segments), circles_(circles), space_(std::move(space)), config_(config) {
  config_.validate();
  const auto check = [](const std::vector<MapRect>& rects, const char* kind) {
    for (std::size_t i = 0; i < rects.size(); ++i) {
      const auto& r = rects[i];
      const bool ok = std::isfinite(r.x_min) && std::isfinite(r.y_min) && std::isfinite(r.x_max) &&
                      std::isfinite(r.y_max) && r.x_max >= r.x_min && r.y_max >= r.y_min;
      if (!ok) {
        throw Error(ErrorCode::config_invalid,
                    fmt::format("likelihood_field: {} region {} = [{}, {}] × [{}, {}] is not a "
                                "finite rectangle with min <= max",
                                kind, i, r.x_min, r.x_max, r.y_min, r.y_max));
      }
    }
  };
  check(space_.free, "free");
  check(space_.solid, "solid");
  if (segments_.empty() && circles_.empty()) {
    throw Error(ErrorCode::config_invalid, "likelihood_field: the map has no obstacles");
  }
  Box all{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  const auto grow = [&all](const Box& b) {
    all = {std::min(all.x_min, b.x_min), std::min(all.y_min, b.y_min), std::max(all.x_max, b.x_max),
           std::max(all.y_max, b.y_max)};
  };
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    if (!finite(segments_[i].a) || !finite(segments_[i].b)) {
      throw Error(ErrorCode::config_invalid,
                  fmt::format("likelihood_field: segment {} has a non-finite end", i));
    }
    grow(box_of(segments_[i]));
  }
  for (std::size_t i = 0; i < circles_.size(); ++i) {
    const auto& c = circles_[i];
    if (!finite(c.centre) || !std::isfinite(c.radius) || c.radius < 0.0) {
      throw Error(ErrorCode::config_invalid,
                  fmt::format("likelihood_field: circle {} has radius {} or a non-finite centre", i,
                              c.radius));
    }
    grow(box_of(c));
  }

  const double res = config_.resolution, reach = config_.max_distance;
  inv_resolution_ = 1.0 / res;
  x0_ = all.x_min - reach;
  y0_ = all.y_min - reach;
  const double columns = std::ceil((all.x_max + reach - x0_) * inv_resolution_) + 1.0;
  const double rows = std::ceil((all.y_max + reach - y0_) * inv_resolution_) + 1.0;
  if (columns * rows > 5e7) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("likelihood_field.resolution = {} gives {} × {} cells; at most 50 "
                            "million are allowed",
                            res, columns, rows));
  }
  columns_ = static_cast<int>(columns);
  rows_ = static_cast<int>(rows);
  distances_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_),
                    static_cast<float>(reach));

  // Each obstacle lowers the nodes within `reach` of its bounding box.
  const auto fill = [&](const Box& b, const auto& dist) {
    const int i0 = std::max(0, static_cast<int>(std::floor((b.x_min - reach - x0_) / res)));
    const int i1 =
        std::min(columns_ - 1, static_cast<int>(std::ceil((b.x_max + reach - x0_) / res)));
    const int j0 = std::max(0, static_cast<int>(std::floor((b.y_min - reach - y0_) / res)));
    const int j1 = std::min(rows_ - 1, static_cast<int>(std::ceil((b.y_max + reach - y0_) / res)));
    for (int j = j0; j <= j1; ++j) {
      const double y = y0_ + res * j;
      float* row = distances_.data() + static_cast<std::size_t>(j) * columns_;
      for (int i = i0; i <= i1; ++i) {
        const auto d = static_cast<float>(dist(x0_ + res * i, y));
        if (d < row[i]) row[i] = d;
      }
    }
  };
  for (const auto& s : segments_) {
    fill(box_of(s), [&s](double x, double y) { return segment_distance(s, x, y); });
  }
  for (const auto& c : circles_) {
    fill(box_of(c), [&c](double x, double y) { return circle_distance(c, x, y); });
  }

  if (!space_.free.empty() || !space_.solid.empty()) {
    // Which nodes lie behind a surface (behind_surface() for every node, but each solid region
    // and circle visits only the nodes of its own box: the 2002 hall has dozens of poles).
    const auto cols = static_cast<std::size_t>(columns_);
    std::vector<char> behind(distances_.size(), 0);
    if (!space_.free.empty()) {
      for (int j = 0; j < rows_; ++j) {
        for (int i = 0; i < columns_; ++i) {
          const double x = x0_ + res * i, y = y0_ + res * j;
          behind[static_cast<std::size_t>(j) * cols + static_cast<std::size_t>(i)] =
              std::none_of(space_.free.begin(), space_.free.end(),
                           [x, y](const MapRect& r) { return r.contains(x, y); });
        }
      }
    }
    const auto mark = [&](const Box& b, const auto& inside) {
      const int i0 = std::max(0, static_cast<int>(std::floor((b.x_min - x0_) / res)));
      const int i1 = std::min(columns_ - 1, static_cast<int>(std::ceil((b.x_max - x0_) / res)));
      const int j0 = std::max(0, static_cast<int>(std::floor((b.y_min - y0_) / res)));
      const int j1 = std::min(rows_ - 1, static_cast<int>(std::ceil((b.y_max - y0_) / res)));
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
          if (inside(x0_ + res * i, y0_ + res * j)) {
            behind[static_cast<std::size_t>(j) * cols + static_cast<std::size_t>(i)] = 1;
          }
        }
      }
    };
    for (const auto& r : space_.solid) {
      mark({r.x_min, r.y_min, r.x_max, r.y_max},
           [&r](double x, double y) { return r.contains(x, y); });
    }
    for (const auto& c : circles_) {
      mark(box_of(c), [&c](double x, double y) {
        return std::hypot(x - c.centre.x(), y - c.centre.y()) < c.radius;
      });
    }
    for (std::size_t k = 0; k < distances_.size(); ++k) {
      if (behind[k]) distances_[k] = static_cast<float>(behind_distance(distances_[k]));
    }
  }

  hit_norm_ = config_.z_hit / (std::sqrt(2.0 * std::numbers::pi) * config_.sigma_hit);
  hit_exponent_ = -0.5 / (config_.sigma_hit * config_.sigma_hit);
  rand_density_ = config_.z_rand / config_.max_range;
  constexpr double kStep = 0.0005;  // m
  inv_table_step_ = 1.0 / kStep;
  const auto entries = static_cast<std::size_t>(std::ceil(reach / kStep)) + 2;
  table_.resize(entries);
  log_table_.resize(entries);
  for (std::size_t k = 0; k < entries; ++k) {
    const double p =
        std::max(likelihood_of_distance(std::min(reach, kStep * static_cast<double>(k))), 1e-300);
    table_[k] = p;
    log_table_[k] = std::log(p);
  }
}

double LikelihoodField::distance(double x, double y) const {
  const double fx = (x - x0_) * inv_resolution_, fy = (y - y0_) * inv_resolution_;
  // Outside the grid (or NaN): at least max_distance from every obstacle.
  if (!(fx >= 0.0 && fy >= 0.0 && fx < columns_ - 1 && fy < rows_ - 1)) return config_.max_distance;
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const double u = fx - i, v = fy - j;
  const float* p = distances_.data() + static_cast<std::size_t>(j) * columns_ + i;
  const double bottom = p[0] + u * (p[1] - p[0]);
  const double top = p[columns_] + u * (p[columns_ + 1] - p[columns_]);
  return bottom + v * (top - bottom);
}

double LikelihoodField::exact_distance(const Eigen::Vector2d& p) const {
  double best = config_.max_distance;
  for (const auto& s : segments_) best = std::min(best, segment_distance(s, p.x(), p.y()));
  for (const auto& c : circles_) best = std::min(best, circle_distance(c, p.x(), p.y()));
  if (behind_surface(p.x(), p.y())) {
    best = behind_distance(best);
  }
  return best;
}

double LikelihoodField::behind_distance(double d) const {
  const double tolerance = config_.behind_tolerance;
  if (d <= tolerance) return d;
  return std::min(config_.max_distance,
                  tolerance + (d - tolerance) * config_.sigma_hit / config_.sigma_behind);
}

double LikelihoodField::likelihood_of_distance(double d) const {
  return hit_norm_ * std::exp(hit_exponent_ * d * d) + rand_density_;
}

bool LikelihoodField::behind_surface(double x, double y) const {
  if (space_.free.empty() && space_.solid.empty()) return false;
  const auto in = [x, y](const MapRect& r) { return r.contains(x, y); };
  if (!space_.free.empty() && std::none_of(space_.free.begin(), space_.free.end(), in)) return true;
  if (std::any_of(space_.solid.begin(), space_.solid.end(), in)) return true;
  return std::any_of(circles_.begin(), circles_.end(), [x, y](const StaticCircle& c) {
    return std::hypot(x - c.centre.x(), y - c.centre.y()) < c.radius;
  });
}

}  // namespace csf::perception
