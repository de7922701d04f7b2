#pragma once
// The controller the six goalkeeper tactics share: it keeps a differential-drive keeper on its
// line in front of the goal and moves it along the line to the y a tactic asks for.
//
// The keeper's heading stays parallel to the goal line (its sensors look into the field from
// the side, csf::sim::kGoalkeeperMount), so it moves along the line by driving forwards or
// backwards, without turning. It turns only
//  - to a tactic's own heading once it stands at the target y (the corner, the ball search),
//    and back to the line heading before it drives again;
//  - slightly (at most max_lateral_angle) while driving, to steer back onto the line when it
//    has drifted off it;
//  - to go straight back to the line when it is more than recover_enter off it (started
//    elsewhere, pushed), driving forwards or backwards, whichever needs the smaller turn.
// Commands respect speed and acceleration limits; an unusable pose or target brakes.
//
//   csf::goalkeeper::LineKeeper keeper(config);              // configure()
//   keeper.reset(current_command);                           // start()
//   ctx.write<MotionCommand>() = keeper.step(pose, {y, heading}, dt);   // tick()
#include <optional>

#include <csf/model/geometry.hpp>
#include <csf/model/motion.hpp>

namespace csf::goalkeeper {

struct KeeperLimits {
  double max_speed = 1.0;                 // m/s
  double max_acceleration = 1.5;          // m/s²
  double max_omega = 3.0;                 // rad/s
  double max_angular_acceleration = 6.0;  // rad/s²
};

struct LineKeeperConfig {
  KeeperLimits limits;
  double line_x = 0.0;        // m, the line the keeper's centre keeps to
  double line_heading = 0.0;  // rad, the heading along it (csf::goalkeeper::line_heading())
  double y_limit = 1.0;       // m, targets are clamped to [−y_limit, y_limit]
  // Speed and turn rate follow a braking curve that stops at the target within braking_share
  // of the deceleration limits (a margin for the 100 ms steps) and ends as gain × what is left.
  double speed_gain = 5.0;  // 1/s, near the target: speed along the line per metre still to go
  double turn_gain = 5.0;   // 1/s, near the heading: turn rate per radian still to turn
  double braking_share = 0.8;
  double lateral_gain = 3.0;        // rad/m: steering angle ≈ atan(gain · distance off the line)
  double max_lateral_angle = 0.25;  // rad (14°), the most it steers off the line heading
  // rad (20°): drives only this close to the travel heading (line heading plus steering), and
  // the slower the farther off it, so that turning back to the line from a sweep or the corner
  // hardly moves it off the line.
  double drive_angle = 0.35;
  // m: closer than this to the target y it has arrived ... and farther than leave_tolerance it
  // counts as on its way again. Arrived, it keeps a tactic's heading (the corner, the search),
  // and turned that far it does not drive: with 0.10 a target moved 6-9 cm left it standing.
  // Without a tactic heading it follows the target either way.
  double arrive_tolerance = 0.02;
  double leave_tolerance = 0.04;
  double heading_tolerance = 0.05;  // rad: a tactic's heading counts as reached ...
  double settled_speed = 0.05;      // m/s: ... once the keeper drives slower than this ...
  double settled_turn_rate = 0.2;   // rad/s: ... and turns slower than this
  double recover_enter = 0.12;      // m off the line: go straight back to it ...
  double recover_exit = 0.04;       // m: ... until this close

  /// Throws csf::Error(parameter_range) for a non-positive limit or gain, or tolerances out of
  /// order.
  void validate() const;
};

/// What a tactic asks for: a y on the keeper's line and, once there, a heading (none: the line
/// heading).
struct KeeperTarget {
  double y = 0.0;
  std::optional<double> heading;
};

class LineKeeper {
 public:
  explicit LineKeeper(LineKeeperConfig config);

  /// The command for the next `dt` seconds (> 0) from `pose` towards `target`.
  model::MotionCommand step(const model::Pose2D& pose, const KeeperTarget& target, double dt);
  /// A stop within the deceleration limits (e.g. the keeper is not localised).
  model::MotionCommand brake(double dt);

  /// Forget the state; `current` is what the robot is doing now (its speeds).
  void reset(const model::MotionCommand& current = {});

  /// Whether the last step found the keeper at the target y and heading, and its command nearly
  /// stopped (so that a tactic moving on to its next heading does not overshoot this one).
  bool at_target() const { return at_target_; }
  /// Whether the keeper is driving straight back to its line (it was too far off it).
  bool recovering() const { return recovering_; }
  const LineKeeperConfig& config() const { return config_; }

 private:
  // The speeds wanted now, before the acceleration ramps.
  struct Wish {
    double v = 0.0;
    double omega = 0.0;
  };
  Wish along_line(const model::Pose2D& pose, double y, const std::optional<double>& heading);
  Wish back_to_line(const model::Pose2D& pose, double y) const;
  double speed_for(double distance) const;
  double turn_towards(double heading, double current) const;
  model::MotionCommand command(const Wish& wish, double dt);

  LineKeeperConfig config_;
  model::MotionCommand last_;
  bool arrived_ = false;  // at the target y (with hysteresis)
  bool at_target_ = false;
  bool recovering_ = false;
};

}  // namespace csf::goalkeeper
