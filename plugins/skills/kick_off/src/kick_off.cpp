// KickOff: the own kick-off, played at once (not in the paper, whose robots were started by hand
// and played a kick-off like any other ball). At the whistle the kicker stands right behind the
// ball on the centre spot, facing the opponent goal, and the opponents wait just outside the
// centre circle; a team that rushes the ball has it a second later. Against the rushers, the
// ordinary skills lost it there: GetBall and DribbleBall carried it into the nearest rusher, and
// ShootToPos found every line to the goal area blocked by the waiting opponents (in 40 matches,
// 85 of 407 goals against came within 10 s of CS Freiburg's own kick-off). So KickOff:
//   1. chooses the kick line that keeps farthest from every other robot (the opponents where
//      they will be, running for the ball: RaceModel), among lines into the opponent half at
//      min_angle..max_angle either side of the field's axis; once, at the start, so that the
//      robot can turn towards it all the way;
//   2. drives onto the ball with the flippers open, already turning towards the line as far as
//      the ball still comes into the mouth, until it is well in the mouth (the ball is taken to
//      lie on the centre spot, where the referee put it, while its estimate is near there);
//   3. closes the flippers and turns with the ball to the line;
//   4. kicks as soon as the ball would leave along the line, or along a line the race leaves
//      free already, and then stands with the flippers open so the ball is not caught again
//      (docs/skills_ball.md).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <csf/error.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <csf/skills/ball_play/aiming.hpp>
#include <csf/skills/ball_play/clearance.hpp>
#include <csf/skills/ball_play/kick_parameter.hpp>
#include <csf/skills/ball_play/situation.hpp>
#include <csf/skills/ball_play/steering.hpp>
#include <csf/skills/body.hpp>
#include <csf/skills/skill_parameters.hpp>

namespace {

namespace bp = csf::skills::ball_play;
using csf::ParameterSpec;
using csf::model::MotionCommand;

// The lines are sampled every kAngleStep between min_angle and max_angle, each side.
constexpr double kAngleStep = 0.0872664625997165;  // rad, 5 degrees
// Far enough to pass the opponents' kick-off spots (outside the 1 m centre circle).
constexpr double kLineLength = 3.0;  // m
// An estimate this close to the centre spot is taken to be the ball on the spot.
constexpr double kSpotTrust = 0.3;  // m
// The flippers close on a ball this far inside the mouth's depth and width.
constexpr double kCloseMargin = 0.02;  // m
// The race: the ball's way is checked this often, and the kick comes this long after the start
// at best (the approach onto the ball, then the turn).
constexpr double kRaceStep = 0.02;            // s
constexpr double kApproachTime = 0.3;         // s
constexpr double kAngularAcceleration = 6.0;  // rad/s², the drive's (csf::sim::DriveLimits)
// On the way onto the ball the robot already turns towards the kick line, with the ball kept
// this far off its heading at most (0.33 m ahead when the flippers close, that is 10 cm
// sideways: in the 30 cm mouth with the closing margin to spare).
constexpr double kApproachBearing = 0.3;  // rad, about 17 degrees
// A proportional turn this steep, so that the last degrees do not take most of the time.
constexpr double kTurnGain = 5.0;  // 1/s
// A kick goes before the robot has turned to its line when the line it would take now is this
// clear of the race already.
constexpr double kKickGap = 0.05;  // m
// A line this far clear of every robot is as good as any; then the smaller turn wins.
constexpr double kClearEnough = 1.0;  // m
// How much a turn of max_angle costs against a metre of clearance: it only breaks near-ties.
constexpr double kTurnCost = 0.1;

// How the opponents are assumed to run for the ball at a kick-off: from rest, a cycle after the
// whistle (they see the ball and decide), accelerating up to their speed, straight to the spot
// behind the ball from which they would push it towards the own goal, and no further. The gap of
// a kick line to one of them is the least distance, over the ball's way along the line (kicked
// kick_at seconds after the whistle, rolling at the kick's speed), between the ball and the
// opponent where it is then, less its radius.
struct RaceModel {
  double speed = 1.5;         // m/s
  double acceleration = 1.5;  // m/s² (assumed: the simulator's default drive)
  double reaction = 0.1;      // s (assumed: one control cycle)
  double behind_ball = 0.5;   // m (assumed: about a robot's length)
  double ball_speed = bp::kStrongKickSpeed;

