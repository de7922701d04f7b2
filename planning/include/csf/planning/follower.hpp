#pragma once
// Turns a path into velocity commands for a differential drive: pure pursuit of a point a
// lookahead ahead on the path, turning on the spot first when that point is far off the
// heading (a differential drive can, and it keeps the robot on the planned corridor). Speeds
// respect the drive's limits, ramp at its accelerations and brake to stop at the path's end.
#include <csf/model/geometry.hpp>
#include <csf/model/motion.hpp>

#include "csf/planning/polyline.hpp"

namespace csf::planning {

/// The drive's limits; defaults as csf::sim::DriveLimits (a Pioneer-like robot, assumed).
struct DriveLimits {
  double max_speed = 1.0;                 // m/s
  double max_omega = 3.0;                 // rad/s
  double max_acceleration = 1.5;          // m/s²
  double max_angular_acceleration = 6.0;  // rad/s²
};

struct FollowerConfig {
  DriveLimits limits;
  double period_s = 0.1;             // s, between commands ("every 100 msec", paper II-B)
  double lookahead = 0.3;            // m, ahead of the closest path point
  double turn_in_place_angle = 0.8;  // rad, a larger heading error turns on the spot first
  double turn_gain = 3.0;            // 1/s, ω = gain · heading error when turning on the spot
  double goal_tolerance = 0.05;      // m, closer to the path's end is arrived
};

class PathFollower {
 public:
  explicit PathFollower(FollowerConfig config = {});

  /// The command for this period. `speed_scale` in [0, 1] (from path coordination) scales the
  /// translational speed; 0 waits (the robot may still turn on the spot towards its path).
  /// An empty path stops the robot, within the deceleration limits.
  csf::model::MotionCommand step(const csf::model::Pose2D& pose, const Polyline& path,
                                 double speed_scale = 1.0);

  /// Whether the last step found the robot at the path's end.
  bool arrived() const { return arrived_; }
  /// Forget the previous command (the robot was stopped or moved by someone else).
  void reset(const csf::model::MotionCommand& current = {}) { last_ = current; }
  const FollowerConfig& config() const { return config_; }

 private:
  FollowerConfig config_;
  csf::model::MotionCommand last_;
  bool arrived_ = false;
};

}  // namespace csf::planning
