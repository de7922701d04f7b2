// WaitAndBlock (paper V-B): "a player doesn't give way if the ball is stuck between himself and
// an opponent to avoid being pushed with the ball towards his own goal". It keeps the flippers
// closed on the ball, pushes gently forwards (`push_speed`), and pushes harder the farther the
// opponent has pushed it back from where it started blocking (`hold_gain`, up to
// `max_push_speed`), so it holds its ground; it turns only to keep the ball centred in front,
// slowly, never away (docs/skills_approach.md).
#include <algorithm>
#include <cmath>
#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <optional>

namespace {

using csf::model::MotionCommand;

class WaitAndBlock final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    using P = csf::ParameterSpec;
    return csf::ComponentSpec("WaitAndBlock", csf::ComponentKind::skill)
        .summary("Holds its ground against an opponent with the ball stuck between them")
        .parameter(P::real("push_speed", 0.1, "m/s", "forward speed pushing against the ball")
                       .range(0.0, 0.3))
        .parameter(
            P::real("hold_gain", 2.0, "1/s", "added speed per metre pushed back").range(0.0, 10.0))
        .parameter(P::real("max_push_speed", 0.4, "m/s", "forward speed limit").range(0.05, 1.0))
        .requires_<csf::model::WorldModel>()
        .provides<MotionCommand>();
  }

  void configure(const csf::Parameters& p) override {
    push_speed_ = p.real("push_speed");
    hold_gain_ = p.real("hold_gain");
    max_push_speed_ = p.real("max_push_speed");
  }

  void start(csf::Context&) override { anchor_.reset(); }

  void tick(csf::Context& context) override {
    const auto& world = context.read<csf::model::WorldModel>();
    const csf::model::Pose2D pose = world.self.pose();
    // Where it started blocking: the ground it holds.
    if (!anchor_) anchor_ = pose;
    MotionCommand command;
    command.flippers = csf::model::Flippers::closed;
    const Eigen::Vector2d pushed = anchor_->to_local(pose.position());
    const double pushed_back = std::max(0.0, -pushed.x());
    double push = hold_gain_ * pushed_back;
    if (world.ball) {
      const Eigen::Vector2d ball = pose.to_local(world.ball->track.position());
      // Only a ball in front is pushed against and turned to; one behind is not this situation.
      if (ball.x() > 0.0) {
        push += push_speed_;
        const double bearing = std::atan2(ball.y(), ball.x());
        if (std::abs(bearing) > kBearingDeadband) {
          command.omega = std::clamp(kTurnGain * bearing, -kMaxTurn, kMaxTurn);
        }
      }
    }
    command.v = std::min(push, max_push_speed_);
    context.write<MotionCommand>() = command;
  }

 private:
  static constexpr double kTurnGain = 1.0;          // 1/s
  static constexpr double kMaxTurn = 0.3;           // rad/s: slow, it must not lose the ball
  static constexpr double kBearingDeadband = 0.05;  // rad

  double push_speed_ = 0.1;
  double hold_gain_ = 2.0;
  double max_push_speed_ = 0.4;
  std::optional<csf::model::Pose2D> anchor_;
};

}  // namespace

CSF_PLUGIN("csf_skill_wait_and_block", "0.1.0");
CSF_COMPONENT(WaitAndBlock);
