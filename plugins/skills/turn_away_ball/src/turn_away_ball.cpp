// TurnAwayBall (paper V-B): "in the event of being too close to an opponent or to the field
// border the ball is propelled away by turning quickly in an appropriate direction". The escape
// heading points away from what is too close (the nearest opponent within opponent_range, the
// border within border_range) and towards the opponent half; the robot spins at turn_speed the
// way that swings the ball away from the nearest threat, and at the end of the turn kicks and
// opens the flippers, so the ball leaves whichever way the plate got it (docs/skills_ball.md).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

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
using csf::model::MotionCommand;

// How much "towards the opponent half" counts against "away from the threat" (a unit vector
// each): enough to tip a sideways escape forwards, never enough to turn back into the threat.
constexpr double kForwardBias = 0.6;

class TurnAwayBall final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("TurnAwayBall", csf::ComponentKind::skill);
    spec.summary("Too close to an opponent or the border: spins away and propels the ball");
    csf::skills::declare_field_parameter(spec);
    spec.parameter(ParameterSpec::real("turn_speed", 2 * std::numbers::pi, "rad/s",
                                       "how fast it spins away")
                       .range(0.5, 12.6))
        .parameter(ParameterSpec::real("opponent_range", 0.75, "m",
                                       "an opponent centre this close is a threat")
                       .range(0.3, 2.0))
        .parameter(ParameterSpec::real("border_range", 0.5, "m",
                                       "a border this close to the robot centre is a threat")
                       .range(0.2, 1.5))
        .parameter(ParameterSpec::real("release_tolerance", 0.3, "rad",
                                       "release the ball this close to the escape heading")
                       .range(0.02, 1.0));
    bp::declare_kick_parameter(spec, "kick", "normal", "kick strength of the release");
    return spec.requires_<csf::model::WorldModel>().provides<MotionCommand>();
  }

  void configure(const csf::Parameters& p) override {
    field_ = csf::skills::field_of(p);
    turn_speed_ = p.real("turn_speed");
    opponent_range_ = p.real("opponent_range");
    border_range_ = p.real("border_range");
    release_tolerance_ = p.real("release_tolerance");
    kick_ = bp::kick_of(p, "kick");
  }

  void start(csf::Context&) override {
    direction_ = 0;
    escape_.reset();
    released_ = false;
  }

  void tick(csf::Context& context) override {
    const bp::Situation s = bp::situation_of(context.read<csf::model::WorldModel>(), body_);
    context.write<MotionCommand>() = command_for(s, csf::seconds(context.period()));
  }

 private:
  MotionCommand command_for(const bp::Situation& s, double dt) {
    if (released_) {
      MotionCommand open;  // the ball is away: stand, flippers open so it is not caught again
      return open;
    }
    if (!s.ball || !s.held) return bp::hold_still();
    if (!escape_) choose_escape(s);
    const double error = csf::model::normalize_angle(*escape_ - s.self.theta);
    // The way round chosen at the start; the last bit of the turn is taken the short way, so a
    // spin that overshoots by a few degrees does not go round again.
    const double remaining = (direction_ * error >= 0.0 || std::abs(error) < 0.5)
                                 ? std::abs(error)
                                 : 2 * std::numbers::pi - std::abs(error);
    const int sign = std::abs(error) < 0.5 ? (error >= 0.0 ? 1 : -1) : direction_;
    MotionCommand command = bp::hold_still();
    // Full speed, slowing so the last cycle lands on the heading rather than past it.
    command.omega = sign * std::min(turn_speed_, remaining / dt);
    // A fast spin covers turn_speed · dt per cycle: release within half a step of the heading.
    const double tolerance = std::max(release_tolerance_, turn_speed_ * dt / 2);
    if (remaining <= tolerance) {
      command.kick = kick_;  // the plate fires only with the ball in the mouth
      command.flippers = csf::model::Flippers::open;
      released_ = true;
    }
    return command;
  }

  // The escape heading and the way round, fixed for the whole turn.
  void choose_escape(const bp::Situation& s) {
    const Eigen::Vector2d self = s.self.position();
    std::optional<Eigen::Vector2d> nearest;  // the closest threat point
    Eigen::Vector2d away = Eigen::Vector2d::Zero();
    auto consider = [&](const Eigen::Vector2d& point, double range) {
      const double d = (self - point).norm();
      if (d >= range || d <= 1e-9) return;
      away += (self - point) / d;
      if (!nearest || d < (self - *nearest).norm()) nearest = point;
    };
    for (const csf::fields::Disc& o : s.opponents) consider(o.centre, opponent_range_);
    consider(bp::nearest_border_point(field_, self), border_range_);
    const Eigen::Vector2d wanted = away + Eigen::Vector2d{kForwardBias, 0.0};
    escape_ = std::atan2(wanted.y(), wanted.x());
    const double error = csf::model::normalize_angle(*escape_ - s.self.theta);
    direction_ = error >= 0.0 ? 1 : -1;
    if (nearest) {
      // A threat in front: swing the ball away from it, even if that is the long way round.
      const double threat = csf::model::normalize_angle(bp::bearing(self, *nearest) - s.self.theta);
      if (std::abs(threat) < std::numbers::pi / 2) direction_ = threat > 0.0 ? -1 : 1;
    }
  }

  csf::sim::Field field_;
  csf::skills::Body body_;
  double turn_speed_ = 2 * std::numbers::pi;
  double opponent_range_ = 0.75;
  double border_range_ = 0.5;
  double release_tolerance_ = 0.3;
  csf::model::Kick kick_ = csf::model::Kick::normal;
  std::optional<double> escape_;  // rad, chosen on the first cycle with the ball
  int direction_ = 0;             // +1 counter-clockwise, -1 clockwise
  bool released_ = false;
};

}  // namespace

CSF_PLUGIN("csf_skill_turn_away_ball", "0.1.0");
CSF_COMPONENT(TurnAwayBall);
