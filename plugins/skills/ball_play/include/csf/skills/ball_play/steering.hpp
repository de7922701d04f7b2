#pragma once
// Driving with the ball between the flippers. The closed flippers hold the ball sideways, but
// nothing holds it in front: the ball rolls out of the mouth when the robot pulls it forwards
// harder than the plate and the flippers' tips can follow — turning (the ball, ball_rest_x in
// front of the centre, is flung outwards at ω² · ball_rest_x; a curve with forward speed v adds
// only a sideways part ω · v, which the outer flipper takes) and braking (the ball keeps
// rolling). BallKeeping bounds the sum of the two. The simulator holds a ball with a pin joint
// and never loses it this way; the bound is the skills' own care, as the real robots needed it
// ("turns and moves the ball carefully", paper V-B).
#include <Eigen/Core>
#include <span>

#include <csf/fields/geometry.hpp>
#include <csf/model/motion.hpp>
#include <csf/sim/field.hpp>
#include <csf/skills/body.hpp>

namespace csf::skills::ball_play {

struct BallKeeping {
  // How hard the ball may be pulled forwards before it leaves the mouth. Assumed (the paper
  // gives no figure): the ball's rolling resistance (a_b = 0.4 m/s²) plus the grip of the
  // flippers' tips.
  double hold_acceleration = 1.5;        // m/s²
  double ball_x = Body{}.ball_rest_x();  // m, the held ball's centre ahead of the body's

  /// The fastest turn that keeps the ball at constant speed: ω² · ball_x = hold_acceleration
  /// (2.1 rad/s with the defaults).
  double max_omega() const;
  /// The forward pull on the ball while executing `command` after `last` for dt seconds.
  double pull(const model::MotionCommand& command, const model::MotionCommand& last,
              double dt) const;
  /// `command` made safe for the ball: braking first (stopping matters more than turning),
  /// then the turn rate whatever pull is left allows.
  model::MotionCommand limit(model::MotionCommand command, const model::MotionCommand& last,
                             double dt) const;
};

/// A proportional turn towards a heading error: ω = clamp(gain · error, ±max_omega).
double turn_rate(double heading_error, double max_omega, double gain = 3.0);

/// How far the way from `origin` along `heading` is free of the border and of the discs, each
/// grown by `inflate`; at most `range`.
double room_ahead(const sim::Field& field, const Eigen::Vector2d& origin, double heading,
                  std::span<const fields::Disc> discs, double inflate, double range);

}  // namespace csf::skills::ball_play
