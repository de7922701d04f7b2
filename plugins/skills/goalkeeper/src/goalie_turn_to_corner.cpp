// GoalieTurnToCorner, tactic (d) of Fig. 13: the ball beside the goal. The keeper goes to the
// near post and turns towards the corner the ball is in: its side-mounted sensors keep the ball
// in view, and its body closes the near post against a direct shot. It turns only once it
// stands at the post, and back to the line heading before it drives again.
#include <csf/plugin.hpp>
#include <numbers>

#include "csf/goalkeeper/keeper_skill.hpp"

namespace {

using csf::ParameterSpec;
using namespace csf::goalkeeper;

class GoalieTurnToCorner final : public KeeperSkill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec = keeper_spec(
        "GoalieTurnToCorner",
        "Goalkeeper: at the near post, turned towards the corner to keep the ball in view", 1.0);
    spec.parameter(ParameterSpec::real("max_turn", std::numbers::pi / 2, "rad",
                                       "the largest turn from the line heading")
                       .range(0.0, std::numbers::pi / 2));
    return spec;
  }

 private:
  void configure_tactic(const csf::Parameters& p) override { max_turn_ = p.real("max_turn"); }

  std::optional<KeeperTarget> aim(const csf::model::WorldModel& world) override {
    const auto ball = ball_position(world);
    if (!ball) return std::nullopt;
    const CornerStance stance = corner_stance(geometry(), *ball, max_turn_);
    return KeeperTarget{stance.y, stance.heading};
  }

  double max_turn_ = std::numbers::pi / 2;
};

}  // namespace

CSF_COMPONENT(GoalieTurnToCorner);
