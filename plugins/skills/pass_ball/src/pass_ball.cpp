// PassBall (paper V-B): a supporter waits for the ball where it can score directly; the ball
// owner "decides whether to pass the ball (PassBall) or to try to score a goal by itself". The
// receiver is the teammate that signals it waits (WaitForPass's pass request in the team inbox,
// within the last `request_timeout`); without one, the teammate closest to the opponent goal
// that is not the goalkeeper (shirt number 1). The robot turns with the ball until its heading
// points at the receiver and kicks (normally: a pass, not a shot) once aligned and the line to
// the receiver is free; a blocked line keeps the ball (docs/skills_ball.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include <csf/fields/geometry_sight.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/team_message.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <csf/skills/ball_play/aiming.hpp>
#include <csf/skills/ball_play/kick_parameter.hpp>
#include <csf/skills/ball_play/situation.hpp>
#include <csf/skills/body.hpp>
#include <csf/skills/skill_parameters.hpp>

namespace {

namespace bp = csf::skills::ball_play;
using csf::ParameterSpec;
using csf::model::MotionCommand;

constexpr std::uint8_t kGoalkeeperNumber = 1;

class PassBall final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("PassBall", csf::ComponentKind::skill);
    spec.summary("Turns with the ball to the teammate waiting for a pass and passes");
    csf::skills::declare_field_parameter(spec);
    spec.parameter(ParameterSpec::real("max_omega", 1.5, "rad/s", "turn rate with the ball")
                       .range(0.1, 3.0))
        .parameter(
            ParameterSpec::real("aim_error", 0.15, "m", "allowed miss at the receiver when kicking")
                .range(0.02, 0.5))
        .parameter(ParameterSpec::real("request_timeout", 0.5, "s",
                                       "a teammate's pass request is this long valid")
                       .range(0.1, 10));
    bp::declare_kick_parameter(spec, "kick", "normal", "kick strength of the pass");
    return spec.requires_<csf::model::WorldModel>()
        .requires_<csf::model::TeamInbox>()
        .provides<MotionCommand>();
  }

  void configure(const csf::Parameters& p) override {
    field_ = csf::skills::field_of(p);
    goal_ = field_.goal(csf::sim::End::opponent).centre;
    aim_.max_omega = p.real("max_omega");
    aim_error_ = p.real("aim_error");
    kick_ = bp::kick_of(p, "kick");
    request_timeout_ = p.real("request_timeout");
  }

  void start(csf::Context& context) override {
    last_ = bp::current_motion(context.read<csf::model::WorldModel>());
  }

  void tick(csf::Context& context) override {
    for (const auto& m : context.read<csf::model::TeamInbox>().messages) {
      if (m.pass_request && m.header.sender != kGoalkeeperNumber &&
          m.header.sender != csf::model::kGlobalIntegrator) {
        requests_[m.header.sender] = {m.pass_request->position, context.now()};
      }
    }
    std::erase_if(requests_, [&](const auto& r) {
      return std::chrono::duration<double>(context.now() - r.second.second).count() >
             request_timeout_;
    });
    const bp::Situation s = bp::situation_of(context.read<csf::model::WorldModel>(), body_);
    last_ = command_for(s);
    context.write<MotionCommand>() = last_;
  }

 private:
  MotionCommand command_for(const bp::Situation& s) const {
    if (!s.ball) return bp::hold_still();
    const std::optional<bp::Teammate> receiver = receiver_of(s);
    if (!receiver) return bp::hold_still();  // nobody to pass to: keep the ball
    const Eigen::Vector2d to = receiver->disc.centre;
    bp::AimConfig aim = aim_;
    // The heading is measured at the robot centre: the miss at the receiver is the heading
    // error times the distance from there.
    const double distance = std::max(0.1, (to - s.self.position()).norm());
    aim.tolerance = std::clamp(aim_error_ / distance, 0.01, 0.3);
    const bp::Aim a = bp::aim_at(s.self, to, aim, last_);
    const std::vector<csf::fields::Disc> others = s.robots_except(receiver->number);
    const bool free = csf::fields::line_of_sight(*s.ball, to, others, {}, body_.ball_radius).free;
    return bp::kick_when_aligned(a, s.held && free, kick_);
  }

  // The teammate waiting for a pass (the latest request); otherwise the one closest to the
  // opponent goal, the goalkeeper left out.
  std::optional<bp::Teammate> receiver_of(const bp::Situation& s) const {
    const std::pair<Eigen::Vector2d, csf::TimePoint>* latest = nullptr;
    std::uint8_t waiting = 0;
    for (const auto& [number, request] : requests_) {
      if (latest == nullptr || request.second > latest->second) {
        latest = &request;
        waiting = number;
      }
    }
    if (latest != nullptr) {
      for (const bp::Teammate& t : s.teammates) {
        if (t.number == waiting) return t;
      }
      return bp::Teammate{waiting, {latest->first, 0.31}};  // not seen: where it said it waits
    }
    std::optional<bp::Teammate> best;
    for (const bp::Teammate& t : s.teammates) {
      if (t.number == kGoalkeeperNumber) continue;
      if (!best || (t.disc.centre - goal_).norm() < (best->disc.centre - goal_).norm()) best = t;
    }
    return best;
  }

  csf::sim::Field field_;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  csf::skills::Body body_;
  bp::AimConfig aim_;
  double aim_error_ = 0.15;
  csf::model::Kick kick_ = csf::model::Kick::normal;
  double request_timeout_ = 0.5;
  std::map<std::uint8_t, std::pair<Eigen::Vector2d, csf::TimePoint>> requests_;
  MotionCommand last_;
};

}  // namespace

CSF_PLUGIN("csf_skill_pass_ball", "0.1.0");
CSF_COMPONENT(PassBall);
