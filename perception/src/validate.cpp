// Checks of every filter parameter: the key path under ball_filter., the value and the rule.
#include <fmt/format.h>

#include <cmath>
#include <string_view>

#include <csf/error.hpp>

#include "checks.hpp"
#include "csf/perception/ball_fusion.hpp"

namespace csf::perception {
namespace {

const detail::Checks checks("ball_filter");

}  // namespace

void BallObservationConfig::validate() const {
  checks.positive("observation.sigma_range", sigma_range);
  checks.positive("observation.sigma_bearing", sigma_bearing);
  checks.positive("observation.sigma_theta", sigma_theta);
  checks.positive("observation.sigma_speed", sigma_speed);
  checks.positive("observation.sigma_turn_rate", sigma_turn_rate);
  checks.positive("observation.min_range", min_range);
}

void BallKalmanConfig::validate() const {
  checks.positive("kalman.deceleration", deceleration);
  checks.non_negative("kalman.sigma_x", sigma_x);
  checks.non_negative("kalman.sigma_y", sigma_y);
  checks.non_negative("kalman.sigma_theta", sigma_theta);
  checks.non_negative("kalman.sigma_speed", sigma_speed);
  checks.non_negative("kalman.sigma_turn_rate", sigma_turn_rate);
}

void MarkovGridConfig::validate() const {
  checks.require(std::isfinite(cell_size) && cell_size >= 0.005 && cell_size <= 1.0,
                 "grid.cell_size", cell_size, "in [0.005, 1] m");
  checks.non_negative("grid.sigma_v", sigma_v);
  checks.require(std::isfinite(kernel_sigmas) && kernel_sigmas >= 1.0 && kernel_sigmas <= 10.0,
                 "grid.kernel_sigmas", kernel_sigmas, "in [1, 10]");
  checks.require(std::isfinite(min_sigma_cells) && min_sigma_cells >= 0.0 && min_sigma_cells <= 1.0,
                 "grid.min_sigma_cells", min_sigma_cells, "in [0, 1]");
  checks.non_negative("grid.floor_rate", floor_rate);
  checks.require(
      std::isfinite(outlier_probability) && outlier_probability >= 0.0 && outlier_probability < 1.0,
      "grid.outlier_probability", outlier_probability, "in [0, 1)");
}

void GlobalBallFilterConfig::validate() const {
  observation.validate();
  kalman.validate();
  grid.validate();
  checks.positive("field_length", field_length);
  checks.positive("field_width", field_width);
  checks.non_negative("margin", margin);
  checks.positive("gate_distance", gate_distance);
  checks.positive("reinit_distance", reinit_distance);
  checks.require(std::isfinite(reinit_radius) && reinit_radius >= 0.0, "reinit_radius",
                 reinit_radius, "a non-negative finite number");
  checks.positive("track_timeout", track_timeout);
  // Keep the grid at a sane size: 10⁷ cells is 80 MB and ~0.1 s per prediction.
  const double cells =
      (field_length + 2 * margin) * (field_width + 2 * margin) / (grid.cell_size * grid.cell_size);
  checks.require(
      cells <= 1e7, "grid.cell_size", grid.cell_size,
      fmt::format("large enough for at most 10^7 cells on the {} × {} m area (it gives {:.0f})",
                  field_length + 2 * margin, field_width + 2 * margin, cells));
}

}  // namespace csf::perception
