// WaitForPass (paper V-B): "in offensive play a supporting player may also take a position from
// where it should be able to score a goal directly. Once in such a position, it signals to its
// teammates that it is waiting to get the ball passed." The spot is chosen every cycle
// (pass_position.hpp) and kept unless another is clearly better; the player drives there on a
// coordinated path (Navigator) facing the ball, and once there sends a pass request through
// csf.model.SkillOutbox every cycle, for at most `max_wait` (then it stops signalling: the ball
// owner did not pass). docs/skills.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <vector>

#include <csf/model/motion.hpp>
#include <csf/model/role.hpp>
#include <csf/model/team_message.hpp>
#include <csf/model/world_model.hpp>
#include <csf/plugin.hpp>
#include <csf/skills/navigator.hpp>
#include <csf/skills/skill_parameters.hpp>

#include "pass_position.hpp"

namespace {

namespace wfp = csf::skills::wait_for_pass;
using csf::ParameterSpec;

class WaitForPass final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec("WaitForPass", csf::ComponentKind::skill);
    spec.summary("Takes a position to score from and signals that it waits for a pass");
    csf::skills::declare_navigating_skill(spec, 0.8);
    spec.parameter(ParameterSpec::real("max_wait", 5.0, "s",
                                       "stop signalling after waiting this long at the spot")
                       .range(0.5, 60))
        .parameter(ParameterSpec::real("arrived_within", 0.3, "m",
                                       "closer to the spot than this counts as there")
                       .range(0.05, 1.0))
        .parameter(ParameterSpec::real("switch_margin", 0.1, "rad",
                                       "a new spot must see this much more of the goal")
                       .range(0.0, 1.0));
    return spec;
  }

  void configure(const csf::Parameters& p) override {
    field_ = csf::skills::field_of(p);
    navigator_.emplace(csf::skills::navigator_config(p));
    max_wait_ = p.real("max_wait");
    arrived_within_ = p.real("arrived_within");
    switch_margin_ = p.real("switch_margin");
  }

  void start(csf::Context&) override {
    navigator_->reset();
    spot_.reset();
    waiting_since_.reset();
  }

  void tick(csf::Context& context) override {
    const auto& world = context.read<csf::model::WorldModel>();
    auto& outbox = context.write<csf::model::SkillOutbox>();
    outbox.messages.clear();
    if (!world.ball || !world.localized) return;  // the default command: stand still
    const Eigen::Vector2d self = world.self.position();
    const Eigen::Vector2d ball = world.ball->track.position();
    choose_spot(world, self, ball);
    if (!spot_) return;  // nowhere to score from: wait where it is

    csf::skills::NavigationRequest request =
        csf::skills::navigation_request(context, field_, world, spot_->point);
    request.heading = std::atan2(ball.y() - spot_->point.y(), ball.x() - spot_->point.x());
    const auto step = navigator_->step(request);
    context.write<csf::model::MotionCommand>() = step.command;
    if (auto message = csf::skills::announcement_message(step)) {
      outbox.messages.push_back(std::move(*message));
    }

    if ((self - spot_->point).norm() > arrived_within_) {
      waiting_since_.reset();
      return;
    }
    if (!waiting_since_) waiting_since_ = context.now();
    const double waited = std::chrono::duration<double>(context.now() - *waiting_since_).count();
    if (waited > max_wait_) return;  // the ball owner did not pass: stop asking
    csf::model::TeamMessage signal;
    signal.pass_request = csf::model::PassRequest{spot_->point};
    outbox.messages.push_back(std::move(signal));
  }

 private:
  void choose_spot(const csf::model::WorldModel& world, const Eigen::Vector2d& self,
                   const Eigen::Vector2d& ball) {
    std::vector<csf::fields::Disc> robots;
    for (const auto* list : {&world.teammates, &world.opponents}) {
      for (const auto& r : *list) robots.push_back({r.track.position(), 0.31});
    }
    const auto best = wfp::best_pass_position(field_, self, ball, robots);
    if (!best) {
      spot_.reset();
      return;
    }
    // Keep the spot while it still works and nothing is clearly better: a spot that moves with
    // every robot's step would never be reached.
    if (spot_) {
      const auto current = wfp::evaluate_pass_position(field_, spot_->point, self, ball, robots);
      if (current && best->free_goal_angle < current->free_goal_angle + switch_margin_) {
        spot_ = current;
        return;
      }
    }
    spot_ = best;
    waiting_since_.reset();
  }

  csf::sim::Field field_;
  std::optional<csf::skills::Navigator> navigator_;
  double max_wait_ = 5.0;
  double arrived_within_ = 0.3;
  double switch_margin_ = 0.1;
  std::optional<wfp::PassPosition> spot_;
  std::optional<csf::TimePoint> waiting_since_;
};

}  // namespace

CSF_PLUGIN("csf_skill_wait_for_pass", "0.1.0");
CSF_COMPONENT(WaitForPass);
