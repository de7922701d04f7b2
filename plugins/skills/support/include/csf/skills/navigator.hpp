#pragma once
// The path-following core of the skills that drive somewhere (GoToPos, GoToBall,
// LeavePenaltyArea, ...): plan a collision-free path (OMPL + FCL, only when needed), coordinate it
// with the teammates' shared paths (paper IV-C: the lower-priority player slows down or waits),
// follow it with a differential drive, and say what to announce to the teammates.
//
//   csf::skills::Navigator nav(config);               // in the skill's configure()
//   nav.reset();                                      // in start()
//   const auto s = nav.step({field, world, target, role, paths, now});   // in tick()
//   ctx.write<MotionCommand>() = s.command;
//   ctx.write<SkillOutbox>().messages.push_back(announcement_message(s));
#include <Eigen/Core>
#include <optional>
#include <vector>

#include <csf/component.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/role.hpp>
#include <csf/model/team_message.hpp>
#include <csf/model/world_model.hpp>
#include <csf/planning/coordination.hpp>
#include <csf/planning/follower.hpp>
#include <csf/planning/replanner.hpp>
#include <csf/sim/field.hpp>
#include <csf/time.hpp>

namespace csf::skills {

struct NavigatorConfig {
  planning::PlannerConfig planner;
  planning::ReplanConfig replan;
  planning::FollowerConfig follower;
  planning::CoordinationConfig coordination;
  // Path coordination on (the default) or off. A teammate that outranks this player and
  // announces a path is left out of its planning scene either way (where it stands now is not
  // where it will be: coordination handles it); lower-ranked teammates stay obstacles, they
  // yield. Off is an ablation for experiments: then nothing keeps the two apart.
  bool coordinate = true;
  double heading_tolerance = 0.1;  // rad: at the target, turn until this close to the heading
};

struct NavigationRequest {
  const sim::Field* field = nullptr;         // required
  const model::WorldModel* world = nullptr;  // required
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  std::optional<double> heading;  // rad: turn to it once at the target; none: stop there
  model::Role role = model::Role::none;
  const model::TeamPaths* teammates = nullptr;  // none: no coordination
  TimePoint now{};
  // The skill's own obstacles, added to the scene (GoToBall: the ball, so that the path to the
  // spot behind it goes around it).
  std::vector<planning::Disc> extra_obstacles;
  // No collision-free path (robots all round, the goal boxed in): drive straight at the goal,
  // slowly, pushing through, instead of standing. For LeavePenaltyArea, where standing breaks
  // the 10-seconds rule.
  bool push_when_blocked = false;
  // A target close behind the robot: back straight towards it instead of turning first. For
  // LeavePenaltyArea: a player pinned by opponents often cannot turn, and its exit was behind
  // it (match logs: it turned to and fro on the spot until the 10 seconds were over).
  bool may_reverse = false;
  // Regions the robot's circle keeps out of, planned around like walls (GoToPos, GoToBall: the
  // own penalty area, which is the keeper's; field players that went in were pushed deeper in
  // by opponents and broke the 10-seconds rule). A target inside one is replaced by the nearest
  // point outside on the way back to the robot; a robot that starts in one steps out first.
  std::vector<planning::Block> keep_out;
};

struct NavigationStep {
  model::MotionCommand command;  // stop unless there is a path
  planning::Update update = planning::Update::failed;
  std::optional<planning::PlanError> error;
  planning::CoordinationAdvice advice;             // speed_scale 1 without coordination
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();  // the target, or the free point used for it
  bool arrived = false;                            // at the goal (and the heading, if any)
  // The path from the robot's position, as teammates should hear it; empty after a failure.
  model::PathAnnouncement announcement;
};

class Navigator {
 public:
  /// Throws std::invalid_argument for an invalid planner configuration.
  explicit Navigator(NavigatorConfig config = {});

  /// One cycle. With the target inside an obstacle it heads for the nearest free point between
  /// the target and the robot; obstacles the robot itself overlaps (an estimate off by a few
  /// centimetres, a robot touching it) are left out, so it can still plan away from them.
  NavigationStep step(const NavigationRequest& request);

  /// Forget the path and the last command (a skill's start()).
  void reset();

  const NavigatorConfig& config() const { return config_; }
  const planning::Polyline& path() const { return replanner_.path(); }

 private:
  NavigatorConfig config_;
  planning::Replanner replanner_;
  planning::PathFollower follower_;
  // The last step backed (may_reverse). The follower ramps from its last command, which it
  // keeps in the frame it drove in: on a change of direction it starts from rest.
  bool reversing_ = false;
};

/// A request to `target` filled in as every navigating skill does: the field and the world
/// model, the player's role (csf.model.RoleState) and the teammates' paths
/// (csf.model.TeamPaths) from the context, which the skill must require, and the time.
NavigationRequest navigation_request(Context& context, const sim::Field& field,
                                     const model::WorldModel& world, const Eigen::Vector2d& target);

/// The team message that announces a step's path (nothing to send after a failure).
std::optional<model::TeamMessage> announcement_message(const NavigationStep& step);

/// A teammate's announced path as the coordination sees it at `now`: advanced along the path by
/// the distance the teammate covered since it was sent.
planning::SharedPath shared_path(const model::TeammatePath& teammate, TimePoint now);

}  // namespace csf::skills
