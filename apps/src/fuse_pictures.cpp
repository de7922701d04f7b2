#include "fuse_pictures.hpp"

#include <fmt/format.h>

#include <cmath>
#include <system_error>

#include "csf/error.hpp"
#include "csf/sim/render.hpp"
#include "csf/sim/scenario.hpp"

namespace csf::app {

namespace {

sim::Layer grid_layer(const perception::MarkovGrid& grid) {
  sim::Layer layer;
  layer.name = "grid";
  layer.colour = {1.0, 0.95, 0.2, 0.9};
  layer.heatmap = sim::Heatmap{.x_min = grid.area().x_min,
                               .y_min = grid.area().y_min,
                               .cell = grid.cell_size(),
                               .columns = grid.columns(),
                               .rows = grid.rows(),
                               .values = grid.probabilities(),
                               // 0.25: a cell at 1/10 000 of the peak still shows at 10 %.
                               .gamma = 0.25};
  return layer;
}

sim::Layer sightings_layer(const perception::FusionStep& step, bool fused) {
  sim::Layer layer;
  layer.name = fused ? "fused sightings" : "rejected sightings";
  layer.colour = fused ? sim::Colour{0.0, 0.9, 1.0, 1.0} : sim::Colour{1.0, 0.1, 0.1, 1.0};
  layer.point_radius_m = 0.06;
  layer.line_width_m = 0.015;
  for (const auto& s : step.sightings) {
    if (s.fused != fused) continue;
    layer.points.push_back(s.ball);
    layer.segments.push_back({s.pose.position(), s.ball});  // who saw it
  }
  return layer;
}

}  // namespace

GridPictures::GridPictures(std::filesystem::path directory, double every_s, sim::Field field)
    : directory_(std::move(directory)), every_s_(every_s), field_(std::move(field)) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) {
    throw Error(ErrorCode::io,
                fmt::format("{}: cannot create directory: {}", directory_.string(), ec.message()));
  }
}

void GridPictures::operator()(const perception::FusionStep& step) {
  if (step.t < next_t_) return;
  next_t_ = step.t + every_s_;

  sim::Scene scene;
  scene.field = field_;
  sim::Snapshot state;
  state.t = step.t;
  for (const auto& [robot, pose] : step.reporters) {
    sim::RobotLook look;
    look.name = fmt::format("robot {}", robot);
    scene.robots.push_back(look);
    state.robots.push_back(pose);
  }
  sim::RenderOptions options;
  const auto estimate = step.ball->estimate();
  options.ball = estimate.has_value();
  if (estimate) {
    state.ball.x = estimate->state(0);
    state.ball.y = estimate->state(1);
  }
  options.title = fmt::format("t = {:.1f} s: position probability grid of the ball", step.t);
  const auto file =
      directory_ / fmt::format("grid_{:08d}.png", static_cast<long>(std::lround(step.t * 1000)));
  sim::render_state_png(
      scene, state,
      {grid_layer(step.ball->grid()), sightings_layer(step, true), sightings_layer(step, false)},
      file, options);
  ++written_;
}

}  // namespace csf::app
