// SearchBall (paper V-B): from its position a player "search[es] the ball if not visible ...
// by rotating constantly". It turns on the spot at `turn_speed` until the world model has the
// ball, then stands. If it saw the ball not long ago (within `remember_for`), it turns the short
// way towards where the ball was last seen, which is where it most likely still is; otherwise
// counter-clockwise (docs/skills_approach.md).
#include <chrono>
#include <cmath>
#include <csf/model/motion.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <optional>

namespace {

using csf::model::MotionCommand;

class SearchBall final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("SearchBall", csf::ComponentKind::skill)
        .summary("Turns on the spot until the ball is seen")
        .parameter(csf::ParameterSpec::real("turn_speed", 1.5707963267948966, "rad/s",
                                            "rotational speed while searching")
                       .range(0.1, 6.0))
        .parameter(csf::ParameterSpec::real("remember_for", 3.0, "s",
                                            "a ball seen this recently sets the turning "
                                            "direction (0: always counter-clockwise)")
                       .range(0.0, 60.0))
        .requires_<csf::model::WorldModel>()
        .provides<MotionCommand>();
  }

  void configure(const csf::Parameters& p) override {
    turn_speed_ = p.real("turn_speed");
    remember_for_ = std::chrono::duration<double>(p.real("remember_for"));
  }

  // The last sighting is kept across runs: SearchBall typically starts right after the ball
  // was lost, and a sighting seen in its previous run may still be recent.
  void start(csf::Context&) override { direction_.reset(); }

  void tick(csf::Context& context) override {
    const auto& world = context.read<csf::model::WorldModel>();
    MotionCommand command;
    if (world.ball) {
      // Seen: the search is over; stand so the ball stays in view.
      last_seen_ = Sighting{world.ball->track.position(), context.now()};
      direction_.reset();
    } else {
      if (!direction_) direction_ = turning_direction(world.self.pose(), context.now());
      command.omega = *direction_ * turn_speed_;
    }
    context.write<MotionCommand>() = command;
  }

 private:
  struct Sighting {
    Eigen::Vector2d ball;
    csf::TimePoint when;
  };

  // +1 counter-clockwise, −1 clockwise: the short way to a recent sighting, else +1. Chosen once
  // per search, so the robot does not reverse when it turns past the remembered bearing.
  double turning_direction(const csf::model::Pose2D& pose, csf::TimePoint now) const {
    if (!last_seen_ || now - last_seen_->when > remember_for_) return 1.0;
    const Eigen::Vector2d local = pose.to_local(last_seen_->ball);
    return std::atan2(local.y(), local.x()) >= 0.0 ? 1.0 : -1.0;
  }

  double turn_speed_ = 1.5707963267948966;
  std::chrono::duration<double> remember_for_{3.0};
  std::optional<Sighting> last_seen_;
  std::optional<double> direction_;
};

}  // namespace

CSF_PLUGIN("csf_skill_search_ball", "0.1.0");
CSF_COMPONENT(SearchBall);
