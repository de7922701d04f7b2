#pragma once
// Configuration of the simulated world: plain data with defaults. Every physical figure says
// where it comes from — the paper (CS Freiburg 2002, sections I–III), the league rules of the
// time, or an assumption where neither gives a number. Validation lives in the World, which
// throws csf::Error(config_invalid) naming the robot or key and the value.
#include <cstdint>
#include <string>
#include <vector>

#include <csf/model/geometry.hpp>

#include "csf/sim/field.hpp"

namespace csf::sim {

/// The ball: "the ball rolls on a straight line and slows down with deceleration a_b" (paper,
/// eq. 10). FIFA size 5: circumference 68–70 cm (radius ≈ 0.11 m), 410–450 g.
struct BallConfig {
  double radius = 0.11;  // m
  double mass = 0.43;    // kg
  // a_b of eq. 10. The paper names it but gives no value; 0.4 m/s² is assumed (a size-5 ball on
  // carpet). With the kick speeds below it makes the strong kick "shoot the ball well over the
  // whole field".
  double deceleration = 0.4;  // m/s²
};

/// How a ball contact behaves. Restitution is the share of the normal speed kept after a
/// rebound; friction (Coulomb) takes tangential speed. "Not quite like a billiard ball."
struct Surface {
  double restitution = 0.6;
  double friction = 0.3;
};

enum class Team : std::uint8_t { own, opponent };
enum class Drive : std::uint8_t {
  differential,     // the modified Pioneer 1: v along the heading and ω; vy is ignored
  omnidirectional,  // some opponents: vx, vy and ω
};

/// Motion limits of the drive. Defaults: a Pioneer 1 "able to move considerably faster" with the
/// Pioneer II controller board (paper II-A); the paper gives no figures, these are assumed.
struct DriveLimits {
  double max_speed = 1.0;                 // m/s, translational (omnidirectional: of the vector)
  double max_omega = 3.0;                 // rad/s
  double max_acceleration = 1.5;          // m/s²
  double max_angular_acceleration = 6.0;  // rad/s²
};

/// The kicking plate: "strained by a wind-screen wiper motor and released by a solenoid. The
/// springs [...] produce a kick that shoots the ball well over the whole field" (paper II-A).
/// The learning experiments used a "strong" and a reduced "normal" kicker (paper V-D). A kick
/// gives the ball this speed along the heading, relative to the robot; with a_b = 0.4 m/s² the
/// strong kick rolls 20 m, the normal one 5 m (d = v²/2a_b).
struct KickerConfig {
  double normal_speed = 2.0;  // m/s (assumed)
  double strong_speed = 4.0;  // m/s (assumed)
  // Re-straining the plate with the wiper motor takes time; a kick commanded sooner is dropped.
  double reload_s = 1.0;  // s (assumed)
};

/// The ball-steering flippers in front of the kicking plate (paper II-A, Fig. 2). Closed
/// (lowered), they hold a ball that is in the mouth: it then moves with the robot. Open (turned
/// upright "to decrease the risk of entanglements") they are out of the way.
struct FlipperConfig {
  double mouth_width = 0.30;  // m, between the flippers' inner faces (> ball diameter)
  double length = 0.15;       // m, how far they reach in front of the plate
  double thickness = 0.02;    // m
  // The ball is "in the mouth" when its centre is at most this far in front of the plate and
  // within the mouth width. A ball rests against the plate at one radius.
  double capture_depth = 0.15;  // m
  // A ball arriving faster than this (relative to the robot) bounces off instead of being held.
  double capture_max_speed = 1.5;  // m/s (assumed)
};

struct RobotConfig {
  std::string name;  // for messages; empty: "robot <index>"
  Team team = Team::own;
  csf::model::Pose2D pose;  // of the body centre
  Drive drive = Drive::differential;
  DriveLimits limits;
  // Footprint: the rules allow at most 2000 cm² (the paper's "2000 mm²" in section I is a typo
  // for cm²); 0.45 m long × 0.42 m wide = 1890 cm², about a Pioneer 1 with its kicker, plus
  // 60 cm² of lowered flippers.
  double length = 0.45;  // m, along the heading, plate included
  double width = 0.42;   // m
  // Pioneer 1 with the SICK LMS200 (4.5 kg), a notebook and the kicker; assumed.
  double mass = 15.0;              // kg
  Surface ball_contact{0.3, 0.3};  // the ball against the robot's bumper and plate
  KickerConfig kicker;
  FlipperConfig flippers;
};

struct WorldConfig {
  Field field;
  // Physics advances in fixed steps; commands arrive once per control period ("all modules are
  // activated every 100 msec", paper II-B). The period must be a whole number of steps.
  double physics_step_s = 0.01;   // s
  double control_period_s = 0.1;  // s
  // Fixed solver iteration counts (Box2D's recommended 8 and 3): part of what makes runs
  // bit-identical.
  int velocity_iterations = 8;
  int position_iterations = 3;
  // Box2D's continuous collision (time of impact) for fast bodies against walls. Off by default:
  // at 10 ms steps the fastest thing, a strong kick, moves 5 cm per step — far less than the
  // 20 cm walls, the ball's 22 cm or a robot's 42 cm — so nothing can tunnel, and the time-of-
  // impact solver would cost about a third of the step. Turn it on for long steps or fast bodies.
  bool continuous_collision = false;
  BallConfig ball;
  Eigen::Vector2d ball_position = Eigen::Vector2d::Zero();  // m, at the start
  Eigen::Vector2d ball_velocity = Eigen::Vector2d::Zero();  // m/s, at the start
  Surface walls;  // ball against walls, goal walls and poles
  // Below this normal approach speed a contact does not rebound (Box2D's default is 1 m/s,
  // which would swallow most rebounds of a rolling ball).
  double restitution_threshold = 0.05;  // m/s
  double robot_friction = 0.3;          // robot against robots and walls (no rebound)
  std::vector<RobotConfig> robots;
};

}  // namespace csf::sim
