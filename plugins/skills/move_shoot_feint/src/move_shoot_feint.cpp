// MoveShootFeint (paper V-B): in shooting range with the goal covered, "it first heads towards
// a clear area in the goal and turns sharply just before kicking in case the opponent
// goalkeeper moved in its way". On start the robot picks the clearest point of the goal mouth
// (the widest free part's centre, or the point whose line keeps farthest from the robots) and
// dribbles towards it with the ball. Within feint_distance of the goal line (or with an
// obstacle right ahead) it decides, every cycle from then on: if the line along its heading
// still reaches a free part of the mouth it kicks at once; otherwise — the goalkeeper followed —
// it turns sharply to the widest free part now and kicks there (docs/skills_ball.md).
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <csf/fields/geometry_goal.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <csf/skills/ball_play/aiming.hpp>
#include <csf/skills/ball_play/clearance.hpp>
#include <csf/skills/ball_play/field_lines.hpp>
#include <csf/skills/ball_play/kick_parameter.hpp>
#include <csf/skills/ball_play/situation.hpp>
#include <csf/skills/ball_play/steering.hpp>
#include <csf/skills/body.hpp>
#include <csf/skills/skill_parameters.hpp>

namespace {

namespace bp = csf::skills::ball_play;
using csf::ParameterSpec;
using csf::model::MotionCommand;

// An obstacle this close ahead of the ball ends the approach early.
constexpr double kBlockedRoom = 0.3;  // m
// The sharp turn aims to land within about one cycle: this many of the error per second.
constexpr double kSharpGain = 8.0;  // 1/s
// A heading whose line crosses a free part of the mouth this far inside its ends is kicked
// along as it is.
constexpr double kInside = 0.1;  // m
// Mouth points sampled for the clearest one when no part of the goal is free.
constexpr int kMouthSamples = 17;

class MoveShootFeint final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("MoveShootFeint", csf::ComponentKind::skill);
    spec.summary("Heads for a clear part of the goal, turns sharply if it closes, and kicks");
    csf::skills::declare_field_parameter(spec);
    spec.parameter(ParameterSpec::real("approach_speed", 0.5, "m/s", "speed towards the goal")
                       .range(0.05, 1.5))
        .parameter(ParameterSpec::real("feint_distance", 1.2, "m",
                                       "ball to goal line where it turns and kicks")
                       .range(0.3, 3.0))
        .parameter(ParameterSpec::real("max_omega", 1.5, "rad/s", "turn rate on the approach")
                       .range(0.1, 3.0))
        .parameter(ParameterSpec::real("feint_omega", 3.0, "rad/s", "turn rate of the feint")
                       .range(0.5, 6.3))
        .parameter(ParameterSpec::real("aim_tolerance", 0.05, "rad", "kick when this close")
                       .range(0.005, 0.3));
    bp::declare_kick_parameter(spec, "kick", "strong", "kick strength of the shot");
    return spec.requires_<csf::model::WorldModel>().provides<MotionCommand>();
  }

  void configure(const csf::Parameters& p) override {
    field_ = csf::skills::field_of(p);
    goal_ = bp::goal_mouth(field_, csf::sim::End::opponent);
    approach_speed_ = p.real("approach_speed");
    feint_distance_ = p.real("feint_distance");
    max_omega_ = p.real("max_omega");
    feint_.max_omega = p.real("feint_omega");
    feint_.gain = kSharpGain;
    feint_.tolerance = p.real("aim_tolerance");
    kick_ = bp::kick_of(p, "kick");
  }

  void start(csf::Context& context) override {
    last_ = bp::current_motion(context.read<csf::model::WorldModel>());
    approach_.reset();
    feinting_ = false;
  }

  void tick(csf::Context& context) override {
    const bp::Situation s = bp::situation_of(context.read<csf::model::WorldModel>(), body_);
    last_ = command_for(s, csf::seconds(context.period()));
    context.write<MotionCommand>() = last_;
  }

 private:
  MotionCommand command_for(const bp::Situation& s, double dt) {
    if (!s.ball || !s.held) return bp::hold_still();
    const std::vector<csf::fields::Disc> robots = s.robots();
    if (!approach_) approach_ = clearest_point(*s.ball, robots);
    const double room =
        bp::room_ahead(field_, *s.ball, s.self.theta, robots, body_.ball_radius, 1.0);
    const double to_line = goal_.right_post.x() - s.ball->x();
    if (to_line <= feint_distance_ || room < kBlockedRoom) feinting_ = true;
    if (feinting_) {
      // Chosen afresh every cycle of the turn: the goalkeeper may still be moving.
      const bp::Aim a = bp::aim_at(s.self, shot_point(s, robots), feint_, last_);
      return bp::kick_when_aligned(a, s.held, kick_);
    }
    // The approach: dribble towards the chosen part of the goal, the ball kept in the mouth.
    const double error =
        csf::model::normalize_angle(bp::bearing(s.self.position(), *approach_) - s.self.theta);
    MotionCommand command = bp::hold_still();
    command.omega = bp::turn_rate(error, max_omega_);
    command.v = approach_speed_ * std::max(0.0, std::cos(error)) *
                std::clamp((room - kBlockedRoom) / (1.0 - kBlockedRoom), 0.0, 1.0);
    return keeping_.limit(command, last_, dt);
  }

  // Where to kick at the end: straight on if the heading's line still reaches a free part of
  // the mouth, else the widest free part now, else the clearest point.
  Eigen::Vector2d shot_point(const bp::Situation& s,
                             const std::vector<csf::fields::Disc>& robots) const {
    const auto view = csf::fields::free_goal_intervals(*s.ball, goal_, robots, body_.ball_radius);
    const auto crossing = bp::mouth_crossing(goal_, *s.ball, bp::unit(s.self.theta));
    if (crossing) {
      for (const auto& f : view.free) {
        if (crossing->y() > f.start_point.y() + kInside &&
            crossing->y() < f.end_point.y() - kInside) {
          return *crossing;
        }
      }
    }
    if (view.viewer == csf::fields::GoalView::Viewer::in_front && view.widest) {
      return view.widest->centre_point;
    }
    return clearest_point(*s.ball, robots);
  }

  // The widest free part's centre, or the mouth point whose line from the ball keeps farthest
  // from every robot.
  Eigen::Vector2d clearest_point(const Eigen::Vector2d& ball,
                                 const std::vector<csf::fields::Disc>& robots) const {
    const auto view = csf::fields::free_goal_intervals(ball, goal_, robots, body_.ball_radius);
    if (view.viewer == csf::fields::GoalView::Viewer::in_front && view.widest) {
      return view.widest->centre_point;
    }
    const Eigen::Vector2d inset{0.0, body_.ball_radius};  // the whole ball inside the posts
    const Eigen::Vector2d from = goal_.right_post + inset, to = goal_.left_post - inset;
    Eigen::Vector2d best = (from + to) / 2;
    double widest = -1.0;
    for (int i = 0; i < kMouthSamples; ++i) {
      const Eigen::Vector2d p = from + (to - from) * i / (kMouthSamples - 1);
      const double gap = bp::clearance({ball, p}, robots, {});
      if (gap > widest) {
        widest = gap;
        best = p;
      }
    }
    return best;
  }

  csf::sim::Field field_;
  csf::fields::GoalMouth goal_;
  csf::skills::Body body_;
  bp::BallKeeping keeping_;
  bp::AimConfig feint_;
  double approach_speed_ = 0.5;
  double feint_distance_ = 1.2;
  double max_omega_ = 1.5;
  csf::model::Kick kick_ = csf::model::Kick::strong;
  std::optional<Eigen::Vector2d> approach_;  // chosen on the first cycle with the ball
  bool feinting_ = false;                    // close enough: turn (if need be) and kick
  MotionCommand last_;
};

}  // namespace

CSF_PLUGIN("csf_skill_move_shoot_feint", "0.1.0");
CSF_COMPONENT(MoveShootFeint);
