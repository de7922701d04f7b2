// GoalieSearchBall, tactic (a) of Fig. 13: the ball is unknown. The keeper alternately moves a
// little closer to the goal centre along its line (step_to_centre) and rotates left and right
// (by sweep from the line heading), sweeping its side-mounted camera over the field; then it
// turns back to the line heading and takes the next step. At the centre it only sweeps.
#include <cmath>
#include <numbers>

#include <csf/plugin.hpp>

#include "csf/goalkeeper/keeper_skill.hpp"

namespace {

using csf::ParameterSpec;
using namespace csf::goalkeeper;

class GoalieSearchBall final : public KeeperSkill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec = keeper_spec(
        "GoalieSearchBall",
        "Goalkeeper: steps towards the goal centre and sweeps left and right looking for the ball",
        0.5);
    spec.parameter(ParameterSpec::real("step_to_centre", 0.1, "m",
                                       "how far it moves towards the goal centre between sweeps")
                       .range(0.01, 0.5))
        .parameter(ParameterSpec::real("sweep", std::numbers::pi / 3, "rad",
                                       "how far it turns left and right of the line heading")
                       .range(std::numbers::pi / 18, std::numbers::pi / 2));
    return spec;
  }

 private:
  enum class Phase { step, sweep_left, sweep_right };

  void configure_tactic(const csf::Parameters& p) override {
    step_ = p.real("step_to_centre");
    sweep_ = p.real("sweep");
  }

  void restart() override {
    phase_ = Phase::step;
    stand_.reset();
  }

  std::optional<KeeperTarget> aim(const csf::model::WorldModel& world) override {
    // Where this round stands: one step nearer the centre than where the round began.
    if (!stand_) {
      const double y = clamp_to_line(geometry(), world.self.pose().y);
      if (!std::isfinite(y)) return std::nullopt;  // no usable pose: hold (the keeper brakes)
      stand_ = y - std::copysign(std::min(step_, std::abs(y)), y);
    }
    // The keeper reports the last step's target reached; then the round moves on.
    if (keeper().at_target()) advance();
    return KeeperTarget{*stand_, heading_of(phase_)};
  }

  void advance() {
    switch (phase_) {
      case Phase::step:
        phase_ = Phase::sweep_left;
        break;
      case Phase::sweep_left:
        phase_ = Phase::sweep_right;
        break;
      case Phase::sweep_right:
        phase_ = Phase::step;
        stand_ = *stand_ - std::copysign(std::min(step_, std::abs(*stand_)), *stand_);
        break;
    }
  }

  std::optional<double> heading_of(Phase phase) const {
    switch (phase) {
      case Phase::step:
        return std::nullopt;  // the line heading
      case Phase::sweep_left:
        return csf::model::normalize_angle(line_heading() + sweep_);
      case Phase::sweep_right:
        return csf::model::normalize_angle(line_heading() - sweep_);
    }
    return std::nullopt;
  }

  double step_ = 0.1;
  double sweep_ = std::numbers::pi / 3;
  Phase phase_ = Phase::step;
  std::optional<double> stand_;  // m, the y of this round
};

}  // namespace

CSF_COMPONENT(GoalieSearchBall);
