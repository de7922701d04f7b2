// GetBall (paper V-B): "if close to the ball a player approaches the ball in a reactive manner
// to get it precisely between the flippers while still avoiding obstacles". No planner: every
// cycle steers at the ball, around robots near the way (approach_steering.hpp), slows down near
// it, and closes the flippers once the ball is in the mouth, then holds still
// (docs/skills_approach.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <csf/skills/body.hpp>
#include <csf/skills/field_scene.hpp>
#include <csf/skills/skill_parameters.hpp>
#include <vector>

#include "approach_steering.hpp"

namespace {

using csf::model::Flippers;
using csf::model::MotionCommand;

class GetBall final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("GetBall", csf::ComponentKind::skill);
    csf::skills::declare_field_parameter(spec);
    return spec.summary("Approaches the ball reactively until it is between the flippers")
        .parameter(csf::ParameterSpec::real("approach_speed", 0.6, "m/s",
                                            "translational speed far from the ball")
                       .range(0.1, 1.5))
        .parameter(csf::ParameterSpec::real("avoid_distance", 0.5, "m",
                                            "gap to another robot below which the approach "
                                            "bends around it")
                       .range(0.0, 2.0))
        .requires_<csf::model::WorldModel>()
        .provides<MotionCommand>();
  }

  void configure(const csf::Parameters& p) override {
    field_ = csf::skills::field_of(p);
    steering_.approach_speed = p.real("approach_speed");
    steering_.avoid_distance = p.real("avoid_distance");
  }

  void start(csf::Context&) override {
    last_ = {};
    holding_ = false;
  }

  void tick(csf::Context& context) override {
    const auto& world = context.read<csf::model::WorldModel>();
    MotionCommand command;
    if (!world.ball) {
      // Nothing to approach: stand (SearchBall is the network's skill for a lost ball).
      holding_ = false;
    } else {
      const csf::model::Pose2D pose = world.self.pose();
      const Eigen::Vector2d ball = world.ball->track.position();
      // A held ball may sit a little deeper or wider than a ball coming in: keep holding it.
      const double tolerance = holding_ ? kHoldTolerance : 0.0;
      holding_ = csf::skills::ball_in_mouth(steering_.body, pose, ball, tolerance);
      if (holding_) {
        command.flippers = Flippers::closed;
      } else {
        command = csf::skills::get_ball::steer(steering_, pose, ball, other_robots(world));
        if (keepers_ball(pose, ball, command)) command.v = keepers_ball_speed(pose);
      }
    }
    last_ = within_acceleration(command, std::chrono::duration<double>(context.period()).count());
    context.write<MotionCommand>() = last_;
  }

 private:
  static constexpr double kHoldTolerance = 0.03;          // m
  static constexpr double kLookAhead = 0.2;               // s, of driving on before the edge
  static constexpr double kBackOutSpeed = 0.2;            // m/s, out of the area for its ball
  static constexpr double kMaxAcceleration = 1.5;         // m/s², the drive's (csf::sim)
  static constexpr double kMaxAngularAcceleration = 6.0;  // rad/s²

  // A ball in the own penalty area is the keeper's: a field player from outside waits at the
  // area's edge (its circle kOwnPenaltyAreaGap clear of the front, as GoToPos and GoToBall keep
  // out) instead of following the ball in, where opponents pushed players deeper in until the
  // 10 seconds were over (match logs). It still turns to the ball. One already in the area
  // (its centre) gets the ball out.
  bool keepers_ball(const csf::model::Pose2D& pose, const Eigen::Vector2d& ball,
                    const MotionCommand& command) const {
    const csf::sim::Rect area = field_.penalty_area(csf::sim::End::own);
    if (command.v <= 0.0 || !area.contains(ball) || area.contains(pose.position())) return false;
    const csf::sim::Rect keep_out = csf::skills::own_keep_out_area(field_);
    const Eigen::Vector2d next =
        pose.position() +
        kLookAhead * command.v * Eigen::Vector2d(std::cos(pose.theta), std::sin(pose.theta));
    return keep_out.contains(next, steering_.body.radius());
  }

  // Waiting for the keeper's ball: standing, or backing out while any part of the body (its
  // circle) is in the area. Turning to the ball at the edge swings the corners in, and a push
  // moves it in; standing there it broke the 10-second rule (match logs: 6 s still, 5 mm in).
  // It faces the ball, which is in the area, so backing takes it out.
  double keepers_ball_speed(const csf::model::Pose2D& pose) const {
    const csf::sim::Rect area = field_.penalty_area(csf::sim::End::own);
    return area.contains(pose.position(), steering_.body.radius()) ? -kBackOutSpeed : 0.0;
  }

  static std::vector<Eigen::Vector2d> other_robots(const csf::model::WorldModel& world) {
    std::vector<Eigen::Vector2d> robots;
    for (const auto& o : world.opponents) robots.push_back(o.track.position());
    for (const auto& t : world.teammates) robots.push_back(t.track.position());
    return robots;
  }

  // The command the drive can follow from the last one: a reactive law jumps, a robot does not.
  // Stopping with the ball held is the exception: it must not roll on past the mouth.
  MotionCommand within_acceleration(MotionCommand command, double period) const {
    if (command.flippers == Flippers::closed) return command;
    const double dv = kMaxAcceleration * period;
    const double dw = kMaxAngularAcceleration * period;
    command.v = std::clamp(command.v, last_.v - dv, last_.v + dv);
    command.omega = std::clamp(command.omega, last_.omega - dw, last_.omega + dw);
    return command;
  }

  csf::skills::get_ball::SteeringConfig steering_;
  csf::sim::Field field_;
  MotionCommand last_;
  bool holding_ = false;
};

}  // namespace

CSF_PLUGIN("csf_skill_get_ball", "0.1.0");
CSF_COMPONENT(GetBall);
