// The goalkeeper skills' common part (csf/goalkeeper/keeper_skill.hpp).
#include "csf/goalkeeper/keeper_skill.hpp"

#include <chrono>
#include <cmath>
#include <vector>

#include <csf/model/motion.hpp>
#include <csf/sim/config.hpp>
#include <csf/skills/body.hpp>
#include <csf/skills/skill_parameters.hpp>

namespace csf::goalkeeper {

namespace {

// The room the keeper leaves a teammate near it: its circle this far clear of the keeper's body.
constexpr double kTeammateMargin = 0.05;  // m

// Where the teammates are, as far as the world model knows it now (not merely remembered).
std::vector<Eigen::Vector2d> teammates_seen(const model::WorldModel& world) {
  std::vector<Eigen::Vector2d> out;
  for (const model::PlayerEstimate& mate : world.teammates) {
    if (mate.source != model::Source::remembered) out.push_back(mate.track.position());
  }
  return out;
}

}  // namespace

void declare_keeper_parameters(ComponentSpec& spec, double default_max_speed) {
  // The acceleration and turn-rate defaults are the simulated robot's drive limits.
  const sim::DriveLimits drive;
  skills::declare_field_parameter(spec);
  spec.parameter(ParameterSpec::real("max_speed", default_max_speed, "m/s",
                                     "translational speed limit along the goal line")
                     .range(0.05, 3.0))
      .parameter(ParameterSpec::real("max_acceleration", drive.max_acceleration, "m/s^2",
                                     "translational acceleration and braking limit")
                     .range(0.1, 10.0))
      .parameter(ParameterSpec::real("max_omega", drive.max_omega, "rad/s", "turn-rate limit")
                     .range(0.1, 10.0))
      .parameter(ParameterSpec::real("line_distance", 0.4, "m",
                                     "the keeper's line: its centre this far in front of the "
                                     "goal line")
                     .range(0.3, 1.0));
}

ComponentSpec keeper_spec(const std::string& name, const std::string& summary,
                          double default_max_speed) {
  ComponentSpec spec(name, ComponentKind::skill);
  spec.summary(summary);
  declare_keeper_parameters(spec, default_max_speed);
  return spec.requires_<model::WorldModel>().provides<model::MotionCommand>();
}

std::optional<Eigen::Vector2d> ball_position(const model::WorldModel& world) {
  if (!world.ball) return std::nullopt;
  const Eigen::Vector2d p = world.ball->track.position();
  if (!p.allFinite()) return std::nullopt;
  return p;
}

void KeeperSkill::configure(const Parameters& parameters) {
  geometry_ = keeper_geometry(skills::field_of(parameters), parameters.real("line_distance"));
  LineKeeperConfig config;
  config.limits.max_speed = parameters.real("max_speed");
  config.limits.max_acceleration = parameters.real("max_acceleration");
  config.limits.max_omega = parameters.real("max_omega");
  config.limits.max_angular_acceleration = sim::DriveLimits{}.max_angular_acceleration;
  config.line_x = geometry_.line_x;
  config.line_heading = line_heading();
  config.y_limit = geometry_.y_limit;
  keeper_.emplace(config);
  configure_tactic(parameters);
}

void KeeperSkill::start(Context& context) {
  // Continue from what the robot is doing (another goalkeeper skill may have been driving it),
  // so that the acceleration limits hold across a switch.
  const auto& self = context.read<model::WorldModel>().self.state;
  model::MotionCommand current;
  current.v = self(3);
  current.omega = self(4);
  keeper_->reset(current);
  held_y_.reset();
  restart();
}

void KeeperSkill::tick(Context& context) {
  const auto& world = context.read<model::WorldModel>();
  const double dt = std::chrono::duration<double>(context.period()).count();
  auto& command = context.write<model::MotionCommand>();
  const model::Pose2D pose = world.self.pose();
  // Without a pose the line means nothing: stop (within the braking limit) until localised.
  if (!world.localized) {
    command = keeper_->brake(dt);
    return;
  }
  std::optional<KeeperTarget> target = aim(world);
  if (target) {
    held_y_.reset();
  } else {
    if (!held_y_ && std::isfinite(pose.y)) held_y_ = pose.y;
    target = KeeperTarget{held_y_.value_or(0.0), std::nullopt};
  }
  const std::vector<Eigen::Vector2d> mates = teammates_seen(world);
  const double radius = skills::Body{}.radius();  // the keeper's and its teammates' circles
  target->y = room_y(geometry_, target->y, pose.y, mates, radius, kTeammateMargin);
  // Turning to a tactic's heading swings the keeper's corners out to its own circle: not with
  // a teammate that close, whose room to turn it would take (match logs: turned to the corner,
  // it blocked a field player pinned beside it).
  if (target->heading) {
    const double clear = 2 * radius + kTeammateMargin;
    const Eigen::Vector2d at(geometry_.line_x, target->y);
    for (const Eigen::Vector2d& mate : mates) {
      if ((mate - at).norm() < clear || (mate - pose.position()).norm() < clear) {
        target->heading.reset();
        break;
      }
    }
  }
  command = keeper_->step(pose, *target, dt);
}

std::optional<KeeperTarget> KeeperSkill::block(const model::WorldModel& world) const {
  const auto ball = ball_position(world);
  if (!ball) return std::nullopt;
  return KeeperTarget{block_y(geometry_, *ball), std::nullopt};
}

}  // namespace csf::goalkeeper
