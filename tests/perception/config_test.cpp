// Parameter validation: every message names the key, the value and the allowed range.
#include <gtest/gtest.h>

#include <gmock/gmock.h>

#include <functional>
#include <limits>

#include "csf/error.hpp"
#include "csf/perception/ball_fusion.hpp"

namespace csf::perception {
namespace {

using ::testing::HasSubstr;

void expect_invalid(const std::function<void()>& f, const std::string& message) {
  try {
    f();
    ADD_FAILURE() << "no error, expected: " << message;
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
    EXPECT_THAT(e.what(), HasSubstr(message));
  }
}

TEST(PerceptionConfig, DefaultsAreValid) {
  EXPECT_NO_THROW(GlobalBallFilterConfig{}.validate());
  EXPECT_NO_THROW(GlobalBallFilter{});
}

TEST(PerceptionConfig, MessagesNameKeyValueAndRule) {
  GlobalBallFilterConfig c;
  c.gate_distance = -1;
  expect_invalid([&] { c.validate(); },
                 "ball_filter.gate_distance = -1 must be a positive finite number");
  c = {};
  c.kalman.deceleration = 0;
  expect_invalid([&] { c.validate(); },
                 "ball_filter.kalman.deceleration = 0 must be a positive finite number");
  c = {};
  c.grid.cell_size = 2;
  expect_invalid([&] { c.validate(); }, "ball_filter.grid.cell_size = 2 must be in [0.005, 1] m");
  c = {};
  c.grid.outlier_probability = 1;
  expect_invalid([&] { c.validate(); },
                 "ball_filter.grid.outlier_probability = 1 must be in [0, 1)");
  c = {};
  c.observation.sigma_bearing = std::numeric_limits<double>::quiet_NaN();
  expect_invalid([&] { c.validate(); },
                 "ball_filter.observation.sigma_bearing = nan must be a positive finite number");
  c = {};
  c.track_timeout = 0;
  expect_invalid([&] { GlobalBallFilter f(c); }, "ball_filter.track_timeout = 0");
  c = {};
  c.grid.cell_size = 0.005;
  c.field_length = 100;
  c.field_width = 100;
  expect_invalid([&] { c.validate(); }, "ball_filter.grid.cell_size = 0.005 must be large enough");
  MarkovGridConfig g;
  g.kernel_sigmas = 0.5;
  expect_invalid([&] { MarkovGrid m(GridArea{}, g); },
                 "ball_filter.grid.kernel_sigmas = 0.5 must be in [1, 10]");
  BallKalmanConfig k;
  k.sigma_speed = -0.1;
  expect_invalid([&] { BallKalman f(k); },
                 "ball_filter.kalman.sigma_speed = -0.1 must be a non-negative finite number");
}

}  // namespace
}  // namespace csf::perception