  // The distance run t seconds after the whistle.
  double run(double t) const {
    const double moving = std::max(0.0, t - reaction);
    const double t_full = speed / acceleration;
    return moving <= t_full ? 0.5 * acceleration * moving * moving
                            : speed * (moving - 0.5 * t_full);
  }

  // `opponent` now (elapsed seconds after the whistle); the ball at `from`, kicked at `angle`;
  // `own_goal`: the goal the opponents attack.
  double gap(const csf::fields::Disc& opponent, const Eigen::Vector2d& from,
             const Eigen::Vector2d& own_goal, double angle, double kick_at, double elapsed) const {
    const Eigen::Vector2d spot = from + behind_ball * (from - own_goal).normalized();
    const Eigen::Vector2d to_spot = spot - opponent.centre;
    const double reach = to_spot.norm();
    const Eigen::Vector2d towards =
        reach > 1e-9 ? Eigen::Vector2d(to_spot / reach) : Eigen::Vector2d::Zero();
    const Eigen::Vector2d direction = bp::unit(angle);
    double gap = std::numeric_limits<double>::infinity();
    for (double tau = 0.0; tau * ball_speed <= kLineLength; tau += kRaceStep) {
      const double ran = std::min(reach, run(kick_at + tau) - run(elapsed));
      const Eigen::Vector2d where = opponent.centre + ran * towards;
      gap = std::min(gap, (from + tau * ball_speed * direction - where).norm() - opponent.radius);
    }
    return gap;
  }
};

class KickOff final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("KickOff", csf::ComponentKind::skill);
    spec.summary("Plays the own kick-off at once: onto the ball, turn to a free line, kick");
    csf::skills::declare_field_parameter(spec);
    spec.parameter(ParameterSpec::real("approach_speed", 0.6, "m/s", "speed onto the ball")
                       .range(0.05, 1.0))
        .parameter(ParameterSpec::real("min_angle", 0.349065850398866, "rad",
                                       "the kick line's least angle off the field's axis")
                       .range(0.0, 1.4))
        .parameter(ParameterSpec::real("max_angle", 0.698131700797732, "rad",
                                       "the kick line's largest angle off the field's axis")
                       .range(0.0, 1.4))
        .parameter(ParameterSpec::real("max_omega", 2.0, "rad/s", "turn rate with the ball")
                       .range(0.1, 3.0))
        .parameter(ParameterSpec::real("aim_tolerance", 0.05, "rad",
                                       "kick when the heading is this close to the line")
                       .range(0.01, 0.3))
        .parameter(ParameterSpec::real("opponent_speed", 1.5, "m/s",
                                       "how fast the opponents are assumed to run for the ball")
                       .range(0.0, 5.0));
    bp::declare_kick_parameter(spec, "kick", "strong", "kick strength");
    return spec.requires_<csf::model::WorldModel>().provides<MotionCommand>();
  }

  void configure(const csf::Parameters& p) override {
    field_ = csf::skills::field_of(p);
    own_goal_ = field_.goal(csf::sim::End::own).centre;
    approach_speed_ = p.real("approach_speed");
    min_angle_ = p.real("min_angle");
    max_angle_ = p.real("max_angle");
    if (min_angle_ > max_angle_) {
      throw csf::Error(csf::ErrorCode::parameter_range,
                       "KickOff: min_angle must not be larger than max_angle");
    }
    aim_.max_omega = p.real("max_omega");
    aim_.tolerance = p.real("aim_tolerance");
    aim_.gain = kTurnGain;
    kick_ = bp::kick_of(p, "kick");
    race_.speed = p.real("opponent_speed");
    race_.ball_speed = bp::kick_speed(kick_);
  }

  void start(csf::Context&) override {
    closed_ = false;
    line_.reset();
    kicked_ = false;
    elapsed_ = 0.0;
  }

  void tick(csf::Context& context) override {
    const auto& world = context.read<csf::model::WorldModel>();
    const bp::Situation s = bp::situation_of(world, body_);
    const double dt = csf::seconds(context.period());
    context.write<MotionCommand>() = command_for(s, world.self.state(4), dt);
    elapsed_ += dt;
  }

 private:
  // `omega`: the robot's turn rate as the world model estimates it.
  MotionCommand command_for(const bp::Situation& s, double omega, double dt) {
    if (kicked_) return MotionCommand{};  // the ball is away: stand, flippers open
    if (!s.ball) return bp::hold_still();
    Eigen::Vector2d ball = *s.ball;
    if (!closed_) {
      ball = ball_to_approach(*s.ball);
      if (!line_) line_ = best_line(s, ball, elapsed_);
      // Well in the mouth (closing on a ball that is not quite there pushes it off): close the
      // flippers, and turn at once (the simulator holds a ball in the mouth from the moment the
      // flippers close, as the real flippers clamp it).
      if (!in_mouth_by(s.self, ball, kCloseMargin)) return approach(s, ball, dt);
      closed_ = true;
    } else if (!s.held) {  // lost on the way: onto it again
      closed_ = false;
      line_.reset();
      return command_for(s, omega, dt);
    }
    return turn_and_kick(s, ball, omega, dt);
  }

  // Onto the ball with the flippers open, and no further than the closing depth within the
  // cycle: a robot still fast when it gets there would push the ball away with the plate. It
  // already turns towards the line, as far as the ball still comes into the mouth.
  MotionCommand approach(const bp::Situation& s, const Eigen::Vector2d& ball, double dt) const {
    const double to_go = s.self.to_local(ball).x() -
                         (body_.plate_x() + body_.capture_depth - kCloseMargin) + kCloseMargin;
    MotionCommand command;  // flippers open
    command.v = std::clamp(to_go / dt, 0.0, approach_speed_);
    const double to_ball = bp::bearing(s.self.position(), ball);
    const double wanted = to_ball + std::clamp(csf::model::normalize_angle(*line_ - to_ball),
                                               -kApproachBearing, kApproachBearing);
    command.omega = bp::turn_rate(csf::model::normalize_angle(wanted - s.self.theta),
                                  aim_.max_omega, aim_.gain);
    return command;
  }

  // Turning with the ball to the line, and the kick as soon as the ball would leave along it,
  // or along any line the race leaves free by kKickGap already (the sooner the kick, the wider
  // the gaps). A kick while turning sends the ball off the heading by the plate's sideways speed
  // at the ball, omega * ball_rest_x, against the kick's speed; waiting for the turn to settle
  // would cost tenths of a second the opponents use. The window is at least half a cycle's turn
  // wide, so that a fast turn cannot step over it. The plate kicks a ball in the mouth whether
  // the flippers hold it yet or not.
  MotionCommand turn_and_kick(const bp::Situation& s, const Eigen::Vector2d& ball, double omega,
                              double dt) {
    MotionCommand command = bp::hold_still();
    const double error = csf::model::normalize_angle(*line_ - s.self.theta);
    command.omega = bp::turn_rate(error, aim_.max_omega, aim_.gain);
    const double lead = std::atan2(omega * body_.ball_rest_x(), bp::kick_speed(kick_));
    const double out = csf::model::normalize_angle(s.self.theta + lead);  // a kick now goes there
    const double window = std::max(aim_.tolerance, std::abs(omega) * dt / 2);
    const bool on_line = std::abs(csf::model::normalize_angle(*line_ - out)) <= window;
    const bool free_now =
        std::abs(out) <= max_angle_ && line_gap(s, ball, out, elapsed_, elapsed_) >= kKickGap;
    if (on_line || free_now) {
      command.kick = kick_;
      kicked_ = true;
    }
    return command;
  }

  // Until the kick-off is played the ball lies on the centre spot (the referee put it there),
  // and that is known better than the estimate, which is a few centimetres off and closes the
  // flippers too early or too late (match logs: up to 0.19 m at the whistle). An estimate
  // further away means the ball has moved: then it is all there is.
  static Eigen::Vector2d ball_to_approach(const Eigen::Vector2d& estimate) {
    return estimate.norm() <= kSpotTrust ? Eigen::Vector2d::Zero() : estimate;
  }

  // Whether the ball centre is in the mouth with `margin` to spare in depth and width.
  bool in_mouth_by(const csf::model::Pose2D& self, const Eigen::Vector2d& ball,
                   double margin) const {
    const Eigen::Vector2d b = self.to_local(ball);
    return b.x() >= body_.plate_x() && b.x() <= body_.plate_x() + body_.capture_depth - margin &&
           std::abs(b.y()) <= body_.mouth_half_width() - margin;
  }

  // The direction of the kick line (rad, field frame) whose ball keeps farthest from every
  // other robot on its way, kicked as soon as the robot can have turned to it.
  double best_line(const bp::Situation& s, const Eigen::Vector2d& from, double elapsed) const {
    std::optional<double> best;
    double best_value = 0.0;
    const int steps = static_cast<int>(std::floor((max_angle_ - min_angle_) / kAngleStep + 1e-9));
    for (int side : {1, -1}) {
      for (int i = 0; i <= steps; ++i) {
        const double angle = side * (min_angle_ + i * kAngleStep);
        const double turn = std::abs(csf::model::normalize_angle(angle - s.self.theta));
        const double kick_at = elapsed + (closed_ ? 0.0 : kApproachTime) + turn_time(turn);
        // Blocked lines too are told apart: the least overlap is the best chance.
        const double value = std::min(kClearEnough, line_gap(s, from, angle, kick_at, elapsed)) -
                             kTurnCost * turn / std::max(max_angle_, 1e-9);
        if (!best || value > best_value) {
          best = angle;
          best_value = value;
        }
      }
    }
    return *best;
  }

  // How far the ball kicked from `from` along `angle` at kick_at (s after the start; now is
  // `elapsed`) keeps from the other robots, the ball's radius taken off: the teammates where
  // they stand, the opponents where they will be, running for the ball (RaceModel).
  double line_gap(const bp::Situation& s, const Eigen::Vector2d& from, double angle, double kick_at,
                  double elapsed) const {
    std::vector<csf::fields::Disc> teammates;
    for (const bp::Teammate& t : s.teammates) teammates.push_back(t.disc);
    double gap = bp::clearance({from, from + kLineLength * bp::unit(angle)}, teammates, {});
    for (const csf::fields::Disc& o : s.opponents) {
      gap = std::min(gap, race_.gap(o, from, own_goal_, angle, kick_at, elapsed));
    }
    return gap - body_.ball_radius;
  }

  // The fastest turn on the spot through `angle` (rad), from rest to rest, with the drive's
  // angular acceleration and this skill's turn rate.
  double turn_time(double angle) const {
    const double w = aim_.max_omega;
    return angle <= w * w / kAngularAcceleration ? 2.0 * std::sqrt(angle / kAngularAcceleration)
                                                 : angle / w + w / kAngularAcceleration;
  }

  csf::sim::Field field_;
  csf::skills::Body body_;
  Eigen::Vector2d own_goal_ = Eigen::Vector2d::Zero();
  double approach_speed_ = 0.6;
  double min_angle_ = 0.35;
  double max_angle_ = 0.70;
  bp::AimConfig aim_;
  csf::model::Kick kick_ = csf::model::Kick::strong;
  bool closed_ = false;         // the flippers are closed on the ball
  std::optional<double> line_;  // rad: where the kick goes, chosen at the start
  bool kicked_ = false;
  double elapsed_ = 0.0;  // s since the start: the whistle, as the network starts KickOff then
  RaceModel race_;
};

}  // namespace

CSF_PLUGIN("csf_skill_kick_off", "0.1.0");
CSF_COMPONENT(KickOff);
