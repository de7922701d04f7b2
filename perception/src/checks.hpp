#pragma once
// Parameter checks shared by the validate() functions of csf::perception: each failure is a
// csf::Error(config_invalid) naming the key path under the component's prefix, the value and the
// rule, e.g. "ball_filter.kalman.deceleration = -1 must be a positive finite number".
#include <fmt/format.h>

#include <cmath>
#include <string_view>

#include <csf/error.hpp>

namespace csf::perception::detail {

class Checks {
 public:
  explicit Checks(std::string_view prefix) : prefix_(prefix) {}

  void require(bool ok, std::string_view key, double value, std::string_view rule) const {
    if (!ok) {
      throw Error(ErrorCode::config_invalid,
                  fmt::format("{}.{} = {} must be {}", prefix_, key, value, rule));
    }
  }
  void positive(std::string_view key, double v) const {
    require(std::isfinite(v) && v > 0.0, key, v, "a positive finite number");
  }
  void non_negative(std::string_view key, double v) const {
    require(std::isfinite(v) && v >= 0.0, key, v, "a non-negative finite number");
  }

 private:
  std::string_view prefix_;
};

}  // namespace csf::perception::detail
