// BumpShootOffense and BumpShootDefense (paper V-B): "against fast playing teams the CS Freiburg
// players are often outperformed in the race for the ball when approaching it carefully ...
// Both let the robot rush to the ball and hit it forwards while still avoiding obstacles."
// The hit direction is the only difference: into the widest free part of the opponent goal
// (offense), or away from the own goal and towards the opponent half (defense). Lined up behind
// the ball within align_angle of that direction, the robot drives at it at full speed with the
// flippers open and fires the plate as the ball enters the mouth: no stop, no capture.
// Otherwise it first races to a point behind the ball, around the ball if it stands on the
// wrong side, and around robots in its way (docs/skills_ball.md).
#include <algorithm>
#include <cmath>
#include <vector>

#include <csf/fields/geometry_goal.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <csf/skills/ball_play/field_lines.hpp>
#include <csf/skills/ball_play/kick_parameter.hpp>
#include <csf/skills/ball_play/situation.hpp>
#include <csf/skills/ball_play/steering.hpp>
#include <csf/skills/body.hpp>
#include <csf/skills/field_scene.hpp>
#include <csf/skills/skill_parameters.hpp>

namespace {

namespace bp = csf::skills::ball_play;
using csf::ParameterSpec;
using csf::model::MotionCommand;

// Behind the ball: the staging point this far back from it along the hit direction; the way
// there keeps this far from the ball, so the robot does not hit it the wrong way.
constexpr double kStageBack = 0.6;    // m
constexpr double kBallBerth = 0.5;    // m, robot centre to ball centre
constexpr double kRobotBerth = 0.15;  // m between the robots' circles on a detour
constexpr double kTurnGain = 4.0;     // 1/s: a racing turn
constexpr double kAreaGap = 0.3;      // m between the body's circle and the own penalty area
constexpr double kStageGap = 0.05;    // m, the same for a staging point outside it

enum class Play { offense, defense };

template <Play play>
class BumpShoot final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec(play == Play::offense ? "BumpShootOffense" : "BumpShootDefense",
                            csf::ComponentKind::skill);
    spec.summary(
        play == Play::offense
            ? "Rushes at the ball and hits it into the opponent goal without capturing it"
            : "Rushes at the ball and hits it away from the own goal without capturing it");
    csf::skills::declare_field_parameter(spec);
    spec.parameter(ParameterSpec::real("max_speed", 1.0, "m/s", "rushing speed").range(0.05, 3.0))
        .parameter(ParameterSpec::real("max_omega", 3.0, "rad/s", "turn rate").range(0.1, 6.3))
        .parameter(ParameterSpec::real("align_angle", 0.35, "rad",
                                       "lined up behind the ball this well, it rushes")
                       .range(0.05, 1.0));
    bp::declare_kick_parameter(spec, "kick", "strong", "the plate fires as the ball arrives");
    return spec.requires_<csf::model::WorldModel>().provides<MotionCommand>();
  }

  void configure(const csf::Parameters& p) override {
    field_ = csf::skills::field_of(p);
    goal_ = bp::goal_mouth(field_, csf::sim::End::opponent);
    own_goal_ = field_.goal(csf::sim::End::own).centre;
    max_speed_ = p.real("max_speed");
    max_omega_ = p.real("max_omega");
    align_ = p.real("align_angle");
    kick_ = bp::kick_of(p, "kick");
  }

  void tick(csf::Context& context) override {
    const bp::Situation s = bp::situation_of(context.read<csf::model::WorldModel>(), body_);
    context.write<MotionCommand>() = command_for(s);
  }

 private:
  MotionCommand command_for(const bp::Situation& s) const {
    MotionCommand stop;  // flippers open: a bump shot never captures the ball
    if (!s.ball) return stop;
    const Eigen::Vector2d ball = *s.ball, self = s.self.position();
    const Eigen::Vector2d hit = hit_direction(s);
    const Eigen::Vector2d to_ball = ball - self;
    const double off_line = std::acos(std::clamp(to_ball.normalized().dot(hit), -1.0, 1.0));
    const bool lined_up = to_ball.norm() > 1e-6 && off_line <= align_;
    Eigen::Vector2d waypoint = ball;
    if constexpr (play == Play::defense) {
      if (field_.penalty_area(csf::sim::End::own).contains(ball)) {
        return drive_to(s.self, detour(self, guard_point(ball), s.robots()), false);
      }
    }
    if (!lined_up) {
      Eigen::Vector2d stage = on_field(staging_point(self, ball, hit));
      if constexpr (play == Play::defense) stage = keep_out_of_own_area(self, ball, hit, stage);
      waypoint = detour(self, stage, s.robots());
      // The detour round a robot and the straight way to it keep out of the area too.
      if constexpr (play == Play::defense) {
        const bool outside = !field_.penalty_area(csf::sim::End::own).contains(self);
        if (outside) waypoint = around_own_area(self, out_of_own_area(waypoint));
      }
    }
    MotionCommand command = drive_to(s.self, waypoint, lined_up);
    const double heading_off = std::acos(std::clamp(bp::unit(s.self.theta).dot(hit), -1.0, 1.0));
    if (lined_up && heading_off <= align_ &&
        csf::skills::ball_in_mouth(body_, s.self, ball, bp::kHoldTolerance)) {
      command.kick = kick_;
    }
    return command;
  }

  Eigen::Vector2d hit_direction(const bp::Situation& s) const {
    if constexpr (play == Play::offense) {
      const std::vector<csf::fields::Disc> robots = s.robots();
      const auto view = csf::fields::free_goal_intervals(*s.ball, goal_, robots, body_.ball_radius);
      const Eigen::Vector2d target =
          view.viewer == csf::fields::GoalView::Viewer::in_front && view.widest
              ? view.widest->centre_point
              : Eigen::Vector2d((goal_.right_post + goal_.left_post) / 2);
      return (target - *s.ball).normalized();
    } else {
      // Away from the own goal, tipped towards the opponent half.
      const Eigen::Vector2d away = (*s.ball - own_goal_).normalized();
      return (away + Eigen::Vector2d{1.0, 0.0}).normalized();
    }
  }

  // Behind the ball; if the straight way there passes the ball too closely, first beside it.
  static Eigen::Vector2d staging_point(const Eigen::Vector2d& self, const Eigen::Vector2d& ball,
                                       const Eigen::Vector2d& hit) {
    const Eigen::Vector2d stage = ball - kStageBack * hit;
    if (csf::fields::distance_to_segment(ball, {self, stage}) >= kBallBerth) return stage;
    const Eigen::Vector2d left{-hit.y(), hit.x()};
    const double side = left.dot(self - ball) >= 0.0 ? 1.0 : -1.0;
    return ball + side * kStageBack * left - 0.2 * hit;
  }

  // A staging point behind a ball at the goal line or a wall lies in the goal or behind the
  // wall: the robot would drive into its own goal and stay there (seen in matches). Kept on the
  // playing area, a body radius clear of its edges.
  Eigen::Vector2d on_field(const Eigen::Vector2d& p) const {
    const csf::sim::Rect area = field_.playing_area();
    const double r = body_.radius();
    return {std::clamp(p.x(), area.x_min + r, area.x_max - r),
            std::clamp(p.y(), area.y_min + r, area.y_max - r)};
  }

  // Behind a ball just in front of the own penalty area the staging point is in the area: the
  // defender went there, opponents pushed it deeper in and pinned it, and it broke the
  // 10-seconds rule (23 of 51 violations in 10 full matches began so). A defender outside the
  // area stages outside it: moved out by the nearest side that is not the goal line; if that
  // brings it next to the ball, on its field side, it would push the ball towards the own goal,
  // so it waits beside the ball instead until the ball comes out. One with its centre already
  // in the area and behind the ball hits it away at once; one only overlapping the edge (often
  // pushed there) gets out.
  Eigen::Vector2d keep_out_of_own_area(const Eigen::Vector2d& self, const Eigen::Vector2d& ball,
                                       const Eigen::Vector2d& hit,
                                       const Eigen::Vector2d& stage) const {
    const csf::sim::Rect a = field_.penalty_area(csf::sim::End::own);
    if (a.contains(self)) return stage;
    const Eigen::Vector2d out = out_of_own_area(stage);
    if ((out - ball).norm() >= kBallBerth) return out;
    const Eigen::Vector2d left{-hit.y(), hit.x()};
    const double side = left.dot(self - ball) >= 0.0 ? 1.0 : -1.0;
    return out_of_own_area(on_field(ball + side * kStageBack * left));
  }

  // A staging point beside the own penalty area (behind a ball in the corner by the goal line)
  // has the straight way there through the area: then the way goes first to the area's front
  // corner on that side (match logs: 4 of 17 violations that began in BumpShootDefense).
  Eigen::Vector2d around_own_area(const Eigen::Vector2d& self, const Eigen::Vector2d& to) const {
    // The way crosses when the body's circle would overlap the area itself on it; the corner
    // is that of the keep-out area, with the gap.
    const csf::sim::Rect area = field_.penalty_area(csf::sim::End::own);
    if (area.contains(self, body_.radius())) return to;
    constexpr int kSamples = 20;
    bool crosses = false;
    for (int k = 1; k < kSamples && !crosses; ++k) {
      crosses =
          area.contains(self + (to - self) * (k / static_cast<double>(kSamples)), body_.radius());
    }
    if (!crosses) return to;
    const csf::sim::Rect a = csf::skills::own_keep_out_area(field_);
    const double m = body_.radius() + kStageGap;
    const bool front_is_max = a.x_max < field_.playing_area().x_max;  // the field side
    const double x = front_is_max ? a.x_max + m : a.x_min - m;
    const double y = to.y() >= a.centre().y() ? a.y_max + m : a.y_min - m;
    return {x, y};
  }

  // The point nearest to `p` with the body's circle clear of the keep-out area, on the playing
  // area (not through the goal line).
  Eigen::Vector2d out_of_own_area(const Eigen::Vector2d& p) const {
    return csf::sim::nearest_exit(field_, csf::skills::own_keep_out_area(field_),
                                  body_.radius() + kStageGap, body_.radius(), p);
  }

  // Behind a ball in the own penalty area the staging point is in the area too, often behind
  // the keeper's line: there a player boxed itself in between keeper, goal and opponents and
  // broke the 10-seconds rule (match logs). The area is the keeper's: the defender waits just
  // in front of it, level with the ball, in the way of a ball pushed out, and hits the ball
  // once it has left the area.
  Eigen::Vector2d guard_point(const Eigen::Vector2d& ball) const {
    const csf::sim::Rect a = field_.penalty_area(csf::sim::End::own);
    return {a.x_max + body_.radius() + kAreaGap, std::clamp(ball.y(), a.y_min, a.y_max)};
  }

  // Around the first robot on the way to `to`, on the side the way passes it.
  Eigen::Vector2d detour(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                         const std::vector<csf::fields::Disc>& robots) const {
    const double berth = bp::kRobotRadius + body_.radius() + kRobotBerth;
    const csf::fields::Segment way{from, to};
    const csf::fields::Disc* first = nullptr;
    double first_along = 1e9;
    for (const auto& r : robots) {
      if (csf::fields::distance_to_segment(r.centre, way) >= berth - kRobotBerth / 2) continue;
      const double along = (r.centre - from).dot((to - from).normalized());
      if (along > 0.0 && along < first_along) {
        first = &r;
        first_along = along;
      }
    }
    if (first == nullptr) return to;
    const Eigen::Vector2d near = csf::fields::closest_point(first->centre, way);
    Eigen::Vector2d out = near - first->centre;
    if (out.norm() < 1e-6) out = Eigen::Vector2d{-(to - from).y(), (to - from).x()};
    return first->centre + berth * out.normalized();
  }

  MotionCommand drive_to(const csf::model::Pose2D& self, const Eigen::Vector2d& point,
                         bool rushing) const {
    MotionCommand command;  // flippers open
    const double error =
        csf::model::normalize_angle(bp::bearing(self.position(), point) - self.theta);
    command.omega = bp::turn_rate(error, max_omega_, kTurnGain);
    // Rushing: full speed on; racing to the staging point: turn first, then go.
    const double c = std::max(0.0, std::cos(error));
    command.v = max_speed_ * (rushing ? c : c * c);
    return command;
  }

  csf::sim::Field field_;
  csf::fields::GoalMouth goal_;
  Eigen::Vector2d own_goal_ = Eigen::Vector2d::Zero();
  csf::skills::Body body_;
  double max_speed_ = 1.0;
  double max_omega_ = 3.0;
  double align_ = 0.35;
  csf::model::Kick kick_ = csf::model::Kick::strong;
};

using BumpShootOffense = BumpShoot<Play::offense>;
using BumpShootDefense = BumpShoot<Play::defense>;

}  // namespace

CSF_PLUGIN("csf_skill_bump_shoot", "0.1.0");
CSF_COMPONENT(BumpShootOffense);
CSF_COMPONENT(BumpShootDefense);
