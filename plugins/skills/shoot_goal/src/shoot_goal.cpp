// ShootGoal (paper V-B): right in front of the opponent goal, kick the ball where no obstacle
// blocks the direct way into the goal. Every cycle the free parts of the goal mouth are measured
// from the ball (csf::fields::free_goal_intervals, the robots grown by the ball's radius so the
// whole ball passes); the robot turns on the spot, holding the ball, until its heading points
// at the centre of the widest free part, and kicks once aligned (docs/skills_ball.md).
#include <algorithm>

#include <csf/fields/geometry_goal.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <csf/skills/ball_play/aiming.hpp>
#include <csf/skills/ball_play/field_lines.hpp>
#include <csf/skills/ball_play/kick_parameter.hpp>
#include <csf/skills/ball_play/situation.hpp>
#include <csf/skills/body.hpp>
#include <csf/skills/skill_parameters.hpp>

namespace {

namespace bp = csf::skills::ball_play;
using csf::ParameterSpec;

class ShootGoal final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("ShootGoal", csf::ComponentKind::skill);
    spec.summary("Turns with the ball to the widest free part of the goal and kicks");
    csf::skills::declare_field_parameter(spec);
    spec.parameter(ParameterSpec::real("max_omega", 1.5, "rad/s", "turn rate while aiming")
                       .range(0.1, 3.0))
        .parameter(ParameterSpec::real("aim_tolerance", 0.05, "rad",
                                       "kick when the heading is this close to the aim")
                       .range(0.005, 0.3))
        .parameter(ParameterSpec::real("min_opening", 0.035, "rad",
                                       "narrower free parts of the goal are not shot at")
                       .range(0.0, 0.5));
    bp::declare_kick_parameter(spec, "kick", "strong", "kick strength of the shot");
    return spec.requires_<csf::model::WorldModel>().provides<csf::model::MotionCommand>();
  }

  void configure(const csf::Parameters& p) override {
    field_ = csf::skills::field_of(p);
    goal_ = bp::goal_mouth(field_, csf::sim::End::opponent);
    aim_.max_omega = p.real("max_omega");
    aim_.tolerance = p.real("aim_tolerance");
    min_opening_ = p.real("min_opening");
    kick_ = bp::kick_of(p, "kick");
  }

  void start(csf::Context& context) override {
    last_ = bp::current_motion(context.read<csf::model::WorldModel>());
  }

  void tick(csf::Context& context) override {
    const bp::Situation s = bp::situation_of(context.read<csf::model::WorldModel>(), body_);
    last_ = command_for(s);
    context.write<csf::model::MotionCommand>() = last_;
  }

 private:
  csf::model::MotionCommand command_for(const bp::Situation& s) const {
    if (!s.ball) return bp::hold_still();
    const std::vector<csf::fields::Disc> robots = s.robots();
    const csf::fields::GoalView view =
        csf::fields::free_goal_intervals(*s.ball, goal_, robots, body_.ball_radius);
    if (view.viewer != csf::fields::GoalView::Viewer::in_front || !view.widest ||
        view.widest->width < min_opening_) {
      return bp::hold_still();  // nothing to shoot at from here: keep the ball
    }
    const csf::fields::FreeInterval& target = *view.widest;
    bp::AimConfig aim = aim_;
    // The heading must stay inside the free part: a narrow one needs a finer aim.
    aim.tolerance = std::min(aim_.tolerance, 0.4 * target.width);
    const bp::Aim a = bp::aim_at(s.self, target.centre_point, aim, last_);
    return bp::kick_when_aligned(a, s.held, kick_);
  }

  csf::sim::Field field_;
  csf::fields::GoalMouth goal_;
  csf::skills::Body body_;
  bp::AimConfig aim_;
  double min_opening_ = 0.035;
  csf::model::Kick kick_ = csf::model::Kick::strong;
  csf::model::MotionCommand last_;
};

}  // namespace

CSF_PLUGIN("csf_skill_shoot_goal", "0.1.0");
CSF_COMPONENT(ShootGoal);
