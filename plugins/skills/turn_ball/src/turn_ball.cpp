// TurnBall (paper V-B): "once in ball possession, a player turns and moves the ball carefully
// until facing in a direction which allows for an attack". With the flippers closed, the robot
// turns towards the opponent goal's centre on a curve — a bounded turn rate with some forward
// speed, scaled down as the way ahead of the ball closes — and every command is limited so the
// ball is not pulled out of the mouth (ball_play::BallKeeping). A turn of more than 90 degrees
// keeps the direction it started with; it starts the way that sweeps the ball past nothing
// (docs/skills_ball.md).
#include <algorithm>
#include <cmath>
#include <numbers>

#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <csf/skills/ball_play/aiming.hpp>
#include <csf/skills/ball_play/situation.hpp>
#include <csf/skills/ball_play/steering.hpp>
#include <csf/skills/body.hpp>
#include <csf/skills/skill_parameters.hpp>

namespace {

namespace bp = csf::skills::ball_play;
using csf::ParameterSpec;
using csf::model::MotionCommand;

// The way ahead of the ball is full speed from this much room on, a stop below kStopRoom.
constexpr double kStopRoom = 0.1;  // m
constexpr double kFullRoom = 0.5;  // m
// A sweep of the ball through less room than this, 45 degrees into the turn, is avoided.
constexpr double kSweepRoom = 0.45;  // m

class TurnBall final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("TurnBall", csf::ComponentKind::skill);
    spec.summary("Turns with the ball held until facing the opponent goal");
    csf::skills::declare_field_parameter(spec);
    spec.parameter(ParameterSpec::real("max_omega", 1.5, "rad/s", "turn rate with the ball")
                       .range(0.1, 3.0))
        .parameter(ParameterSpec::real("forward_speed", 0.25, "m/s",
                                       "speed kept while turning (a curve, not a spin)")
                       .range(0.0, 0.6))
        .parameter(ParameterSpec::real("heading_tolerance", 0.1, "rad",
                                       "facing the goal when this close to its bearing")
                       .range(0.01, 0.5));
    return spec.requires_<csf::model::WorldModel>().provides<MotionCommand>();
  }

  void configure(const csf::Parameters& p) override {
    field_ = csf::skills::field_of(p);
    max_omega_ = p.real("max_omega");
    forward_speed_ = p.real("forward_speed");
    tolerance_ = p.real("heading_tolerance");
  }

  void start(csf::Context& context) override {
    last_ = bp::current_motion(context.read<csf::model::WorldModel>());
    direction_ = 0;
  }

  void tick(csf::Context& context) override {
    const bp::Situation s = bp::situation_of(context.read<csf::model::WorldModel>(), body_);
    const MotionCommand wanted = command_for(s);
    last_ = keeping_.limit(wanted, last_, csf::seconds(context.period()));
    context.write<MotionCommand>() = last_;
  }

 private:
  MotionCommand command_for(const bp::Situation& s) {
    if (!s.ball || !s.held) return bp::hold_still();  // nothing to turn with: keep still
    const Eigen::Vector2d goal = field_.goal(csf::sim::End::opponent).centre;
    const double error =
        csf::model::normalize_angle(bp::bearing(s.self.position(), goal) - s.self.theta);
    if (std::abs(error) <= tolerance_) {
      direction_ = 0;
      return bp::hold_still();
    }
    const int direction = turn_direction(s, error);
    const double remaining =
        direction * error >= 0.0 ? std::abs(error) : 2 * std::numbers::pi - std::abs(error);
    MotionCommand command = bp::hold_still();
    command.omega = direction * bp::turn_rate(remaining, max_omega_);
    const std::vector<csf::fields::Disc> robots = s.robots();
    const double room =
        bp::room_ahead(field_, *s.ball, s.self.theta, robots, body_.ball_radius, kFullRoom);
    command.v = forward_speed_ * std::clamp((room - kStopRoom) / (kFullRoom - kStopRoom), 0.0, 1.0);
    return command;
  }

  // The short way, unless it sweeps the ball into something the long way does not. Kept once
  // chosen while more than a quarter turn is left, so a half turn does not dither.
  int turn_direction(const bp::Situation& s, double error) {
    if (direction_ != 0 && std::abs(error) > std::numbers::pi / 2) return direction_;
    const int shorter = error >= 0.0 ? 1 : -1;
    direction_ = shorter;
    if (std::abs(error) > std::numbers::pi / 2) {
      const std::vector<csf::fields::Disc> robots = s.robots();
      auto sweep_room = [&](int d) {
        return bp::room_ahead(field_, s.self.position(), s.self.theta + d * std::numbers::pi / 4,
                              robots, body_.ball_radius, 1.0);
      };
      if (sweep_room(shorter) < kSweepRoom && sweep_room(-shorter) >= kSweepRoom) {
        direction_ = -shorter;
      }
    }
    return direction_;
  }

  csf::sim::Field field_;
  csf::skills::Body body_;
  bp::BallKeeping keeping_;
  double max_omega_ = 1.5;
  double forward_speed_ = 0.25;
  double tolerance_ = 0.1;
  int direction_ = 0;  // +1 counter-clockwise, -1 clockwise, 0 not chosen
  MotionCommand last_;
};

}  // namespace

CSF_PLUGIN("csf_skill_turn_ball", "0.1.0");
CSF_COMPONENT(TurnBall);
