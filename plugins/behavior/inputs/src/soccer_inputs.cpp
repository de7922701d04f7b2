// SoccerInputs (csf/behavior/soccer_inputs.hpp). The definitions are listed in docs/behavior.md.
#include "csf/behavior/soccer_inputs.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <csf/error.hpp>
#include <csf/fields/geometry_goal.hpp>
#include <csf/skills/field_scene.hpp>

namespace csf::behavior {

namespace {

double seconds(Duration d) {
  return std::chrono::duration<double>(d).count();
}

double truth(bool b) {
  return b ? 1.0 : 0.0;
}

// The bearing of a field point in the robot's frame, (−π, π].
double bearing(const model::Pose2D& self, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - self.position();
  return model::normalize_angle(std::atan2(d.y(), d.x()) - self.theta);
}

double direction(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return std::atan2(d.y(), d.x());
}

// The nearest of `robots` to `p`, or nothing.
const model::PlayerEstimate* nearest(const std::vector<model::PlayerEstimate>& robots,
                                     const Eigen::Vector2d& p) {
  const model::PlayerEstimate* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& r : robots) {
    const double d = (r.track.position() - p).norm();
    if (d < best_d) {
      best_d = d;
      best = &r;
    }
  }
  return best;
}

}  // namespace

void SoccerInputsConfig::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0))
      throw Error(ErrorCode::parameter_range, std::string(name) + " must be positive");
  };
  positive(robot_radius, "robot_radius");
  positive(ball_lost_after, "ball_lost_after");
  positive(far, "far");
  positive(stall_min_speed, "stall_min_speed");
  positive(stall_min_omega, "stall_min_omega");
  positive(pass_request_timeout, "pass_request_timeout");
  positive(kick_off_radius, "kick_off_radius");
  positive(kick_off_time, "kick_off_time");
  if (!(have_ball_tolerance >= 0.0)) {
    throw Error(ErrorCode::parameter_range, "have_ball_tolerance must not be negative");
  }
  if (!(stall_progress > 0.0 && stall_progress < 1.0)) {
    throw Error(ErrorCode::parameter_range, "stall_progress must be in (0, 1)");
  }
}

SoccerInputs::SoccerInputs(SoccerInputsConfig config) : config_(std::move(config)) {
  config_.validate();
}

void SoccerInputs::receive(const model::TeamMessage& message, TimePoint arrived) {
  if (message.pass_request && message.header.sender != model::kGlobalIntegrator &&
      message.header.sender != config_.goalkeeper_number) {
    last_pass_request_ = arrived;
  }
}

void SoccerInputs::update(const model::WorldModel& world, const model::RoleState& role,
                          const model::Odometry* odometry, const model::AppliedCommand* applied,
                          TimePoint now, model::BehaviorInputs& out) {
  out.stamp = now;
  ball_inputs(world, now, out);
  goal_inputs(world, out);
  obstacle_inputs(world, out);
  timers(world, odometry, applied, now, out);
  game_inputs(world, now, out);

  const model::Pose2D self = world.self.pose();
  out.set("role_active", truth(role.role == model::Role::active));
  out.set("role_strategic", truth(role.role == model::Role::strategic));
  out.set("role_support", truth(role.role == model::Role::support));
  if (role.role == model::Role::none) {
    out.set("self.preferred_pose_distance", config_.far);
    out.set("self.preferred_pose_angle", 0.0);
  } else {
    const model::Pose2D& p = role.preferred_pose[static_cast<std::size_t>(role.role)];
    out.set("self.preferred_pose_distance", (p.position() - self.position()).norm());
    out.set("self.preferred_pose_angle", model::normalize_angle(p.theta - self.theta));
  }
  out.set("teammate_waiting_for_pass",
          truth(last_pass_request_ &&
                seconds(now - *last_pass_request_) <= config_.pass_request_timeout));
  out.set("bump_defense_enabled", truth(config_.bump_defense));
  out.set("opponent_heading_tactics", truth(config_.opponent_heading_tactics));
}

