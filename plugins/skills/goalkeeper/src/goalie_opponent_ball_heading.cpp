// GoalieOpponentBallHeading, tactic (f) of Fig. 13: an opponent runs at the ball and will kick it
// straight on, so the keeper stands where the line from the opponent through the ball crosses
// its own line. Switched on or off at game start like (e) (`enabled`; the network's input
// proposition opponent_heading_tactics selects it). Switched off, or without an opponent whose
// line through the ball heads for the goal, it blocks (b).
#include <csf/plugin.hpp>

#include "csf/goalkeeper/keeper_skill.hpp"

namespace {

using csf::ParameterSpec;
using namespace csf::goalkeeper;

class GoalieOpponentBallHeading final : public KeeperSkill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec = keeper_spec(
        "GoalieOpponentBallHeading",
        "Goalkeeper: stands where the line from the approaching opponent through the ball "
        "crosses its line",
        1.5);
    spec.parameter(ParameterSpec::boolean(
        "enabled", true, "switched on for this game (off: block, for straight-kick-less teams)"));
    return spec;
  }

 private:
  void configure_tactic(const csf::Parameters& p) override { enabled_ = p.boolean("enabled"); }

  std::optional<KeeperTarget> aim(const csf::model::WorldModel& world) override {
    auto target = block(world);
    if (!target || !enabled_) return target;
    const Eigen::Vector2d ball = world.ball->track.position();
    const auto* opponent = opponent_nearest(world, ball);
    if (opponent == nullptr) return target;
    // From the ball on, the kick follows the opponent's run-up through it.
    const auto y = crossing_y(geometry(), ball, ball - opponent->track.position());
    if (y) target->y = clamp_to_line(geometry(), *y);
    return target;
  }

  bool enabled_ = true;
};

}  // namespace

CSF_COMPONENT(GoalieOpponentBallHeading);
