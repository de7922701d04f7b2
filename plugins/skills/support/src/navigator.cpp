// Navigator (csf/skills/navigator.hpp).
#include "csf/skills/navigator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <csf/planning/polyline.hpp>

#include "csf/skills/field_scene.hpp"

namespace csf::skills {

namespace {

constexpr double kGoalSearchStep = 0.05;  // m, back from an occupied target towards the robot
constexpr double kEscapeStep = 0.4;       // m, the length of the way out of a too-close start
constexpr double kEscapeScale = 0.5;      // of the speed limit, on the way out
constexpr double kPushScale = 0.6;        // of the speed limit, pushing through without a path
// may_reverse: a target this close and this far off the heading is backed to.
constexpr double kReverseReach = 1.0;  // m
constexpr double kReverseAngle = 2.0;  // rad

// The closest point of a block to `p`.
Eigen::Vector2d closest_point(const planning::Block& b, const Eigen::Vector2d& p) {
  return {std::clamp(p.x(), b.min.x(), b.max.x()), std::clamp(p.y(), b.min.y(), b.max.y())};
}

// A short straight path from `start` directly away from the nearest wall or obstacle (towards
// the centre of the bounds if `start` is inside something).
planning::Polyline escape_path(const planning::Scene& scene, const Eigen::Vector2d& start) {
  Eigen::Vector2d nearest = start;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& w : scene.walls) {
    const Eigen::Vector2d q = closest_point(w, start);
    if ((q - start).norm() < best) best = (q - start).norm(), nearest = q;
  }
  for (const auto& d : scene.obstacles) {
    const double gap = (d.centre - start).norm() - d.radius;
    if (gap < best) best = gap, nearest = d.centre;
  }
  Eigen::Vector2d away = start - nearest;
  if (away.norm() < 1e-9) away = (scene.bounds.min + scene.bounds.max) / 2 - start;
  if (away.norm() < 1e-9) away = Eigen::Vector2d::UnitX();
  return {start, start + kEscapeStep * away.normalized()};
}

// The nearest point to `target` on the segment back to `start` where the robot may stand.
Eigen::Vector2d free_goal(const planning::PathPlanner& planner, const planning::Scene& scene,
                          const Eigen::Vector2d& start, const Eigen::Vector2d& target) {
  if (planner.point_free(scene, target)) return target;
  const Eigen::Vector2d back = start - target;
  const double length = back.norm();
  for (double s = kGoalSearchStep; s < length; s += kGoalSearchStep) {
    const Eigen::Vector2d p = target + back * (s / length);
    if (planner.point_free(scene, p)) return p;
  }
  return start;
}

}  // namespace

Navigator::Navigator(NavigatorConfig config)
    : config_(std::move(config)),
      replanner_(config_.planner, config_.replan),
      follower_(config_.follower) {
  if (!(config_.heading_tolerance > 0.0)) {
    throw std::invalid_argument("heading_tolerance must be positive");
  }
}

void Navigator::reset() {
  replanner_.reset();
  follower_.reset();
  reversing_ = false;
}

planning::SharedPath shared_path(const model::TeammatePath& teammate, TimePoint now) {
  planning::SharedPath out;
  out.robot = teammate.player;
  out.role = teammate.path.role;
  out.speed = teammate.path.speed;
  const planning::Polyline& sent = teammate.path.waypoints;
  const double age = std::max(0.0, std::chrono::duration<double>(now - teammate.sent).count());
  const Eigen::Vector2d now_at = planning::point_at(sent, teammate.path.speed * age);
  out.waypoints = planning::remaining(sent, now_at);
  return out;
}

