// The preferred pose: grid search over the playing area minus the margin, local pattern-search
// refinement, persistence, orientation; the reaching tolerances.
#include "csf/fields/preferred_pose.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace csf::fields {
namespace {

using Eigen::Vector2d;

struct Box {
  double x_min, y_min, x_max, y_max;
  bool contains(const Vector2d& p) const {
    return p.x() >= x_min && p.x() <= x_max && p.y() >= y_min && p.y() <= y_max;
  }
  Vector2d clamp(const Vector2d& p) const {
    return {std::clamp(p.x(), x_min, x_max), std::clamp(p.y(), y_min, y_max)};
  }
};

Box search_box(const Area& a) {
  return {-a.length / 2 + a.margin, -a.width / 2 + a.margin, a.length / 2 - a.margin,
          a.width / 2 - a.margin};
}

// Grid points x_min + i·step for i = 0 … n, the last one at most x_max.
int steps(double span, double step) {
  return static_cast<int>(std::floor(span / step + 1e-9));
}

}  // namespace

double target_orientation(const FieldDefinition& definition, const Situation& situation,
                          const Eigen::Vector2d& at) {
  const Vector2d towards = definition.facing == Facing::opponent_goal
                               ? Vector2d(definition.area.opponent_goal() - at)
                               : Vector2d(situation.ball - at);
  if (towards.norm() < 1e-9) return 0.0;  // on the target itself: face the opponent goal
  return std::atan2(towards.y(), towards.x());
}

PreferredPose preferred_pose(const FieldEvaluator& field) {
  const FieldDefinition& def = field.definition();
  const Situation& situation = *field.context().situation;
  const Box box = search_box(def.area);
  const double res = def.search.resolution;
  const int nx = steps(box.x_max - box.x_min, res), ny = steps(box.y_max - box.y_min, res);

  // The grid points, clamped into the box (the last ones could overshoot by rounding).
  std::vector<double> xs, ys;
  for (int ix = 0; ix <= nx; ++ix)
    xs.push_back(std::clamp(box.x_min + ix * res, box.x_min, box.x_max));
  for (int iy = 0; iy <= ny; ++iy)
    ys.push_back(std::clamp(box.y_min + iy * res, box.y_min, box.y_max));
  const std::vector<double> values = field.grid(xs, ys);
  Vector2d best(box.x_min, box.y_min);
  double best_value = -1.0;
  for (std::size_t iy = 0; iy < ys.size(); ++iy) {
    for (std::size_t ix = 0; ix < xs.size(); ++ix) {
      const double v = values[iy * xs.size() + ix];
      if (v > best_value) best_value = v, best = {xs[ix], ys[iy]};
    }
  }
  // Pattern search: the grid's best cell is within a cell of the true optimum if the field is
  // smooth at the grid's scale, so half a cell is the largest step worth trying.
  for (double step = res / 2; step >= def.search.refine_to; step /= 2) {
    bool moved = true;
    while (moved) {
      moved = false;
      for (const auto& d : {Vector2d(1, 0), Vector2d(-1, 0), Vector2d(0, 1), Vector2d(0, -1),
                            Vector2d(1, 1), Vector2d(1, -1), Vector2d(-1, 1), Vector2d(-1, -1)}) {
        const Vector2d p = box.clamp(best + step * d);
        const double v = field(p);
        if (v > best_value + 1e-12) {
          best_value = v, best = p, moved = true;
          break;
        }
      }
    }
  }

  PreferredPose result;
  const Vector2d current = situation.self.position();
  if (box.contains(current)) {
    const double here = field(current);
    if (here + def.persistence.bonus >= best_value) {
      best = current, best_value = here;
      result.kept_current = true;
    }
  }
  result.pose = {best.x(), best.y(), target_orientation(def, situation, best)};
  result.value = best_value;
  return result;
}

RolePoses preferred_poses(const RoleFields& fields, const Situation& situation) {
  return {preferred_pose(FieldEvaluator(fields.active, situation)),
          preferred_pose(FieldEvaluator(fields.strategic, situation)),
          preferred_pose(FieldEvaluator(fields.support, situation))};
}

FieldGrid sample_field(const FieldEvaluator& field, double cell) {
  const Area& a = field.definition().area;
  FieldGrid grid;
  grid.cell = cell;
  grid.x_min = -a.length / 2;
  grid.y_min = -a.width / 2;
  grid.columns = static_cast<int>(std::ceil(a.length / cell - 1e-9));
  grid.rows = static_cast<int>(std::ceil(a.width / cell - 1e-9));
  std::vector<double> xs, ys;
  for (int ix = 0; ix < grid.columns; ++ix) xs.push_back(grid.x_min + (ix + 0.5) * cell);
  for (int iy = 0; iy < grid.rows; ++iy) ys.push_back(grid.y_min + (iy + 0.5) * cell);
  grid.values = field.grid(xs, ys);
  return grid;
}

double required_turning(const model::Pose2D& current, const model::Pose2D& target,
                        double drive_threshold) {
  const Vector2d d = target.position() - current.position();
  const double heading = d.norm() > drive_threshold ? std::atan2(d.y(), d.x()) : target.theta;
  return std::abs(model::normalize_angle(heading - current.theta));
}

ReachTolerance reach_tolerance(const Tolerance& t, const model::Pose2D& current,
                               const model::Pose2D& target) {
  const double turn = required_turning(current, target, t.position_min);
  const double s = std::pow(turn / std::numbers::pi, t.exponent);
  return {t.position_min + (t.position_max - t.position_min) * s,
          t.angle_min + (t.angle_max - t.angle_min) * s};
}

bool reached(const Tolerance& t, const model::Pose2D& current, const model::Pose2D& target) {
  const ReachTolerance r = reach_tolerance(t, current, target);
  return (target.position() - current.position()).norm() <= r.position &&
         std::abs(model::normalize_angle(target.theta - current.theta)) <= r.angle;
}

}  // namespace csf::fields
