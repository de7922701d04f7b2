// GoalieBlock, tactic (b) of Fig. 13: for a slow ball, stand on the keeper's line where the area
// of attack is smallest — on the bisector of the angle the posts subtend at the ball, so that
// the two open parts of the goal are equal. Without a ball it holds its place.
#include <csf/plugin.hpp>

#include "csf/goalkeeper/keeper_skill.hpp"

namespace {

class GoalieBlock final : public csf::goalkeeper::KeeperSkill {
 public:
  static csf::ComponentSpec describe() {
    return csf::goalkeeper::keeper_spec(
        "GoalieBlock",
        "Goalkeeper: stands on its line where the open goal seen from the ball is "
        "smallest",
        1.0);
  }

 private:
  std::optional<csf::goalkeeper::KeeperTarget> aim(const csf::model::WorldModel& world) override {
    return block(world);
  }
};

}  // namespace

CSF_COMPONENT(GoalieBlock);