void SoccerInputs::ball_inputs(const model::WorldModel& world, TimePoint now,
                               model::BehaviorInputs& out) {
  const sim::Field& field = config_.field;
  const model::Pose2D self = world.self.pose();
  const Eigen::Vector2d own_goal(-field.half_length(), 0.0);
  const Eigen::Vector2d opp_goal(field.half_length(), 0.0);
  const double age = world.ball ? seconds(now - world.ball->track.stamp) : config_.far;
  const bool seen = world.ball && age <= config_.ball_lost_after;
  out.set("ball_seen", truth(seen));
  out.set("ball.age", std::max(0.0, age));
  if (!seen) {
    for (const char* name : {"ball.distance", "ball.to_own_goal", "ball.to_opponent_goal",
                             "opponent.ball_distance", "teammate.ball_distance"}) {
      out.set(name, config_.far);
    }
    for (const char* name :
         {"ball.angle", "ball.speed", "ball.confidence", "have_ball", "ball_in_opp_goal",
          "ball_in_own_goal", "ball.speed_to_own_goal", "ball.own_goal_angle",
          "opponent.heading_to_own_goal", "opponent.ball_line_to_own_goal"}) {
      out.set(name, 0.0);
    }
    return;
  }
  const model::TrackedObject& ball = world.ball->track;
  const Eigen::Vector2d b = ball.position();
  out.set("ball.distance", (b - self.position()).norm());
  out.set("ball.angle", bearing(self, b));
  const double speed = std::abs(ball.state(3));
  out.set("ball.speed", speed);
  const double spread = std::sqrt(std::max(0.0, ball.covariance(0, 0) + ball.covariance(1, 1)));
  out.set("ball.confidence", std::clamp(1.0 - spread, 0.0, 1.0));  // 0 at 1 m spread
  out.set("ball.to_own_goal", (b - own_goal).norm());
  out.set("ball.to_opponent_goal", (b - opp_goal).norm());
  out.set("have_ball",
          truth(skills::ball_in_mouth(config_.body, self, b, config_.have_ball_tolerance)));
  const double mouth = field.goal_width / 2;
  out.set("ball_in_opp_goal", truth(b.x() > field.half_length() && std::abs(b.y()) < mouth));
  out.set("ball_in_own_goal", truth(b.x() < -field.half_length() && std::abs(b.y()) < mouth));
  // Velocity along −x (towards the own goal line); θ of a ball track is its direction of travel.
  out.set("ball.speed_to_own_goal", -ball.state(3) * std::cos(ball.state(2)));
  out.set("ball.own_goal_angle", std::atan2(b.y(), b.x() - own_goal.x()));

  const model::PlayerEstimate* opponent = nearest(world.opponents, b);
  const model::PlayerEstimate* teammate = nearest(world.teammates, b);
  out.set("opponent.ball_distance",
          opponent ? (opponent->track.position() - b).norm() : config_.far);
  out.set("teammate.ball_distance",
          teammate ? (teammate->track.position() - b).norm() : config_.far);
  if (opponent) {
    const Eigen::Vector2d o = opponent->track.position();
    const double to_goal = direction(o, own_goal);
    out.set("opponent.heading_to_own_goal",
            model::normalize_angle(opponent->track.state(2) - to_goal));
    out.set("opponent.ball_line_to_own_goal", model::normalize_angle(direction(o, b) - to_goal));
  } else {
    out.set("opponent.heading_to_own_goal", std::numbers::pi);
    out.set("opponent.ball_line_to_own_goal", std::numbers::pi);
  }
}

void SoccerInputs::goal_inputs(const model::WorldModel& world, model::BehaviorInputs& out) const {
  const sim::Field& field = config_.field;
  const model::Pose2D self = world.self.pose();
  const Eigen::Vector2d opp_goal(field.half_length(), 0.0);
  const Eigen::Vector2d own_goal(-field.half_length(), 0.0);
  out.set("goal.distance", (opp_goal - self.position()).norm());
  out.set("goal.angle", bearing(self, opp_goal));
  out.set("own_goal.distance", (own_goal - self.position()).norm());
  // The widest opening seen from the ball (from the robot without a ball estimate), past every
  // other robot, for the whole ball.
  const Eigen::Vector2d viewer = world.ball ? world.ball->track.position() : self.position();
  std::vector<fields::Disc> discs;
  for (const auto* list : {&world.teammates, &world.opponents}) {
    for (const auto& r : *list) discs.push_back({r.track.position(), config_.robot_radius});
  }
  const fields::GoalMouth mouth{{field.half_length(), -field.goal_width / 2},
                                {field.half_length(), field.goal_width / 2}};
  const fields::GoalView view =
      fields::free_goal_intervals(viewer, mouth, discs, config_.body.ball_radius);
  out.set("goal.free_angle", view.widest ? view.widest->width : 0.0);
}