NavigationStep Navigator::step(const NavigationRequest& request) {
  if (request.field == nullptr || request.world == nullptr) {
    throw std::invalid_argument("Navigator::step needs a field and a world model");
  }
  const model::WorldModel& world = *request.world;
  const model::Pose2D pose = world.self.pose();
  const Eigen::Vector2d start = pose.position();
  const auto own_player = static_cast<std::uint32_t>(world.self.player);

  // The teammates' paths now, and which of them outrank this player.
  const double speed = config_.follower.limits.max_speed;
  planning::SharedPath own{own_player, request.role, {}, speed};
  std::vector<planning::SharedPath> teammates;
  SceneOptions options;
  options.robot_radius = config_.coordination.robot_radius;
  if (request.teammates != nullptr) {
    for (const auto& t : request.teammates->paths) {
      if (t.player == world.self.player) continue;
      teammates.push_back(shared_path(t, request.now));
      if (planning::outranks(teammates.back(), own)) options.skip_teammates.insert(t.player);
    }
  }
  planning::Scene scene = world_scene(*request.field, world, options);
  scene.obstacles.insert(scene.obstacles.end(), request.extra_obstacles.begin(),
                         request.extra_obstacles.end());
  scene.walls.insert(scene.walls.end(), request.keep_out.begin(), request.keep_out.end());
  // Discs the robot overlaps: it cannot be inside them, so the estimate is off or they touch;
  // keeping them would make every start invalid and the robot would never move away.
  const double clearance = config_.planner.robot_radius + config_.planner.safety_margin;
  std::erase_if(scene.obstacles, [&](const planning::Disc& d) {
    return (d.centre - start).norm() < d.radius + clearance;
  });

  NavigationStep out;
  out.goal = free_goal(replanner_.planner(), scene, start, request.target);
  const planning::ReplanOutcome outcome = replanner_.update(scene, start, out.goal);
  out.update = outcome.update;
  out.error = outcome.error;
  const planning::Polyline& path = replanner_.path();
  own.waypoints = path.empty() ? planning::Polyline{} : planning::remaining(path, start);

  if (config_.coordinate && !own.waypoints.empty() && !teammates.empty()) {
    out.advice = planning::coordinate(own, teammates, config_.coordination);
  }
  if (outcome.error == planning::PlanError::start_invalid) {
    // Closer to a wall or pole than the planner's circle allows (the body is smaller than that
    // circle, so the robot can stand there): no path starts here. Step straight away from the
    // nearest wall or obstacle, slowly, until a plan can start again.
    out.command = follower_.step(pose, escape_path(scene, start), kEscapeScale);
    return out;
  }
  const Eigen::Vector2d to_target = request.target - start;
  const bool reverse =
      request.may_reverse && to_target.norm() > config_.follower.goal_tolerance &&
      to_target.norm() < kReverseReach &&
      std::abs(model::normalize_angle(std::atan2(to_target.y(), to_target.x()) - pose.theta)) >
          (reversing_ ? kReverseAngle - 0.3 : kReverseAngle);  // hysteresis: no dithering
  if (reverse != reversing_) follower_.reset();
  reversing_ = reverse;
  if (reverse) {
    // The follower drives the robot's back as its front: a pose turned half round, the
    // translation negated.
    const model::Pose2D back{pose.x, pose.y, model::normalize_angle(pose.theta + std::numbers::pi)};
    out.command = follower_.step(back, {start, request.target}, path.empty() ? kPushScale : 1.0);
    out.command.v = -out.command.v;
    return out;
  }
  if (path.empty() && request.push_when_blocked &&
      (start - request.target).norm() > config_.follower.goal_tolerance) {
    out.command = follower_.step(pose, {start, request.target}, kPushScale);
    return out;
  }
  out.command = follower_.step(pose, path, out.advice.speed_scale);
  out.arrived = follower_.arrived() ||
                (path.empty() && (start - out.goal).norm() < config_.follower.goal_tolerance);
  if (out.arrived && request.heading) {
    // At the target: turn on the spot to the requested heading.
    const double error = model::normalize_angle(*request.heading - pose.theta);
    const double max_omega = config_.follower.limits.max_omega;
    out.command.v = 0.0;
    out.command.omega = std::clamp(config_.follower.turn_gain * error, -max_omega, max_omega);
    out.arrived = std::abs(error) <= config_.heading_tolerance;
    if (out.arrived) out.command.omega = 0.0;
    follower_.reset(out.command);
  }
  // Announce the path while there is one to drive; a robot that arrived, or has none, says
  // nothing, and its teammates soon plan around it as an ordinary obstacle.
  if (!follower_.arrived() && planning::length(own.waypoints) > config_.follower.goal_tolerance) {
    out.announcement.role = request.role;
    out.announcement.waypoints = planning::thinned(own.waypoints, model::kMaxPathWaypoints);
    out.announcement.speed = speed * out.advice.speed_scale;
  }
  return out;
}

NavigationRequest navigation_request(Context& context, const sim::Field& field,
                                     const model::WorldModel& world,
                                     const Eigen::Vector2d& target) {
  NavigationRequest request;
  request.field = &field;
  request.world = &world;
  request.target = target;
  request.role = context.read<model::RoleState>().role;
  request.teammates = &context.read<model::TeamPaths>();
  request.now = context.now();
  return request;
}

std::optional<model::TeamMessage> announcement_message(const NavigationStep& step) {
  if (step.announcement.waypoints.empty()) return std::nullopt;
  model::TeamMessage message;
  message.path = step.announcement;
  return message;
}

}  // namespace csf::skills
