// GoalieInterceptOpponentHeading, tactic (e) of Fig. 13: an opponent owns the ball and will kick
// it straight ahead, so the keeper stands where the opponent's heading line crosses its own
// line. Some teams do not kick straight ahead: the tactic is switched on or off at game start
// (`enabled`; in networks/goalkeeper.ebn the input proposition opponent_heading_tactics selects
// it). Switched off, or without an opponent heading for the goal, it blocks (b).
#include <cmath>

#include <csf/plugin.hpp>

#include "csf/goalkeeper/keeper_skill.hpp"

namespace {

using csf::ParameterSpec;
using namespace csf::goalkeeper;

class GoalieInterceptOpponentHeading final : public KeeperSkill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec =
        keeper_spec("GoalieInterceptOpponentHeading",
                    "Goalkeeper: stands where the ball owner's heading crosses its line", 1.5);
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
    const auto* owner = opponent_nearest(world, ball);
    if (owner == nullptr) return target;
    // A straight kick sends the ball from where it lies along the owner's heading (with the
    // ball between the flippers, that is the owner's own heading line).
    const double heading = owner->track.state(2);
    const auto y = crossing_y(geometry(), ball, {std::cos(heading), std::sin(heading)});
    if (y) target->y = clamp_to_line(geometry(), *y);
    return target;
  }

  bool enabled_ = true;
};

}  // namespace

CSF_COMPONENT(GoalieInterceptOpponentHeading);
