// GoalieIntercept, tactic (c) of Fig. 13: for a fast ball, move to where it is expected to cross
// the keeper's line, from the ball track's position and velocity (a ball rolling straight and
// slowing at ball_deceleration, the ball filter's model). As in the paper the target is blended
// with the block point by the ball's speed towards the goal, so that the keeper moves smoothly
// from blocking to intercepting; a ball that moves away or stops short is blocked. The crossing
// is trusted as far as the track's heading is: a fresh ball track has a heading it has not
// learnt yet (σθ ≈ 1.3 rad, its velocity pointing along x), and in matches the keeper ran to
// where such a ball would never go. Crossing and block point are weighted by their inverse
// variances across the line: the crossing's grows with σθ, the block point's with the spread of
// shots about the bisector; both with the distance, so the two angles decide.
#include <algorithm>
#include <cmath>

#include <csf/error.hpp>
#include <csf/plugin.hpp>

#include "csf/goalkeeper/keeper_skill.hpp"

namespace {

using csf::ParameterSpec;
using namespace csf::goalkeeper;

class GoalieIntercept final : public KeeperSkill {
 public:
  static csf::ComponentSpec describe() {
    csf::ComponentSpec spec = keeper_spec(
        "GoalieIntercept", "Goalkeeper: moves to where a fast ball will cross its line", 1.5);
    // The network selects this skill once the ball comes at the goal faster than 0.5 to
    // 1.2 m/s (ball_fast_to_goal). The blend inside ramps lower, from 0.3 to 1 m/s: a ball
    // slows as it rolls in (0.4 m/s² takes 0.5 m/s off in 1.25 s), and a shot that will reach
    // the line at 1 m/s must not pull the keeper off the point where it crosses.
    spec.parameter(ParameterSpec::real("blend_start", 0.3, "m/s",
                                       "speed towards the goal below which it only blocks")
                       .range(0.0, 3.0))
        .parameter(ParameterSpec::real("blend_full", 1.0, "m/s",
                                       "speed towards the goal from which it only intercepts")
                       .range(0.05, 5.0))
        .parameter(ParameterSpec::real("ball_deceleration", 0.4, "m/s^2",
                                       "rolling deceleration of the ball (0: it never stops)")
                       .range(0.0, 5.0))
        .parameter(ParameterSpec::real("shot_spread", 0.3, "rad",
                                       "spread of shots' directions about the block point's "
                                       "bisector")
                       .range(0.01, 1.5));
    return spec;
  }

 private:
  void configure_tactic(const csf::Parameters& p) override {
    blend_start_ = p.real("blend_start");
    blend_full_ = p.real("blend_full");
    deceleration_ = p.real("ball_deceleration");
    shot_spread_ = p.real("shot_spread");
    if (!(blend_full_ > blend_start_)) {
      throw csf::Error(csf::ErrorCode::parameter_range,
                       "GoalieIntercept: blend_full must be greater than blend_start");
    }
  }

  std::optional<KeeperTarget> aim(const csf::model::WorldModel& world) override {
    auto target = block(world);
    if (!target) return std::nullopt;
    const Eigen::Vector2d ball = world.ball->track.position();
    const Eigen::Vector2d velocity = ball_velocity(world.ball->track);
    const auto crossing = ball_crossing_y(geometry(), ball, velocity, deceleration_);
    if (!crossing) return target;
    const double sigma_heading = std::sqrt(std::max(0.0, world.ball->track.covariance(2, 2)));
    const double trust =
        shot_spread_ * shot_spread_ / (shot_spread_ * shot_spread_ + sigma_heading * sigma_heading);
    const double w = trust * intercept_weight(speed_to_goal(velocity), blend_start_, blend_full_);
    target->y = (1.0 - w) * target->y + w * clamp_to_line(geometry(), *crossing);
    return target;
  }

  double blend_start_ = 0.3;
  double blend_full_ = 1.0;
  double deceleration_ = 0.4;
  double shot_spread_ = 0.3;
};

}  // namespace

CSF_COMPONENT(GoalieIntercept);
