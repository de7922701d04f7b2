// DribbleBall (paper V-B, Fig. 14a): "in every cycle, potential continuations of the current
// play are considered. Such continuations are lines to points closer to the opponent's goal
// within a certain angle range around the robot's heading ... A line is evaluated by assigning
// a value to it, which is the higher the further it is away from objects, the less turning is
// necessary for the player and the closer its heading is to the opponent's goal center." The
// best line's direction is the desired heading; the robot turns towards it and drives at most
// max_speed, slower where the way ahead closes, every command limited so the ball stays in the
// mouth (docs/skills_ball.md).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <csf/skills/ball_play/aiming.hpp>
#include <csf/skills/ball_play/clearance.hpp>
#include <csf/skills/ball_play/field_lines.hpp>
#include <csf/skills/ball_play/situation.hpp>
#include <csf/skills/ball_play/steering.hpp>
#include <csf/skills/body.hpp>
#include <csf/skills/skill_parameters.hpp>

namespace {

namespace bp = csf::skills::ball_play;
using csf::ParameterSpec;
using csf::model::MotionCommand;

// The line samples: one every this many radians of the angle range.
constexpr double kSampleStep = 0.05;  // rad, about 3 degrees
// The three parts of a line's value, each in [0, 1]: clearance counts most (safety), the
// goal's direction next, turning least (it smooths the path: S-curves, no zig-zag).
constexpr double kClearanceWeight = 1.0;
constexpr double kGoalWeight = 0.6;
constexpr double kTurnWeight = 0.3;
// A line's clearance value grows from 0 at the least gap to 1 this much farther out: beyond it,
// farther from objects is not safer, and a wide detour is longer.
constexpr double kClearEnough = 0.3;  // m
// The way ahead of the ball: full speed from kFullRoom, a crawl at kStopRoom.
constexpr double kStopRoom = 0.15;  // m
constexpr double kFullRoom = 1.0;   // m

struct Line {
  double heading = 0.0;  // rad, field frame
  double value = 0.0;
};

class DribbleBall final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("DribbleBall", csf::ComponentKind::skill);
    spec.summary("Dribbles the ball towards the opponent goal and around obstacles");
    csf::skills::declare_field_parameter(spec);
    spec.parameter(ParameterSpec::real("max_speed", 0.8, "m/s", "speed limit while dribbling")
                       .range(0.05, 3.0))
        .parameter(ParameterSpec::real("max_turn", 0.785398163397448, "rad",
                                       "lines are sampled this far either side of the heading")
                       .range(0.1, 1.6))
        .parameter(ParameterSpec::real("look_ahead", 1.5, "m", "length of the evaluated lines")
                       .range(0.5, 4.0))
        .parameter(ParameterSpec::real("clearance", 0.05, "m",
                                       "least gap between the robot and an object on a line")
                       .range(0.0, 0.5))
        .parameter(ParameterSpec::real("max_omega", 1.5, "rad/s", "turn rate with the ball")
                       .range(0.1, 3.0));
    return spec.requires_<csf::model::WorldModel>().provides<MotionCommand>();
  }

  void configure(const csf::Parameters& p) override {
    field_ = csf::skills::field_of(p);
    border_ = bp::border(field_);
    goal_ = field_.goal(csf::sim::End::opponent).centre;
    max_speed_ = p.real("max_speed");
    max_turn_ = p.real("max_turn");
    look_ahead_ = p.real("look_ahead");
    // The robot's circle (the ball in front lies inside it) plus the gap asked for.
    least_gap_ = body_.radius() + p.real("clearance");
    max_omega_ = p.real("max_omega");
  }

  void start(csf::Context& context) override {
    last_ = bp::current_motion(context.read<csf::model::WorldModel>());
  }

  void tick(csf::Context& context) override {
    const bp::Situation s = bp::situation_of(context.read<csf::model::WorldModel>(), body_);
    last_ = keeping_.limit(command_for(s), last_, csf::seconds(context.period()));
    context.write<MotionCommand>() = last_;
  }

 private:
  MotionCommand command_for(const bp::Situation& s) const {
    if (!s.ball || !s.held) return bp::hold_still();
    const std::vector<csf::fields::Disc> robots = s.robots();
    const std::optional<Line> best = best_line(s, robots);
    if (!best) return bp::hold_still();  // no room: stop (gently) with the ball
    const double error = csf::model::normalize_angle(best->heading - s.self.theta);
    MotionCommand command = bp::hold_still();
    command.omega = bp::turn_rate(error, max_omega_, 2.5);
    const double room =
        bp::room_ahead(field_, *s.ball, s.self.theta, robots, body_.ball_radius, kFullRoom);
    const double room_scale = std::clamp((room - kStopRoom) / (kFullRoom - kStopRoom), 0.1, 1.0);
    command.v = max_speed_ * std::max(0.0, std::cos(error)) * room_scale;
    return command;
  }

  // Fig. 14a: the lines within ±max_turn of the heading that end closer to the goal and keep
  // the robot clear of every robot and the border, valued as the paper says.
  std::optional<Line> best_line(const bp::Situation& s,
                                const std::vector<csf::fields::Disc>& robots) const {
    const Eigen::Vector2d from = s.self.position();
    const double to_goal = (goal_ - from).norm();
    const double goal_bearing = bp::bearing(from, goal_);
    // Already closer to something than the gap asked for (the estimate moved, a robot came
    // close): lines that keep what gap there is still count, lines that close it do not.
    const double here = bp::clearance({from, from}, robots, border_);
    const double least = std::max(0.0, std::min(least_gap_, here - 0.02));
    const int steps = static_cast<int>(std::ceil(max_turn_ / kSampleStep));
    std::optional<Line> best;
    for (int i = -steps; i <= steps; ++i) {
      const double turn = max_turn_ * i / steps;
      const double heading = csf::model::normalize_angle(s.self.theta + turn);
      const Eigen::Vector2d end = from + look_ahead_ * bp::unit(heading);
      if ((goal_ - end).norm() >= to_goal) continue;  // not closer to the goal
      const double gap = bp::clearance({from, end}, robots, border_);
      if (gap < least) continue;
      const double clear = std::clamp((gap - least_gap_) / kClearEnough, 0.0, 1.0);
      const double towards =
          1.0 - std::abs(csf::model::normalize_angle(heading - goal_bearing)) / std::numbers::pi;
      // Per radian, turning must cost less than facing away from the goal, or the robot would
      // never turn back to the goal after a detour: both are measured against π.
      const double straight = 1.0 - std::abs(turn) / std::numbers::pi;
      const double value =
          kClearanceWeight * clear + kGoalWeight * towards + kTurnWeight * straight;
      if (!best || value > best->value) best = Line{heading, value};
    }
    return best;
  }

  csf::sim::Field field_;
  std::vector<csf::fields::Segment> border_;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  csf::skills::Body body_;
  bp::BallKeeping keeping_;
  double max_speed_ = 0.8;
  double max_turn_ = 0.785398163397448;
  double look_ahead_ = 1.5;
  double least_gap_ = 0.36;
  double max_omega_ = 1.5;
  MotionCommand last_;
};

}  // namespace

CSF_PLUGIN("csf_skill_dribble_ball", "0.1.0");
CSF_COMPONENT(DribbleBall);
