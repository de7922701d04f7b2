// FreeFromStall (paper V-B): "if a player gets stuck close to an obstacle it tries to free
// itself by first moving away slowly and (if this doesn't help) then trying random moves".
// For `random_after` seconds after it starts it drives slowly along its axis away from the
// nearest obstacle (backwards if that is ahead), turning gently so that it leaves straight; then
// it tries random moves, a new one every `move_time`, drawn from a generator seeded with `seed`
// (repeatable runs), never driving straight into an obstacle it touches (docs/skills_approach.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <csf/skills/skill_parameters.hpp>

#include "nearest_obstacle.hpp"
#include "random_moves.hpp"

namespace {

using csf::model::MotionCommand;
using csf::skills::free_from_stall::NearestObstacle;
using csf::skills::free_from_stall::RandomMoves;
using Seconds = std::chrono::duration<double>;

class FreeFromStall final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    using P = csf::ParameterSpec;
    csf::ComponentSpec spec("FreeFromStall", csf::ComponentKind::skill);
    spec.summary("Backs away slowly from the nearest obstacle, then tries random moves");
    csf::skills::declare_field_parameter(spec);
    return spec
        .parameter(
            P::real("back_off_speed", 0.2, "m/s", "speed while moving away").range(0.05, 1.0))
        .parameter(P::real("random_after", 2.0, "s", "time moving away before random moves")
                       .range(0.0, 30.0))
        .parameter(
            P::real("random_speed", 0.3, "m/s", "largest speed of a random move").range(0.05, 1.0))
        .parameter(P::real("random_turn", 1.5, "rad/s", "largest turn rate of a random move")
                       .range(0.0, 3.0))
        .parameter(P::real("move_time", 0.8, "s", "duration of one random move").range(0.1, 5.0))
        .parameter(P::integer("seed", 1, "seed of the random moves").range(0, 2147483647))
        .requires_<csf::model::WorldModel>()
        .provides<MotionCommand>();
  }

  void configure(const csf::Parameters& p) override {
    field_ = csf::skills::field_of(p);
    back_off_speed_ = p.real("back_off_speed");
    random_after_ = Seconds(p.real("random_after"));
    random_speed_ = p.real("random_speed");
    random_turn_ = p.real("random_turn");
    move_time_ = Seconds(p.real("move_time"));
    random_ = RandomMoves(static_cast<std::uint64_t>(p.integer("seed")));
  }

  void start(csf::Context& context) override {
    started_ = context.now();
    next_move_ = started_ + std::chrono::duration_cast<csf::Duration>(random_after_);
  }

  void tick(csf::Context& context) override {
    const auto& world = context.read<csf::model::WorldModel>();
    const auto obstacle = csf::skills::free_from_stall::nearest_obstacle(field_, world, kHorizon);
    const csf::model::Pose2D pose = world.self.pose();
    MotionCommand& command = context.write<MotionCommand>();
    if (context.now() - started_ < random_after_) {
      command = back_off(pose, obstacle);
      return;
    }
    if (context.now() >= next_move_) {
      move_ = MotionCommand{};
      move_.v = random_.uniform(-random_speed_, random_speed_);
      move_.omega = random_.uniform(-random_turn_, random_turn_);
      next_move_ = context.now() + std::chrono::duration_cast<csf::Duration>(move_time_);
    }
    command = move_;
    // A random move straight into the obstacle it touches would only stall it again.
    if (obstacle && obstacle->distance < kTouching) {
      const double towards = -in_robot_frame(pose, obstacle->away).x();
      if (command.v * towards > 0.0) command.v = -command.v;
    }
  }

 private:
  static constexpr double kHorizon = 1.0;    // m: farther obstacles are not what it is stuck at
  static constexpr double kTouching = 0.35;  // m, centre to surface: about the body's reach
  static constexpr double kSideways = 0.3;   // |cos| below which an obstacle is beside the robot
  static constexpr double kTurnGain = 1.0;   // 1/s while backing off
  static constexpr double kMaxBackOffTurn = 0.5;  // rad/s

  // A field-frame direction in the robot's frame.
  static Eigen::Vector2d in_robot_frame(const csf::model::Pose2D& pose, const Eigen::Vector2d& v) {
    return pose.to_local(pose.position() + v);
  }

  // Along the axis away from the obstacle (none seen: backwards, as a robot usually stalls
  // pushing forwards), turning so that the direction of travel points straight away from it.
  MotionCommand back_off(const csf::model::Pose2D& pose,
                         const std::optional<NearestObstacle>& obstacle) const {
    MotionCommand command;
    command.v = -back_off_speed_;
    if (!obstacle) return command;
    const Eigen::Vector2d away = in_robot_frame(pose, obstacle->away);
    // Beside the robot neither way along the axis gets away; backwards then, as above.
    const double direction = away.x() > kSideways ? 1.0 : -1.0;
    command.v = direction * back_off_speed_;
    const Eigen::Vector2d travel = direction * away;  // the wanted travel in the robot frame
    const double error = std::atan2(travel.y(), travel.x());
    command.omega = std::clamp(kTurnGain * error, -kMaxBackOffTurn, kMaxBackOffTurn);
    return command;
  }

  csf::sim::Field field_;
  double back_off_speed_ = 0.2;
  Seconds random_after_{2.0};
  double random_speed_ = 0.3;
  double random_turn_ = 1.5;
  Seconds move_time_{0.8};
  RandomMoves random_;
  csf::TimePoint started_{};
  csf::TimePoint next_move_{};
  MotionCommand move_;
};

}  // namespace

CSF_PLUGIN("csf_skill_free_from_stall", "0.1.0");
CSF_COMPONENT(FreeFromStall);
