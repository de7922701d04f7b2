#include "csf/planning/coordination.hpp"

#include <algorithm>
#include <cmath>

namespace csf::planning {

int priority(csf::model::Role role) {
  using csf::model::Role;
  switch (role) {
    case Role::goalkeeper:
      return 4;
    case Role::active:
      return 3;
    case Role::strategic:
      return 2;
    case Role::support:
      return 1;
    case Role::none:
      break;
  }
  return 0;
}

bool outranks(const SharedPath& a, const SharedPath& b) {
  const int pa = priority(a.role), pb = priority(b.role);
  return pa != pb ? pa > pb : a.robot < b.robot;
}

Eigen::Vector2d position_at(const SharedPath& path, double scale, double t) {
  return point_at(path.waypoints, std::max(0.0, path.speed * scale * t));
}

std::optional<double> first_conflict(const SharedPath& own, double own_scale,
                                     const SharedPath& other, const CoordinationConfig& config) {
  if (own.waypoints.empty() || other.waypoints.empty()) return std::nullopt;
  const double separation = 2.0 * config.robot_radius + config.safety_margin;
  const int steps = static_cast<int>(std::ceil(config.horizon_s / config.time_step_s));
  for (int k = 0; k <= steps; ++k) {
    const double t = std::min(k * config.time_step_s, config.horizon_s);
    if ((position_at(own, own_scale, t) - position_at(other, 1.0, t)).norm() < separation) return t;
  }
  return std::nullopt;
}

CoordinationAdvice coordinate(const SharedPath& own, std::span<const SharedPath> teammates,
                              const CoordinationConfig& config) {
  // The earliest conflict with any teammate that outranks `own`, and with whom.
  struct Conflict {
    double t;
    std::uint32_t robot;
  };
  const auto earliest = [&](double scale) -> std::optional<Conflict> {
    std::optional<Conflict> first;
    for (const SharedPath& mate : teammates) {
      if (mate.robot == own.robot || !outranks(mate, own)) continue;
      if (const auto t = first_conflict(own, scale, mate, config); t && (!first || *t < first->t))
        first = Conflict{*t, mate.robot};
    }
    return first;
  };

  CoordinationAdvice advice;
  const auto at_full = earliest(1.0);
  if (!at_full) return advice;
  advice.conflict_in_s = at_full->t;
  advice.yield_to = at_full->robot;

  double best_scale = 1.0, best_t = at_full->t;
  for (const double scale : config.speed_scales) {
    const auto c = earliest(scale);
    if (!c) {
      advice.speed_scale = scale;
      return advice;
    }
    if (c->t > best_t) {
      best_t = c->t;
      best_scale = scale;
    }
  }
  advice.speed_scale = best_scale;
  return advice;
}

}  // namespace csf::planning
