// ObserveBall (paper V-B): from the preferred pose a player observes the ball "by turning until
// facing it". It turns on the spot, proportionally to the bearing, and stops once the bearing
// is within `tolerance`; it turns again only when the ball has moved more than twice that off,
// so a ball jittering at the edge does not keep the robot twitching (docs/skills_approach.md).
#include <algorithm>
#include <cmath>
#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>

namespace {

using csf::model::MotionCommand;

class ObserveBall final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("ObserveBall", csf::ComponentKind::skill)
        .summary("Turns on the spot until facing the ball")
        .parameter(csf::ParameterSpec::real("turn_speed", 2.0, "rad/s", "rotational speed limit")
                       .range(0.1, 6.0))
        .parameter(csf::ParameterSpec::real("tolerance", 0.087, "rad",
                                            "a bearing within this counts as facing the ball")
                       .range(0.01, 0.5))
        .requires_<csf::model::WorldModel>()
        .provides<MotionCommand>();
  }

  void configure(const csf::Parameters& p) override {
    turn_speed_ = p.real("turn_speed");
    tolerance_ = p.real("tolerance");
  }

  void start(csf::Context&) override { facing_ = false; }

  void tick(csf::Context& context) override {
    const auto& world = context.read<csf::model::WorldModel>();
    MotionCommand command;  // stands: without a ball there is nothing to face
    if (world.ball) {
      const Eigen::Vector2d ball = world.self.pose().to_local(world.ball->track.position());
      const double bearing = std::atan2(ball.y(), ball.x());
      facing_ = std::abs(bearing) <= (facing_ ? kResumeFactor : 1.0) * tolerance_;
      if (!facing_) {
        command.omega = std::clamp(kTurnGain * bearing, -turn_speed_, turn_speed_);
      }
    }
    context.write<MotionCommand>() = command;
  }

 private:
  static constexpr double kTurnGain = 3.0;      // 1/s, ω = gain · bearing
  static constexpr double kResumeFactor = 2.0;  // × tolerance before turning again

  double turn_speed_ = 2.0;
  double tolerance_ = 0.087;
  bool facing_ = false;
};

}  // namespace

CSF_PLUGIN("csf_skill_observe_ball", "0.1.0");
CSF_COMPONENT(ObserveBall);
