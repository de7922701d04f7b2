// ShootToPos (paper V-B, Fig. 14b): with no room to dribble, kick the ball to a position close
// to the opponent goal. The targets are points within target_distance of the goal centre; the
// lines to them are the direct ones and, on the walled field, the ones reflected at the walls
// with the calibrated coefficient k (csf::fields::rebound: the ball "doesn't rebound at the
// field borders in a perfect billiard-like manner"). A line's value is the higher the further
// it keeps from the robots, the closer its end is to the goal and the less the robot has to
// turn; the robot turns with the ball to the best line and kicks once aligned, strongly if the
// line is long (docs/skills_ball.md).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <csf/fields/geometry_rebound.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <csf/skills/ball_play/aiming.hpp>
#include <csf/skills/ball_play/clearance.hpp>
#include <csf/skills/ball_play/field_lines.hpp>
#include <csf/skills/ball_play/situation.hpp>
#include <csf/skills/body.hpp>
#include <csf/skills/skill_parameters.hpp>

namespace {

namespace bp = csf::skills::ball_play;
using csf::ParameterSpec;
using csf::model::MotionCommand;

// The targets: on two half rings around the goal centre (radius target_distance and half of
// it), every 20 degrees within ±60 degrees of straight out of the goal.
constexpr int kTargetBearings = 7;
constexpr double kTargetSpread = std::numbers::pi / 3;  // rad either side
// Value weights (each part in [0, 1]), and what a rebound costs for being less certain.
constexpr double kClearanceWeight = 1.0;
constexpr double kGoalWeight = 0.5;
constexpr double kTurnWeight = 0.5;
constexpr double kReboundPenalty = 0.2;
constexpr double kClearEnough = 0.5;  // m of gap beyond the ball's own radius: fully clear
constexpr double kLeastGap = 0.05;    // m between the ball and a robot's rim, at least
// The normal kick rolls about 5 m (2 m/s, a_b = 0.4 m/s²); longer lines, or a wall's loss on
// the way, need the strong kick.
constexpr double kNormalKickRange = 3.5;  // m

struct ShotLine {
  Eigen::Vector2d aim;  // where the heading points: the target or the bounce point
  double length = 0.0;  // m, ball to target, both legs
  double value = 0.0;
};

class ShootToPos final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("ShootToPos", csf::ComponentKind::skill);
    spec.summary("Kicks the ball close to the opponent goal, directly or off a wall");
    csf::skills::declare_field_parameter(spec);
    spec.parameter(ParameterSpec::real("target_distance", 1.0, "m",
                                       "how close to the goal centre the ball is played")
                       .range(0.3, 3.0))
        // 0.9: the simulator's walls, measured (shoot_to_pos_test, 20-40 degrees in).
        .parameter(ParameterSpec::real("rebound_k", 0.9, "",
                                       "reflection: angle out = k * angle in (1: billiard)")
                       .range(0.2, 1.5))
        .parameter(
            ParameterSpec::real("aim_error", 0.2, "m", "allowed miss at the target when kicking")
                .range(0.02, 1.0))
        .parameter(ParameterSpec::real("max_omega", 1.5, "rad/s", "turn rate with the ball")
                       .range(0.1, 3.0))
        .parameter(ParameterSpec::enumeration(
            "when_blocked", "keep", {"keep", "least_blocked"},
            "every line blocked: keep the ball, or kick along the line that is blocked least"));
    return spec.requires_<csf::model::WorldModel>().provides<MotionCommand>();
  }

  void configure(const csf::Parameters& p) override {
    field_ = csf::skills::field_of(p);
    walls_ = bp::rebound_walls(field_);
    border_ = bp::border(field_);
    goal_ = field_.goal(csf::sim::End::opponent).centre;
    target_distance_ = p.real("target_distance");
    k_ = p.real("rebound_k");
    aim_error_ = p.real("aim_error");
    aim_.max_omega = p.real("max_omega");
    kick_when_blocked_ = p.string("when_blocked") == "least_blocked";
  }

  void start(csf::Context& context) override {
    last_ = bp::current_motion(context.read<csf::model::WorldModel>());
  }

  void tick(csf::Context& context) override {
    const bp::Situation s = bp::situation_of(context.read<csf::model::WorldModel>(), body_);
    last_ = command_for(s);
    context.write<MotionCommand>() = last_;
  }

 private:
  MotionCommand command_for(const bp::Situation& s) const {
    if (!s.ball) return bp::hold_still();
    const std::vector<csf::fields::Disc> robots = s.robots();
    const Lines lines = lines_from(s, *s.ball, robots);
    // Every line blocked: keep the ball, or take the least blocked one.
    const std::optional<ShotLine>& best =
        lines.best || !kick_when_blocked_ ? lines.best : lines.least_blocked;
    if (!best) return bp::hold_still();
    bp::AimConfig aim = aim_;
    // Measured at the robot centre, the heading error grows into the miss over the whole way.
    aim.tolerance = std::clamp(aim_error_ / (best->length + body_.ball_rest_x()), 0.01, 0.2);
    const bp::Aim a = bp::aim_at(s.self, best->aim, aim, last_);
    const auto kick =
        best->length <= kNormalKickRange ? csf::model::Kick::normal : csf::model::Kick::strong;
    return bp::kick_when_aligned(a, s.held, kick);
  }

  struct Lines {
    std::optional<ShotLine> best;           // the best line that is free
    std::optional<ShotLine> least_blocked;  // of the direct lines on the field, the widest gap
  };

  Lines lines_from(const bp::Situation& s, const Eigen::Vector2d& ball,
                   const std::vector<csf::fields::Disc>& robots) const {
    std::optional<ShotLine> best;
    std::optional<ShotLine> least_blocked;
    double least_blocked_gap = 0.0;
    auto consider = [&](const std::vector<csf::fields::Segment>& legs,
                        const Eigen::Vector2d& target, bool rebound) {
      double gap = 1e9, length = 0.0;
      for (const auto& leg : legs) {
        gap = std::min(gap, bp::clearance(leg, robots, {}) - body_.ball_radius);
        length += leg.length();
      }
      // Off the field or through a goal wall: not a line the ball can take.
      if (!rebound && bp::clearance(legs.front(), {}, border_) <= 0.0) return;
      if (!rebound && (!least_blocked || gap > least_blocked_gap)) {
        least_blocked = ShotLine{legs.front().b, length, 0.0};
        least_blocked_gap = gap;
      }
      if (gap < kLeastGap) return;
      const double clear = std::min(1.0, (gap - kLeastGap) / kClearEnough);
      const double close = 1.0 - (target - goal_).norm() / (2 * target_distance_);
      const double turn = std::abs(csf::model::normalize_angle(
          bp::bearing(s.self.position(), legs.front().b) - s.self.theta));
      const double value = kClearanceWeight * clear + kGoalWeight * close +
                           kTurnWeight * (1.0 - turn / std::numbers::pi) -
                           (rebound ? kReboundPenalty : 0.0);
      if (!best || value > best->value) best = ShotLine{legs.front().b, length, value};
    };
    for (double radius : {target_distance_ / 2, target_distance_}) {
      for (int i = 0; i < kTargetBearings; ++i) {
        const double a = -kTargetSpread + 2 * kTargetSpread * i / (kTargetBearings - 1);
        const Eigen::Vector2d target = goal_ + radius * Eigen::Vector2d{-std::cos(a), std::sin(a)};
        if ((target - ball).norm() < 0.3) continue;  // already there
        consider({{ball, target}}, target, false);
        for (const auto& r : csf::fields::rebounds(ball, target, walls_, k_)) {
          consider({r.incoming, r.outgoing}, target, true);
        }
      }
    }
    return {best, least_blocked};
  }

  csf::sim::Field field_;
  std::vector<csf::fields::Segment> walls_;
  std::vector<csf::fields::Segment> border_;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  csf::skills::Body body_;
  double target_distance_ = 1.0;
  double k_ = 0.9;
  double aim_error_ = 0.2;
  bool kick_when_blocked_ = false;
  bp::AimConfig aim_;
  MotionCommand last_;
};

}  // namespace

CSF_PLUGIN("csf_skill_shoot_to_pos", "0.1.0");
CSF_COMPONENT(ShootToPos);
