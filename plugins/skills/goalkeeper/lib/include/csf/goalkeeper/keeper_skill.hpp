#pragma once
// What the six goalkeeper skills share: their common parameters, and a base class that reads
// the world model, asks the tactic for a target on the keeper's line and lets the LineKeeper
// drive there. A tactic only says where to stand (and, at its target, which way to face).
//
//   class GoalieBlock final : public csf::goalkeeper::KeeperSkill {
//    public:
//     static csf::ComponentSpec describe() { return keeper_spec("GoalieBlock", "...", 1.0); }
//    private:
//     std::optional<KeeperTarget> aim(const csf::model::WorldModel& world) override { ... }
//   };
#include <Eigen/Core>
#include <optional>
#include <string>

#include <csf/component.hpp>
#include <csf/model/world_model.hpp>
#include <csf/parameters.hpp>

#include "csf/goalkeeper/keeper_geometry.hpp"
#include "csf/goalkeeper/line_keeper.hpp"

namespace csf::goalkeeper {

/// Declares `field`, `max_speed` (with the given default), `max_acceleration`, `max_omega` and
/// `line_distance`.
void declare_keeper_parameters(ComponentSpec& spec, double default_max_speed);

/// A goalkeeper skill's declaration: the keeper parameters, requires csf.model.WorldModel,
/// provides csf.model.MotionCommand. Tactics add their own parameters.
ComponentSpec keeper_spec(const std::string& name, const std::string& summary,
                          double default_max_speed);

/// The ball's position if the world model has a usable (finite) one.
std::optional<Eigen::Vector2d> ball_position(const model::WorldModel& world);

class KeeperSkill : public Skill {
 public:
  void configure(const Parameters& parameters) final;
  void start(Context& context) final;
  void tick(Context& context) final;

 protected:
  /// The tactic's target this cycle, for a localised keeper; nullopt when it has nothing to aim
  /// at (no ball): the keeper then holds the place on its line where that began.
  virtual std::optional<KeeperTarget> aim(const model::WorldModel& world) = 0;
  /// Reads the tactic's own parameters (after the common ones); throws csf::Error for values
  /// that are in range one by one but not together.
  virtual void configure_tactic(const Parameters&) {}
  /// Forgets the tactic's state when the skill is started again.
  virtual void restart() {}

  const KeeperGeometry& geometry() const { return geometry_; }
  const LineKeeper& keeper() const { return *keeper_; }
  /// (b), which the other tactics fall back to: the block point, nullopt without a ball.
  std::optional<KeeperTarget> block(const model::WorldModel& world) const;

 private:
  KeeperGeometry geometry_;
  std::optional<LineKeeper> keeper_;
  std::optional<double> held_y_;  // where it holds while it has nothing to aim at
};

}  // namespace csf::goalkeeper