void SoccerInputs::obstacle_inputs(const model::WorldModel& world,
                                   model::BehaviorInputs& out) const {
  const sim::Field& field = config_.field;
  const skills::Body& body = config_.body;
  const model::Pose2D self = world.self.pose();
  // Along the heading, in a corridor as wide as the robot: other robots, then the border.
  double ahead = config_.far;
  double nearest_opponent = config_.far;
  for (const auto* list : {&world.teammates, &world.opponents}) {
    for (const auto& r : *list) {
      const Eigen::Vector2d l = self.to_local(r.track.position());
      if (l.x() > 0.0 && std::abs(l.y()) < body.width / 2 + config_.robot_radius) {
        ahead = std::min(ahead, std::max(0.0, l.x() - config_.robot_radius - body.length / 2));
      }
    }
  }
  for (const auto& o : world.opponents) {
    nearest_opponent = std::min(nearest_opponent, (o.track.position() - self.position()).norm());
  }
  const double c = std::cos(self.theta), s = std::sin(self.theta);
  const double hx = field.half_length(), hy = field.half_width();
  double to_border = config_.far;
  if (c > 1e-9) to_border = std::min(to_border, (hx - self.x) / c);
  if (c < -1e-9) to_border = std::min(to_border, (-hx - self.x) / c);
  if (s > 1e-9) to_border = std::min(to_border, (hy - self.y) / s);
  if (s < -1e-9) to_border = std::min(to_border, (-hy - self.y) / s);
  ahead = std::min(ahead, std::max(0.0, to_border - body.length / 2));
  out.set("obstacle.distance", ahead);
  out.set("opponent.distance", nearest_opponent);
  out.set("self.border_distance",
          std::max(0.0, std::min(hx - std::abs(self.x), hy - std::abs(self.y))));
}

void SoccerInputs::timers(const model::WorldModel& world, const model::Odometry* odometry,
                          const model::AppliedCommand* applied, TimePoint now,
                          model::BehaviorInputs& out) {
  const double dt = last_update_ ? std::max(0.0, seconds(now - *last_update_)) : 0.0;
  last_update_ = now;
  const double speed = odometry ? std::abs(odometry->velocity.vx) : std::abs(world.self.state(3));
  const double omega =
      odometry ? std::abs(odometry->velocity.omega) : std::abs(world.self.state(4));
  out.set("self.speed", speed);

  bool stalled = false;
  if (applied && odometry) {
    const model::MotionCommand& cmd = applied->command;
    const bool driving = std::abs(cmd.v) >= config_.stall_min_speed;
    const bool turning = std::abs(cmd.omega) >= config_.stall_min_omega;
    stalled = (driving && speed < config_.stall_progress * std::abs(cmd.v)) ||
              (!driving && turning && omega < config_.stall_progress * std::abs(cmd.omega));
  }
  stall_time_ = stalled ? stall_time_ + dt : 0.0;
  out.set("self.stall_time", stall_time_);

  const model::Pose2D self = world.self.pose();
  const bool in_area =
      skills::body_overlaps(self, config_.body, config_.field.penalty_area(sim::End::own)) ||
      skills::body_overlaps(self, config_.body, config_.field.penalty_area(sim::End::opponent));
  penalty_area_time_ = in_area ? penalty_area_time_ + dt : 0.0;
  out.set("self.penalty_area_time", penalty_area_time_);
}

void SoccerInputs::game_inputs(const model::WorldModel& world, TimePoint now,
                               model::BehaviorInputs& out) {
  using Phase = model::GameState::Phase;
  // Without a kick-off: as long ago as the longest match (2 × 10 min) and more.
  constexpr double kNoKickOff = 3600.0;  // s
  const double since = game_.kick_off ? std::max(0.0, seconds(now - *game_.kick_off)) : kNoKickOff;
  out.set("game.since_kick_off", since);
  // The ball is in play once it has moved out of the circle; from then on this kick-off is over
  // even if the ball rolls back to the spot.
  if (game_.kick_off && world.ball &&
      world.ball->track.position().norm() > config_.kick_off_radius) {
    kick_off_played_ = game_.kick_off;
  }
  const bool on = game_.phase == Phase::playing && game_.kick_off &&
                  kick_off_played_ != game_.kick_off && since <= config_.kick_off_time;
  out.set("own_kick_off", truth(on && game_.own_kick_off));
  out.set("opponent_kick_off", truth(on && !game_.own_kick_off));
}

}  // namespace csf::behavior
