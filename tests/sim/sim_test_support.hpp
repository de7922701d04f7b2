#pragma once
// Helpers shared by the simulator tests: worlds with room to roll, footprint geometry.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <csf/sim/world.hpp>

namespace sim_test {

/// A walled field big enough that a strong kick (20 m at the default a_b) never reaches a wall
/// from x = -18. The ball starts out of the way, near the -y side line.
inline csf::sim::WorldConfig open_world(double length = 40.0, double width = 20.0) {
  csf::sim::WorldConfig config;
  config.field.length = length;
  config.field.width = width;
  config.ball_position = {0.0, -width / 2 + 0.5};
  return config;
}

inline csf::sim::RobotConfig robot_at(const char* name, double x, double y, double theta) {
  csf::sim::RobotConfig rc;
  rc.name = name;
  rc.pose = {x, y, theta};
  return rc;
}

/// Where a ball rests against a robot's plate, centred in the mouth (1 cm Box2D skin included).
inline Eigen::Vector2d mouth_spot(const csf::sim::World& world, int robot) {
  const auto& rc = world.robot_config(robot);
  const auto pose = world.robot(robot).pose;
  const double d = rc.length / 2 + world.config().ball.radius + 0.01;
  return {pose.x + d * std::cos(pose.theta), pose.y + d * std::sin(pose.theta)};
}

using Corners = std::array<Eigen::Vector2d, 4>;

inline Corners footprint(const csf::model::Pose2D& pose, double length, double width) {
  Corners out;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const std::array<std::array<double, 2>, 4> local = {{{length / 2, width / 2},
                                                       {-length / 2, width / 2},
                                                       {-length / 2, -width / 2},
                                                       {length / 2, -width / 2}}};
  for (std::size_t i = 0; i < 4; ++i) {
    out[i] = {pose.x + c * local[i][0] - s * local[i][1],
              pose.y + s * local[i][0] + c * local[i][1]};
  }
  return out;
}

/// How deep two convex quadrilaterals interpenetrate (separating-axis test); ≤ 0 if apart.
inline double penetration(const Corners& a, const Corners& b) {
  double depth = std::numeric_limits<double>::infinity();
  for (const Corners* poly : {&a, &b}) {
    for (std::size_t i = 0; i < 4; ++i) {
      const Eigen::Vector2d edge = (*poly)[(i + 1) % 4] - (*poly)[i];
      const Eigen::Vector2d axis = Eigen::Vector2d(-edge.y(), edge.x()).normalized();
      double amin = 1e9, amax = -1e9, bmin = 1e9, bmax = -1e9;
      for (const auto& p : a)
        amin = std::min(amin, p.dot(axis)), amax = std::max(amax, p.dot(axis));
      for (const auto& p : b)
        bmin = std::min(bmin, p.dot(axis)), bmax = std::max(bmax, p.dot(axis));
      depth = std::min(depth, std::min(amax - bmin, bmax - amin));
    }
  }
  return depth;
}

}  // namespace sim_test
