// Registers every kernel representation when the kernel library loads, so a configuration may
// name one (e.g. as a player input) before any component has mentioned it.
#include "csf/model/all.hpp"

namespace {

const bool registered = [] {
  using namespace csf::model;
  (void)csf::representation_id<Pose2D>();
  (void)csf::representation_id<Velocity2D>();
  (void)csf::representation_id<LaserScan>();
  (void)csf::representation_id<BallPercept>();
  (void)csf::representation_id<PlayerPercepts>();
  (void)csf::representation_id<Odometry>();
  (void)csf::representation_id<TrackedObject>();
  (void)csf::representation_id<WorldModel>();
  (void)csf::representation_id<RoleState>();
  (void)csf::representation_id<MotionCommand>();
  (void)csf::representation_id<SkillSelection>();
  (void)csf::representation_id<AppliedCommand>();
  (void)csf::representation_id<BehaviorInputs>();
  (void)csf::representation_id<ActionState>();
  (void)csf::representation_id<TeamMessage>();
  (void)csf::representation_id<TeamInbox>();
  (void)csf::representation_id<TeamOutbox>();
  (void)csf::representation_id<RoleOutbox>();
  (void)csf::representation_id<SkillOutbox>();
  (void)csf::representation_id<TeamPaths>();
  (void)csf::representation_id<GameState>();
  return true;
}();

}  // namespace
