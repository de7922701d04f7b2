#pragma once
// Raw sensor data, as sensor plugins deliver it (from the simulator or from hardware).
#include <cstdint>
#include <numbers>
#include <vector>

#include "csf/model/geometry.hpp"
#include "csf/time.hpp"

namespace csf::model {

/// A laser range finder scan (SICK LMS200: 361 beams over 180°). Beam i points at
/// angle_min + i * angle_increment in the sensor frame; a range of 0 means no echo.
struct LaserScan {
  TimePoint stamp{};
  Pose2D mount;                                     // sensor pose in the robot frame
  double angle_min = -std::numbers::pi / 2;         // rad
  double angle_increment = std::numbers::pi / 360;  // rad
  double max_range = 8.0;                           // m
  std::vector<float> ranges;                        // m
};

/// The ball as the vision pipeline reports it, relative to the robot: heading accurate, range
/// noisy (eq. 7 of the paper gives the variance growing with range).
struct BallPercept {
  TimePoint stamp{};
  bool seen = false;
  double heading = 0.0;           // rad, robot frame
  double range = 0.0;             // m
  double range_variance = 0.0;    // m²
  double heading_variance = 0.0;  // rad²
};

/// The goals as the camera sees them (colour-labelled blobs of the goal's inside, like the
/// ball): the bearing of the goal's centre in the robot frame. Which goal is which comes from its
/// colour — what a laser cannot tell (the field is point-symmetric for it).
enum class GoalColour : std::uint8_t { yellow, blue };
struct GoalSighting {
  GoalColour colour = GoalColour::yellow;
  double bearing = 0.0;           // rad, robot frame, to the centre of the goal line
  double bearing_variance = 0.0;  // rad²
};
struct GoalPercept {
  TimePoint stamp{};
  std::vector<GoalSighting> goals;  // the goals in view (0, 1 or 2)
};

/// Objects extracted from a scan, in the robot frame (centres of gravity of point clusters).
struct PlayerPercept {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m, robot frame
  double width = 0.0;                                  // m, extent of the cluster
};
struct PlayerPercepts {
  TimePoint stamp{};
  std::vector<PlayerPercept> players;
};

/// Dead reckoning from the wheel encoders: the integrated pose in the odometry frame (drifts)
/// and the measured velocity.
struct Odometry {
  TimePoint stamp{};
  Pose2D pose;
  Velocity2D velocity;
};

}  // namespace csf::model

CSF_REPRESENTATION(csf::model::LaserScan, "csf.model.LaserScan");
CSF_REPRESENTATION(csf::model::BallPercept, "csf.model.BallPercept");
CSF_REPRESENTATION(csf::model::GoalPercept, "csf.model.GoalPercept");
CSF_REPRESENTATION(csf::model::PlayerPercepts, "csf.model.PlayerPercepts");
CSF_REPRESENTATION(csf::model::Odometry, "csf.model.Odometry");
