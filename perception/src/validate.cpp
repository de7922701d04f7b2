// Checks of every filter parameter: the key path under ball_filter., the value and the rule.
#include <fmt/format.h>

#include <cmath>
#include <string_view>

#include <csf/error.hpp>

#include "csf/perception/ball_fusion.hpp"

namespace csf::perception {
namespace {

void require(bool ok, std::string_view key, double value, std::string_view rule) {
  if (!ok) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("ball_filter.{} = {} must be {}", key, value, rule));
  }
}
void positive(std::string_view key, double v) {
  require(std::isfinite(v) && v > 0.0, key, v, "a positive finite number");
}
void non_negative(std::string_view key, double v) {
  require(std::isfinite(v) && v >= 0.0, key, v, "a non-negative finite number");
}

}  // namespace

void BallObservationConfig::validate() const {
  positive("observation.sigma_range", sigma_range);
  positive("observation.sigma_bearing", sigma_bearing);
  positive("observation.sigma_theta", sigma_theta);
  positive("observation.sigma_speed", sigma_speed);
  positive("observation.sigma_turn_rate", sigma_turn_rate);
  positive("observation.min_range", min_range);
}

void BallKalmanConfig::validate() const {
  positive("kalman.deceleration", deceleration);
  non_negative("kalman.sigma_x", sigma_x);
  non_negative("kalman.sigma_y", sigma_y);
  non_negative("kalman.sigma_theta", sigma_theta);
  non_negative("kalman.sigma_speed", sigma_speed);
  non_negative("kalman.sigma_turn_rate", sigma_turn_rate);
}

void MarkovGridConfig::validate() const {
  require(std::isfinite(cell_size) && cell_size >= 0.005 && cell_size <= 1.0, "grid.cell_size",
          cell_size, "in [0.005, 1] m");
  non_negative("grid.sigma_v", sigma_v);
  require(std::isfinite(kernel_sigmas) && kernel_sigmas >= 1.0 && kernel_sigmas <= 10.0,
          "grid.kernel_sigmas", kernel_sigmas, "in [1, 10]");
  require(std::isfinite(min_sigma_cells) && min_sigma_cells >= 0.0 && min_sigma_cells <= 1.0,
          "grid.min_sigma_cells", min_sigma_cells, "in [0, 1]");
  non_negative("grid.floor_rate", floor_rate);
  require(
      std::isfinite(outlier_probability) && outlier_probability >= 0.0 && outlier_probability < 1.0,
      "grid.outlier_probability", outlier_probability, "in [0, 1)");
}

void GlobalBallFilterConfig::validate() const {
  observation.validate();
  kalman.validate();
  grid.validate();
  positive("field_length", field_length);
  positive("field_width", field_width);
  non_negative("margin", margin);
  positive("gate_distance", gate_distance);
  positive("reinit_distance", reinit_distance);
  require(std::isfinite(reinit_radius) && reinit_radius >= 0.0, "reinit_radius", reinit_radius,
          "a non-negative finite number");
  positive("track_timeout", track_timeout);
  // Keep the grid at a sane size: 10⁷ cells is 80 MB and ~0.1 s per prediction.
  const double cells =
      (field_length + 2 * margin) * (field_width + 2 * margin) / (grid.cell_size * grid.cell_size);
  require(cells <= 1e7, "grid.cell_size", grid.cell_size,
          fmt::format("large enough for at most 10^7 cells on the {} × {} m area (it gives {:.0f})",
                      field_length + 2 * margin, field_width + 2 * margin, cells));
}

}  // namespace csf::perception
