#include "csf/features.hpp"

#include <algorithm>

namespace csf {

const char* to_string(Quantity q) {
  switch (q) {
    case Quantity::truth:
      return "truth value";
    case Quantity::scalar:
      return "plain number";
    case Quantity::length:
      return "length";
    case Quantity::angle:
      return "angle";
    case Quantity::time:
      return "time";
    case Quantity::speed:
      return "speed";
    case Quantity::angular_speed:
      return "angular speed";
  }
  return "?";
}

const char* si_unit(Quantity q) {
  switch (q) {
    case Quantity::length:
      return "m";
    case Quantity::angle:
      return "rad";
    case Quantity::time:
      return "s";
    case Quantity::speed:
      return "m/s";
    case Quantity::angular_speed:
      return "rad/s";
    default:
      return "";
  }
}

void FeatureRegistry::add(Feature feature) {
  auto it = std::find_if(features_.begin(), features_.end(),
                         [&](const Feature& f) { return f.name == feature.name; });
  if (it != features_.end())
    *it = std::move(feature);
  else
    features_.push_back(std::move(feature));
}

const Feature* FeatureRegistry::find(std::string_view name) const {
  auto it = std::find_if(features_.begin(), features_.end(),
                         [&](const Feature& f) { return f.name == name; });
  return it == features_.end() ? nullptr : &*it;
}

const FeatureRegistry& FeatureRegistry::builtin() {
  static const FeatureRegistry registry = [] {
    FeatureRegistry r;
    using Q = Quantity;
    // Ball, relative to the robot (paper section III: heading accurate, range noisy).
    r.add({"ball.distance", Q::length, "distance from the robot centre to the ball"});
    r.add({"ball.angle", Q::angle, "bearing of the ball in the robot frame, (-pi, pi]"});
    r.add({"ball.speed", Q::speed, "speed of the ball over ground"});
    r.add({"ball.age", Q::time, "time since the ball was last observed by anyone"});
    r.add({"ball.confidence", Q::truth, "how sure the world model is of the ball position"});
    r.add({"ball.to_own_goal", Q::length, "distance from the ball to the own goal centre"});
    r.add(
        {"ball.to_opponent_goal", Q::length, "distance from the ball to the opponent goal centre"});
    // Goals, from the robot.
    r.add({"goal.distance", Q::length, "distance to the opponent goal centre"});
    r.add({"goal.angle", Q::angle, "bearing of the opponent goal centre in the robot frame"});
    r.add({"goal.free_angle", Q::angle,
           "widest free opening of the opponent goal seen from the ball"});
    r.add({"own_goal.distance", Q::length, "distance to the own goal centre"});
    // Obstacles and motion.
    r.add({"obstacle.distance", Q::length,
           "distance to the nearest obstacle in the driving direction"});
    r.add({"opponent.distance", Q::length, "distance to the nearest opponent"});
    r.add({"opponent.ball_distance", Q::length, "distance from the ball to the nearest opponent"});
    r.add({"teammate.ball_distance", Q::length, "distance from the ball to the nearest teammate"});
    r.add({"self.speed", Q::speed, "own translational speed"});
    r.add({"self.stall_time", Q::time, "time the wheels have been commanded without progress"});
    r.add({"self.penalty_area_time", Q::time, "time spent in a penalty area without interruption"});
    r.add({"self.preferred_pose_distance", Q::length, "distance to the role's preferred pose"});
    r.add({"self.preferred_pose_angle", Q::angle, "heading error to the role's preferred pose"});
    r.add({"self.border_distance", Q::length,
           "distance from the robot centre to the nearest field border"});
    // For the goalkeeper's tactics (paper Fig. 13).
    r.add({"ball.speed_to_own_goal", Q::speed,
           "component of the ball velocity towards the own goal line (negative: moving away)"});
    r.add({"ball.own_goal_angle", Q::angle,
           "bearing of the ball from the own goal centre against the field axis: 0 in front, "
           "+-pi/2 on the goal line"});
    r.add({"opponent.heading_to_own_goal", Q::angle,
           "angle between the heading of the opponent nearest the ball and its bearing to the own "
           "goal centre"});
    r.add({"opponent.ball_line_to_own_goal", Q::angle,
           "angle between the line from the opponent nearest the ball to the ball and its bearing "
           "to the own goal centre"});
    // The referee (csf.model.GameState).
    r.add({"game.since_kick_off", Q::time, "time since the whistle of the last kick-off"});
    return r;
  }();
  return registry;
}

const FeatureRegistry& FeatureRegistry::builtin_propositions() {
  static const FeatureRegistry registry = [] {
    FeatureRegistry r;
    using Q = Quantity;
    r.add({"ball_seen", Q::truth, "the ball position is known (own sensors or the global model)"});
    r.add({"have_ball", Q::truth, "the ball is between the flippers"});
    r.add({"role_active", Q::truth, "the player's role is active"});
    r.add({"role_strategic", Q::truth, "the player's role is strategic"});
    r.add({"role_support", Q::truth, "the player's role is support"});
    r.add({"teammate_waiting_for_pass", Q::truth, "a teammate signals that it waits for a pass"});
    r.add({"ball_in_opp_goal", Q::truth, "the ball is in the opponent goal"});
    r.add({"ball_in_own_goal", Q::truth, "the ball is in the own goal"});
    r.add({"bump_defense_enabled", Q::truth, "BumpShootDefense is switched on for this game"});
    r.add({"opponent_heading_tactics", Q::truth,
           "the goalkeeper's tactics (e) and (f) are switched on for this game"});
    r.add({"own_kick_off", Q::truth,
           "the own team's kick-off is on: whistled, and the ball not yet out of the centre"});
    r.add({"opponent_kick_off", Q::truth,
           "the opponent's kick-off is on: whistled, and the ball not yet out of the centre"});
    return r;
  }();
  return registry;
}

}  // namespace csf
