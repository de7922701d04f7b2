// The rushers' controller (csf/match/rushers.hpp).
#include <csf/match/rushers.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include <csf/error.hpp>

namespace csf::match {

namespace {

constexpr double kReach = 0.3;  // m: a rusher's centre keeps this far inside the lines

// The radius of a robot's circumcircle.
double circle_radius(const sim::RobotConfig& rc) {
  return 0.5 * std::hypot(rc.length, rc.width);
}

}  // namespace

Eigen::Vector2d Rushers::keep_clear_of_opponents(const sim::World& world, int robot,
                                                 Eigen::Vector2d v) const {
  const sim::RobotConfig& self = world.robot_config(robot);
  const Eigen::Vector2d p = world.robot(robot).pose.position();
  for (int other = 0; other < world.robot_count(); ++other) {
    const sim::RobotConfig& oc = world.robot_config(other);
    if (other == robot || oc.team == self.team) continue;
    const Eigen::Vector2d offset = world.robot(other).pose.position() - p;
    const double distance = offset.norm();
    if (distance < 1e-9) continue;
    const Eigen::Vector2d towards = offset / distance;
    // Approaching the stand-off distance like the position control (gain × gap), so the
    // rusher arrives there at rest instead of braking late; closer than it, not at all.
    const double stand_off = circle_radius(self) + circle_radius(oc) + config_.keep_clear;
    const double allowed = std::max(0.0, config_.gain * (distance - stand_off));
    const double closing = v.dot(towards);
    if (closing > allowed) v -= (closing - allowed) * towards;
  }
  return v;
}

Rushers::Rushers(std::vector<int> robots, RusherConfig config, sim::SensorSuite* cameras)
    : robots_(std::move(robots)), config_(config), cameras_(cameras), clocks_(robots_.size()) {
  if (config_.perception == RusherPerception::camera && cameras_ == nullptr) {
    throw Error(ErrorCode::config_invalid, "rushers: camera perception needs the sensors");
  }
  if (!(config_.search_omega > 0.0 && config_.ball_memory_s >= 0.0)) {
    throw Error(ErrorCode::config_invalid,
                "rushers: search_omega must be positive and ball_memory_s not negative");
  }
  if (!(config_.keep_clear >= 0.0 && std::isfinite(config_.keep_clear))) {
    throw Error(ErrorCode::config_invalid, "rushers: keep_clear must be a distance >= 0 m");
  }
}

std::optional<Eigen::Vector2d> Rushers::perceive(const sim::World& world) {
  if (config_.perception == RusherPerception::omniscient) {
    const sim::BallState b = world.ball();
    return Eigen::Vector2d(b.x, b.y);
  }
  // Every rusher that sees the ball tells the others at once; the sightings of one cycle are
  // averaged by the inverse of their range variance (the heading is the accurate part).
  const double now = world.time();
  const TimePoint stamp(from_seconds(now));
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weights = 0.0;
  for (const int r : robots_) {
    const model::BallPercept seen = cameras_->ball(r, stamp);
    if (!seen.seen) continue;
    const model::Pose2D pose = world.robot(r).pose;
    const model::Pose2D at = pose * model::Pose2D{seen.range * std::cos(seen.heading),
                                                  seen.range * std::sin(seen.heading), 0.0};
    const Eigen::Vector2d ball = at.position();
    const double w = 1.0 / std::max(seen.range_variance, 1e-4);
    sum += w * ball;
    weights += w;
  }
  if (weights > 0.0) {
    last_sighting_ = sum / weights;
    last_sighting_s_ = now;
  }
  if (now - last_sighting_s_ > config_.ball_memory_s) return std::nullopt;
  return last_sighting_;
}

std::vector<model::MotionCommand> Rushers::commands(const sim::World& world) {
  const sim::Field& field = world.config().field;
  const double now = world.time();
  known_ball_ = perceive(world);
  if (known_ball_) {
    search_started_s_.reset();
  } else if (!search_started_s_) {
    search_started_s_ = now;
  }
  const Eigen::Vector2d goal(-field.half_length(), 0.0);  // the one they attack
  // Without a ball: turn on the spot; after a whole turn with nothing seen, drive to the
  // centre spot, still turning (from there the cameras reach most of the field). Turning
  // while driving is slower (the drive's acceleration limit bounds speed × turn rate), but
  // looks everywhere on the way: driving there facing the centre, they found the ball later
  // and conceded 200 goals instead of 125 in 20 matches.
  const bool turned_round =
      search_started_s_ && now - *search_started_s_ > 2.0 * std::numbers::pi / config_.search_omega;
  const Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  std::vector<model::MotionCommand> out;
  for (std::size_t k = 0; k < robots_.size(); ++k) {
    const int r = robots_[k];
    const sim::RobotState s = world.robot(r);
    const sim::RobotConfig& rc = world.robot_config(r);
    const Eigen::Vector2d p = s.pose.position();
    const Eigen::Vector2d ball = known_ball_.value_or(p);  // searching: unused but defined
    const Eigen::Vector2d to_goal = (goal - ball).normalized();
    // The spot behind the ball, kept inside the field: a ball in a corner or at a wall has its
    // spot behind the wall, where no robot can stand; then the rusher goes straight at the ball
    // and knocks it out along the wall.
    const Eigen::Vector2d wanted = ball - config_.behind_ball * to_goal;
    const double reach_x = field.half_length() - kReach;
    const double reach_y = field.half_width() - kReach;
    const Eigen::Vector2d spot(std::clamp(wanted.x(), -reach_x, reach_x),
                               std::clamp(wanted.y(), -reach_y, reach_y));
    const bool spot_unreachable = (spot - wanted).norm() > 0.1;
    // Behind the ball (on the far side from the goal) and roughly on the line: run through the
    // ball towards the goal. Otherwise run for the spot, swinging wide of the ball on the way.
    const Eigen::Vector2d from_ball = p - ball;
    const double along = from_ball.dot(to_goal);  // < 0: behind the ball
    const double lateral = std::abs(from_ball.x() * to_goal.y() - from_ball.y() * to_goal.x());
    Eigen::Vector2d target = spot;
    if (!known_ball_) {
      target = turned_round ? centre : p;  // searching
    } else if ((along < 0.0 && lateral < 0.2) || spot_unreachable) {
      target = spot_unreachable ? ball + 0.5 * (ball - p).normalized() : ball + 0.5 * to_goal;
    } else if (along > -0.1 && from_ball.norm() < 0.6) {
      // On the wrong side and close: step sideways around the ball first.
      const Eigen::Vector2d side(-to_goal.y(), to_goal.x());
      const double sign = from_ball.dot(side) >= 0.0 ? 1.0 : -1.0;
      target = ball + sign * 0.6 * side - 0.2 * to_goal;
    }
    // The 10-second rule. The body counts as in an area when its circumcircle overlaps it, a
    // little earlier than the referee's exact test.
    const double body = circle_radius(rc);
    std::optional<sim::Rect> area;
    for (const sim::End end : {sim::End::own, sim::End::opponent}) {
      if (field.penalty_area(end).contains(p, body)) area = field.penalty_area(end);
    }
    AreaClock& clock = clocks_[k];
    if (!area) {
      clock.entered_s = -1.0;
    } else {
      if (clock.entered_s < 0.0) clock.entered_s = now;
      if (now - clock.entered_s > config_.area_limit_s)
        clock.rest_until_s = now + config_.area_rest_s;
    }
    if (now < clock.rest_until_s) {
      // Out by the nearest side that is not a goal line, 5 cm beyond the body's reach; a
      // target outside the reach already stays.
      const auto way_out = [&](const sim::Rect& a, const Eigen::Vector2d& q) {
        return a.contains(q, body) ? sim::nearest_exit(field, a, body + 0.05, kReach, q) : q;
      };
      if (area) {
        target = way_out(*area, p);
      } else {
        for (const sim::End end : {sim::End::own, sim::End::opponent}) {
          target = way_out(field.penalty_area(end), target);  // wait at the edge
        }
      }
    }
    Eigen::Vector2d v = config_.gain * (target - p);
    if (v.norm() > config_.speed) v *= config_.speed / v.norm();
    if (!config_.charge) v = keep_clear_of_opponents(world, r, v);
    // Face the goal (the kicker is at the front); with a camera, far from the ball face the
    // ball, to keep it in view.
    const bool face_ball = config_.perception == RusherPerception::camera &&
                           (ball - p).norm() > config_.face_ball_beyond;
    const Eigen::Vector2d look = face_ball ? Eigen::Vector2d(ball - p) : to_goal;
    const double want = std::atan2(look.y(), look.x());
    const double heading_error = model::normalize_angle(want - s.pose.theta);
    model::MotionCommand c;
    const double cth = std::cos(s.pose.theta), sth = std::sin(s.pose.theta);
    c.v = cth * v.x() + sth * v.y();  // into the robot frame
    c.vy = -sth * v.x() + cth * v.y();
    c.omega = known_ball_ ? std::clamp(config_.turn_gain * heading_error, -3.0, 3.0)
                          : config_.search_omega;
    const double goal_bearing =
        model::normalize_angle(std::atan2(goal.y() - p.y(), goal.x() - p.x()) - s.pose.theta);
    // The kick: a light barrier between the flippers tells a ball in the mouth (exact).
    const sim::BallState b = world.ball();
    const Eigen::Vector2d local = s.pose.to_local(Eigen::Vector2d(b.x, b.y));
    const bool in_mouth = local.x() > 0.2 && local.x() < 0.42 && std::abs(local.y()) < 0.15;
    if (in_mouth && std::abs(goal_bearing) < config_.kick_angle) c.kick = model::Kick::strong;
    out.push_back(c);
  }
  return out;
}

}  // namespace csf::match
