#pragma once
// What the referee tests share (referee_test.cpp, referee_ball_test.cpp): a match world, playing
// it with the referee judging, the events of one kind, and robot bodies against rectangles.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <csf/sim/referee.hpp>
#include <csf/sim/world.hpp>

#include "sim/sim_test_support.hpp"

namespace referee_test {

using csf::model::MotionCommand;
using csf::sim::End;
using csf::sim::EventKind;
using csf::sim::Field;
using csf::sim::Rect;
using csf::sim::Referee;
using csf::sim::RefereeConfig;
using csf::sim::RefereeEvent;
using csf::sim::Score;
using csf::sim::Team;
using csf::sim::World;
using csf::sim::WorldConfig;
using sim_test::footprint;
using sim_test::penetration;

// A match world: `own` robots of the own team, then `opponent` robots of the other, lined up
// along the side lines out of each other's way; the ball on the centre spot.
inline WorldConfig match_world(int own, int opponent, Field field = Field::rules_2001()) {
  WorldConfig config;
  config.field = field;
  for (int k = 0; k < own; ++k) {
    config.robots.push_back(
        sim_test::robot_at(("own-" + std::to_string(k)).c_str(), -3.5 + 1.0 * k, -2.0, 0.0));
  }
  for (int k = 0; k < opponent; ++k) {
    auto rc = sim_test::robot_at(("opp-" + std::to_string(k)).c_str(), 3.5 - 1.0 * k, 2.0,
                                 std::numbers::pi);
    rc.team = Team::opponent;
    config.robots.push_back(rc);
  }
  return config;
}

// Steps the world one control cycle at a time and lets the referee judge, for `seconds`.
inline void play(World& world, Referee& referee, double seconds) {
  const double until = world.time() + seconds - 1e-9;
  while (world.time() < until) {
    world.step_cycle();
    referee.observe();
  }
}

inline std::vector<RefereeEvent> of_kind(const Referee& referee, EventKind kind) {
  std::vector<RefereeEvent> out;
  for (const auto& e : referee.events()) {
    if (e.kind == kind) out.push_back(e);
  }
  return out;
}

inline double distance_to_rect(const sim_test::Corners& c, const Eigen::Vector2d& p) {
  // The robot's rectangle from its corners: centre, axes and half extents.
  const Eigen::Vector2d centre = (c[0] + c[2]) / 2;
  const Eigen::Vector2d u = (c[0] - c[1]).normalized(), v = (c[0] - c[3]).normalized();
  const double hl = (c[0] - c[1]).norm() / 2, hw = (c[0] - c[3]).norm() / 2;
  const Eigen::Vector2d d = p - centre;
  return std::hypot(std::max(std::abs(d.dot(u)) - hl, 0.0), std::max(std::abs(d.dot(v)) - hw, 0.0));
}

inline sim_test::Corners body(const World& world, int robot) {
  const auto& rc = world.robot_config(robot);
  return footprint(world.robot(robot).pose, rc.length, rc.width);
}

inline bool body_overlaps(const sim_test::Corners& c, const Rect& r) {
  const sim_test::Corners area = {
      Eigen::Vector2d{r.x_max, r.y_max}, Eigen::Vector2d{r.x_min, r.y_max},
      Eigen::Vector2d{r.x_min, r.y_min}, Eigen::Vector2d{r.x_max, r.y_min}};
  return penetration(c, area) > 0.0;
}

}  // namespace referee_test
