// The referee: the match's state (halves, clock, score, stopped play), its rules, and where it
// puts robots and ball (kick-off spots, spots outside a penalty area, free spots for the ball).
// All rule choices are documented in csf/sim/referee.hpp.
#include "csf/sim/referee.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include <csf/error.hpp>

namespace csf::sim {
namespace {

constexpr double kTimeEps = 1e-9;  // s: the clock is steps × step, compared with this slack

void require(bool ok, std::string_view key, double value, std::string_view rule) {
  if (!ok) {
    throw Error(ErrorCode::config_invalid, fmt::format("referee.{} = {} {}", key, value, rule));
  }
}

bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}
bool non_negative(double v) {
  return std::isfinite(v) && v >= 0.0;
}

const char* team_name(Team team) {
  return team == Team::own ? "own" : "opponent";
}

Team other(Team team) {
  return team == Team::own ? Team::opponent : Team::own;
}

// --- Geometry --------------------------------------------------------------------------------

using Corners = std::array<Eigen::Vector2d, 4>;

// The body rectangle (flippers not counted) of a robot at `pose`.
Corners body_corners(const csf::model::Pose2D& pose, double length, double width) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double hl = length / 2, hw = width / 2;
  const std::array<std::array<double, 2>, 4> local = {{{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}}};
  Corners out;
  for (std::size_t i = 0; i < 4; ++i) {
    out[i] = {pose.x + c * local[i][0] - s * local[i][1],
              pose.y + s * local[i][0] + c * local[i][1]};
  }
  return out;
}

// Whether a convex quadrilateral and an axis-aligned rectangle share any point (separating axes:
// the rectangle's two axes and the quadrilateral's edge normals).
bool overlaps(const Corners& q, const Rect& r) {
  double qx_min = q[0].x(), qx_max = q[0].x(), qy_min = q[0].y(), qy_max = q[0].y();
  for (const auto& p : q) {
    qx_min = std::min(qx_min, p.x()), qx_max = std::max(qx_max, p.x());
    qy_min = std::min(qy_min, p.y()), qy_max = std::max(qy_max, p.y());
  }
  if (qx_max < r.x_min || qx_min > r.x_max || qy_max < r.y_min || qy_min > r.y_max) return false;
  const std::array<Eigen::Vector2d, 4> rc = {
      Eigen::Vector2d{r.x_min, r.y_min}, Eigen::Vector2d{r.x_max, r.y_min},
      Eigen::Vector2d{r.x_max, r.y_max}, Eigen::Vector2d{r.x_min, r.y_max}};
  for (std::size_t i = 0; i < 2; ++i) {
    const Eigen::Vector2d edge = q[i + 1] - q[i];
    const Eigen::Vector2d axis(-edge.y(), edge.x());
    double a_min = 1e300, a_max = -1e300, b_min = 1e300, b_max = -1e300;
    for (const auto& p : q)
      a_min = std::min(a_min, p.dot(axis)), a_max = std::max(a_max, p.dot(axis));
    for (const auto& p : rc)
      b_min = std::min(b_min, p.dot(axis)), b_max = std::max(b_max, p.dot(axis));
    if (a_max < b_min || b_max < a_min) return false;
  }
  return true;
}

// Distance from a point to a robot's body rectangle (0 inside).
double distance_to_body(const csf::model::Pose2D& pose, double length, double width,
                        const Eigen::Vector2d& p) {
  const Eigen::Vector2d local = pose.to_local(p);
  const double dx = std::max(std::abs(local.x()) - length / 2, 0.0);
  const double dy = std::max(std::abs(local.y()) - width / 2, 0.0);
  return std::hypot(dx, dy);
}

// A circle around the robot's centre that holds its body and its lowered flippers, whatever its
// heading: spacing spots by this keeps robots apart without knowing how they will turn.
double reach(const RobotConfig& rc) {
  return std::hypot(rc.length / 2 + rc.flippers.length, rc.width / 2);
}

// --- Placing through the World's own checks ----------------------------------------------------

// The World checks every placement (outside the field, in a wall, a pole, a robot, the ball) and
// throws config_invalid; the referee asks it rather than repeating its geometry.
bool try_place_robot(World& world, int robot, const csf::model::Pose2D& pose) {
  try {
    world.place_robot(robot, pose);
    return true;
  } catch (const Error& e) {
    if (e.code() != ErrorCode::config_invalid) throw;
    return false;
  }
}

bool try_place_ball(World& world, const Eigen::Vector2d& p) {
  try {
    world.place_ball(p.x(), p.y());
    return true;
  } catch (const Error& e) {
    if (e.code() != ErrorCode::config_invalid) throw;
    return false;
  }
}

// Whether no robot's body is nearer than `clearance` to the ball's edge at p.
bool clear_of_robots(const World& world, const Eigen::Vector2d& p, double clearance) {
  const double r = world.config().ball.radius;
  for (int i = 0; i < world.robot_count(); ++i) {
    const RobotConfig& rc = world.robot_config(i);
    if (distance_to_body(world.robot(i).pose, rc.length, rc.width, p) < r + clearance) {
      return false;
    }
  }
  return true;
}

// Puts the ball still on the first of `spots` clear of robots, else on the first where it fits.
// Returns the spot, or nothing if it fits nowhere (the ball then stays where it is).
std::optional<Eigen::Vector2d> place_ball_on_first_free(World& world,
                                                        const std::vector<Eigen::Vector2d>& spots,
                                                        double clearance) {
  for (const auto& p : spots) {
    if (clear_of_robots(world, p, clearance) && try_place_ball(world, p)) return p;
  }
  for (const auto& p : spots) {
    if (try_place_ball(world, p)) return p;
  }
  return std::nullopt;
}

// Neutral spots for a dropped ball, nearest to `from` first (ties: the listed order).
std::vector<Eigen::Vector2d> neutral_spots(const Field& field, const Eigen::Vector2d& from) {
  const double qx = field.length / 4, qy = field.width / 4;
  std::vector<Eigen::Vector2d> spots = {{0.0, 0.0}, {qx, qy}, {qx, -qy}, {-qx, qy}, {-qx, -qy}};
  std::stable_sort(spots.begin(), spots.end(), [&](const auto& a, const auto& b) {
    return (a - from).squaredNorm() < (b - from).squaredNorm();
  });
  return spots;
}

// Where a ball that left the field (2002) is put back: its position clamped into the field
// shrunk by `inset`, then along the line it crossed in 0.25 m steps, alternating sides.
std::vector<Eigen::Vector2d> put_back_spots(const Field& field, const Eigen::Vector2d& ball,
                                            double ball_radius, double inset) {
  const double x_lim = field.half_length() - inset, y_lim = field.half_width() - inset;
  const Eigen::Vector2d base(std::clamp(ball.x(), -x_lim, x_lim),
                             std::clamp(ball.y(), -y_lim, y_lim));
  const bool over_side_line = std::abs(ball.y()) > field.half_width() + ball_radius;
  const Eigen::Vector2d along =
      over_side_line ? Eigen::Vector2d(1.0, 0.0) : Eigen::Vector2d(0.0, 1.0);
  const double limit = over_side_line ? x_lim : y_lim;
  constexpr double kStep = 0.25;  // m
  std::vector<Eigen::Vector2d> spots = {base};
  for (int k = 1; k * kStep <= 2.0 * limit; ++k) {
    for (const double sign : {1.0, -1.0}) {
      const Eigen::Vector2d p = base + sign * k * kStep * along;
      if (std::abs(p.dot(along)) <= limit + 1e-12) spots.push_back(p);
    }
  }
  return spots;
}

// --- Kick-off spots ----------------------------------------------------------------------------

// Field players' spots for the team defending −x, on the 9×5 m field (scaled with the field):
// the kicking team's first player stands behind the ball (its spot is computed from the robot);
// the non-kicking team's first player stands on the x axis outside the centre circle. The rest
// spread over the own half; every body stays in the own half, out of the centre circle and out
// of the penalty area (the 9×5 m field, robots of 0.45 × 0.42 m).
constexpr std::array<std::array<double, 2>, kMaxRobotsPerTeam - 1> kSpreadSpots = {{
    {-1.2, 1.5},
    {-1.2, -1.5},
    {-2.4, 0.8},
    {-2.4, -0.8},
    {-3.0, 0.0},
}};
constexpr double kFirstDefenderX = -1.6;      // m, on the 9×5 m field
constexpr double kReferenceHalfLength = 4.5;  // m
constexpr double kReferenceHalfWidth = 2.5;   // m
constexpr double kGap = 0.1;                  // m, between the kicker's plate and the ball
constexpr double kKeeperFromGoalLine = 0.15;  // m, between the goal line and the keeper's back

// The kick-off pose of every robot, in index order.
std::vector<csf::model::Pose2D> kick_off_poses(const World& world, Team kicking,
                                               const std::vector<int>& goalkeepers) {
  const Field& field = world.config().field;
  const double sx = field.half_length() / kReferenceHalfLength;
  const double sy = field.half_width() / kReferenceHalfWidth;
  std::vector<csf::model::Pose2D> poses(static_cast<std::size_t>(world.robot_count()));
  for (const Team team : {Team::own, Team::opponent}) {
    const double side = team == Team::own ? 1.0 : -1.0;  // own: −x, so x = side × (negative x)
    const double heading = team == Team::own ? 0.0 : std::numbers::pi;
    int members = 0, field_players = 0;
    for (int i = 0; i < world.robot_count(); ++i) {
      const RobotConfig& rc = world.robot_config(i);
      if (rc.team != team) continue;
      ++members;
      if (members > kMaxRobotsPerTeam) {
        throw Error(ErrorCode::config_invalid,
                    fmt::format("referee: the {} team has more than {} robots; kick-off spots "
                                "exist for at most {} per team",
                                team_name(team), kMaxRobotsPerTeam, kMaxRobotsPerTeam));
      }
      double x = 0.0, y = 0.0;
      if (std::find(goalkeepers.begin(), goalkeepers.end(), i) != goalkeepers.end()) {
        x = -field.half_length() + kKeeperFromGoalLine + rc.length / 2;
      } else {
        const int k = field_players++;
        if (k == 0 && team == kicking) {
          x = -(rc.length / 2 + world.config().ball.radius + kGap);
        } else if (k == 0) {
          x = -std::max(-kFirstDefenderX * sx, field.centre_circle_radius + reach(rc) + kGap);
        } else {
          const auto& s = kSpreadSpots[static_cast<std::size_t>(k - 1)];
          x = s[0] * sx;
          y = s[1] * sy;
        }
      }
      poses[static_cast<std::size_t>(i)] = {side * x, y, heading};
    }
  }
  return poses;
}

// Free spots to park a robot out of the way of every kick-off spot, scanned from the side lines
// inwards in a fixed order.
bool park_robot(World& world, int robot, const std::vector<csf::model::Pose2D>& targets) {
  const Field& field = world.config().field;
  const double own = reach(world.robot_config(robot));
  const double r = world.config().ball.radius;
  constexpr double kStep = 0.3;  // m
  const double x_lim = field.half_length() - own, y_lim = field.half_width() - own;
  for (int row = 0; y_lim - row * kStep >= -y_lim; ++row) {
    // Rows alternate between the two side lines: y_lim, -y_lim, y_lim - step, ...
    const double y = (row % 2 == 0 ? 1.0 : -1.0) * (y_lim - (row / 2) * kStep);
    for (double x = -x_lim; x <= x_lim; x += kStep) {
      const Eigen::Vector2d p(x, y);
      if (p.norm() < own + r + kGap) continue;
      bool apart = true;
      for (int j = 0; j < world.robot_count() && apart; ++j) {
        if (j == robot) continue;
        const auto& t = targets[static_cast<std::size_t>(j)];
        apart = (p - t.position()).norm() >= own + reach(world.robot_config(j)) + kGap;
      }
      const double heading = world.robot(robot).pose.theta;
      if (apart && try_place_robot(world, robot, {x, y, heading})) return true;
    }
  }
  return false;
}

// Moves every robot to its kick-off pose and the ball to the centre spot. Robots may stand on
// each other's spots, so: place whatever fits, repeatedly; if something is left, park the robots
// left over away from all spots, and place again.
void place_kick_off(World& world, Team kicking, const std::vector<int>& goalkeepers) {
  const std::vector<csf::model::Pose2D> targets = kick_off_poses(world, kicking, goalkeepers);
  const auto n = static_cast<std::size_t>(world.robot_count());
  std::vector<bool> placed(n, false);
  bool ball_placed = false;
  auto place_what_fits = [&] {
    for (bool progress = true; progress;) {
      progress = false;
      if (!ball_placed && try_place_ball(world, {0.0, 0.0})) ball_placed = progress = true;
      for (std::size_t i = 0; i < n; ++i) {
        if (!placed[i] && try_place_robot(world, static_cast<int>(i), targets[i])) {
          placed[i] = progress = true;
        }
      }
    }
  };
  place_what_fits();
  if (ball_placed && std::all_of(placed.begin(), placed.end(), [](bool b) { return b; })) return;
  for (std::size_t i = 0; i < n; ++i) {
    if (!placed[i]) park_robot(world, static_cast<int>(i), targets);
  }
  place_what_fits();
  for (std::size_t i = 0; i < n; ++i) {
    if (!placed[i]) {
      // Let the World say why (it throws config_invalid naming the robot and what is in the way).
      world.place_robot(static_cast<int>(i), targets[i]);
    }
  }
  if (!ball_placed) world.place_ball(0.0, 0.0);
}

// Places the robot just outside the penalty area at `end`, towards the field, keeping its
// heading; tries further spots if that one is taken. Returns the pose, or nothing.
std::optional<csf::model::Pose2D> place_outside_area(World& world, int robot, End end) {
  const Field& field = world.config().field;
  const Rect area = field.penalty_area(end);
  const double own = reach(world.robot_config(robot));
  const double towards_centre = end == End::own ? 1.0 : -1.0;
  const double x0 = end == End::own ? area.x_max + own + kGap : area.x_min - own - kGap;
  const csf::model::Pose2D now = world.robot(robot).pose;
  const double y_lim = field.half_width() - own;
  const double y0 = std::clamp(now.y, -y_lim, y_lim);
  constexpr double kStep = 0.5;  // m
  for (int kx = 0; kx * kStep < field.half_length(); ++kx) {
    const double x = x0 + towards_centre * kx * kStep;
    for (int ky = 0; ky * kStep <= 2.0 * y_lim; ++ky) {
      for (const double sign : {1.0, -1.0}) {
        if (ky == 0 && sign < 0) continue;
        const double y = y0 + sign * ky * kStep;
        if (std::abs(y) > y_lim) continue;
        const csf::model::Pose2D pose{x, y, now.theta};
        if (try_place_robot(world, robot, pose)) return pose;
      }
    }
  }
  return std::nullopt;
}

}  // namespace

const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::kick_off:
      return "kick_off";
    case EventKind::goal:
      return "goal";
    case EventKind::half_time:
      return "half_time";
    case EventKind::full_time:
      return "full_time";
    case EventKind::penalty_area_violation:
      return "penalty_area_violation";
    case EventKind::dropped_ball:
      return "dropped_ball";
    case EventKind::ball_out:
      return "ball_out";
  }
  return "unknown";
}

Referee::Referee(World& world, RefereeConfig config) : world_(&world), config_(std::move(config)) {
  const RefereeConfig& c = config_;
  constexpr std::string_view kSeconds = "must be a positive finite number of seconds";
  constexpr std::string_view kNonNegativeSeconds =
      "must be a non-negative finite number of seconds";
  require(positive(c.half_duration_s), "half_duration_s", c.half_duration_s, kSeconds);
  require(c.halves >= 1 && c.halves <= 10, "halves", c.halves, "must lie in [1, 10]");
  require(non_negative(c.restart_pause_s), "restart_pause_s", c.restart_pause_s,
          kNonNegativeSeconds);
  require(non_negative(c.half_time_break_s), "half_time_break_s", c.half_time_break_s,
          kNonNegativeSeconds);
  require(positive(c.penalty_area_limit_s), "penalty_area_limit_s", c.penalty_area_limit_s,
          kSeconds);
  require(positive(c.stuck_time_s), "stuck_time_s", c.stuck_time_s, kSeconds);
  require(non_negative(c.stuck_speed), "stuck_speed", c.stuck_speed,
          "must be a non-negative finite number of m/s");
  require(non_negative(c.stuck_contact_margin) && c.stuck_contact_margin <= 0.5,
          "stuck_contact_margin", c.stuck_contact_margin, "must lie in [0, 0.5] m");
  require(non_negative(c.idle_time_s), "idle_time_s", c.idle_time_s, kNonNegativeSeconds);
  require(non_negative(c.dropped_ball_clearance), "dropped_ball_clearance",
          c.dropped_ball_clearance, "must be a non-negative finite number of metres");
  const Field& field = world.config().field;
  const double r = world.config().ball.radius;
  require(std::isfinite(c.ball_out_inset) && c.ball_out_inset > r &&
              c.ball_out_inset < field.half_width(),
          "ball_out_inset", c.ball_out_inset,
          fmt::format("must lie in (ball radius {}, half the field width {}) m", r,
                      field.half_width()));
  bool keeper_of[2] = {false, false};
  for (const int g : c.goalkeepers) {
    if (g < 0 || g >= world.robot_count()) {
      throw Error(ErrorCode::config_invalid,
                  fmt::format("referee.goalkeepers: robot {} does not exist (the world has {} "
                              "robots)",
                              g, world.robot_count()));
    }
    const Team team = world.robot_config(g).team;
    bool& seen = keeper_of[team == Team::own ? 0 : 1];
    if (seen) {
      throw Error(ErrorCode::config_invalid,
                  fmt::format("referee.goalkeepers: robot {} is a second goalkeeper of the {} "
                              "team (at most one per team)",
                              g, team_name(team)));
    }
    seen = true;
  }
}

bool Referee::is_goalkeeper(int robot) const {
  return std::find(config_.goalkeepers.begin(), config_.goalkeepers.end(), robot) !=
         config_.goalkeepers.end();
}

void Referee::record(EventKind kind, std::optional<Team> team, int robot, std::string text) {
  events_.push_back({world_->time(), kind, team, robot, std::move(text)});
}

std::vector<RefereeEvent> Referee::take_new_events() {
  std::vector<RefereeEvent> out(events_.begin() + static_cast<std::ptrdiff_t>(taken_),
                                events_.end());
  taken_ = events_.size();
  return out;
}

double Referee::time_in_penalty_area(int robot) const {
  if (robot < 0 || robot >= world_->robot_count()) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("robot {} does not exist (the world has {} robots)", robot,
                            world_->robot_count()));
  }
  const auto i = static_cast<std::size_t>(robot);
  return i < area_time_s_.size() ? area_time_s_[i] : 0.0;
}

void Referee::reset_timers() {
  const auto n = static_cast<std::size_t>(world_->robot_count());
  area_time_s_.assign(n, 0.0);
  area_entry_s_.assign(n, -1.0);
  area_violated_.assign(n, false);
  stuck_s_ = 0.0;
  stuck_since_s_ = -1.0;
  idle_since_s_ = -1.0;
  last_observed_s_ = world_->time();
}

void Referee::kick_off(Team kicking) {
  if (finished_) {
    throw Error(ErrorCode::config_invalid, "referee: the match is finished, no more kick-offs");
  }
  place_kick_off(*world_, kicking, config_.goalkeepers);
  if (state_ == State::not_started) {
    half_ = 1;
    first_kick_off_ = kicking;
    half_start_s_ = world_->time();
  } else if (state_ == State::stopped && restart_new_half_) {  // the kick-off of the next half
    restart_new_half_ = false;
    ++half_;
    half_start_s_ = world_->time();
  }
  state_ = State::playing;
  reset_timers();
  record(EventKind::kick_off, kicking, -1,
         fmt::format("kick-off by the {} team (half {})", team_name(kicking), half_));
}

void Referee::start_in_place(Team kicking) {
  if (state_ != State::not_started) {
    throw Error(ErrorCode::config_invalid, "referee: start_in_place() after the match has started");
  }
  half_ = 1;
  first_kick_off_ = kicking;
  half_start_s_ = world_->time();
  state_ = State::playing;
  reset_timers();
  record(EventKind::kick_off, kicking, -1,
         fmt::format("play starts as placed, for the {} team (half 1)", team_name(kicking)));
}

void Referee::restart() {
  kick_off(restart_kicking_);
}

void Referee::observe() {
  const double now = world_->time();
  if (state_ == State::playing) {
    if (check_goal()) {
      check_half_end();  // a goal in the last cycle of a half: the whistle wins the restart
    } else if (!check_half_end()) {
      check_ball_out();
      check_penalty_areas();
      check_stuck();
    }
  }
  if (state_ == State::stopped) {
    // The clock runs on through the pause after a goal.
    if (!restart_new_half_) check_half_end();
    if (state_ == State::stopped && now >= restart_at_s_ - kTimeEps) restart();
  }
  last_observed_s_ = now;
}

bool Referee::check_goal() {
  const World& w = *world_;
  const Field& field = w.config().field;
  const BallState ball = w.ball();
  const double r = w.config().ball.radius;
  for (const End end : {End::own, End::opponent}) {
    const Goal goal = field.goal(end);
    const double behind = std::abs(ball.x) - field.half_length();  // beyond the goal line
    const bool at_this_end = end == End::own ? ball.x < 0.0 : ball.x > 0.0;
    if (!at_this_end || behind <= r || !goal.inside.contains({ball.x, ball.y})) continue;
    // The goal at End::own is the own team's: a ball in it counts for the opponent.
    const Team scorer = end == End::own ? Team::opponent : Team::own;
    (scorer == Team::own ? score_.own : score_.opponent) += 1;
    record(EventKind::goal, scorer, -1,
           fmt::format("goal for the {} team ({}:{})", team_name(scorer), score_.own,
                       score_.opponent));
    state_ = State::stopped;
    restart_at_s_ = w.time() + config_.restart_pause_s;
    restart_kicking_ = other(scorer);
    restart_new_half_ = false;
    return true;
  }
  return false;
}

bool Referee::check_half_end() {
  const double now = world_->time();
  if (now - half_start_s_ < config_.half_duration_s - kTimeEps) return false;
  if (half_ >= config_.halves) {
    state_ = State::finished;
    finished_ = true;
    record(EventKind::full_time, std::nullopt, -1,
           fmt::format("full time ({}:{})", score_.own, score_.opponent));
    return true;
  }
  record(EventKind::half_time, std::nullopt, -1,
         fmt::format("end of half {} ({}:{})", half_, score_.own, score_.opponent));
  state_ = State::stopped;
  restart_at_s_ = now + config_.half_time_break_s;
  restart_new_half_ = true;
  // Halves alternate the kick-off: odd halves as the first, even halves the other team.
  restart_kicking_ = (half_ + 1) % 2 == 1 ? first_kick_off_ : other(first_kick_off_);
  return true;
}

void Referee::check_ball_out() {
  World& w = *world_;
  const Field& field = w.config().field;
  if (field.boundary != Boundary::poles) return;
  const BallState ball = w.ball();
  const double r = w.config().ball.radius;
  const bool out =
      std::abs(ball.x) > field.half_length() + r || std::abs(ball.y) > field.half_width() + r;
  if (!out) return;
  std::vector<Eigen::Vector2d> spots =
      put_back_spots(field, {ball.x, ball.y}, r, config_.ball_out_inset);
  for (const auto& p : neutral_spots(field, {ball.x, ball.y})) spots.push_back(p);
  const auto spot = place_ball_on_first_free(w, spots, config_.dropped_ball_clearance);
  stuck_s_ = 0.0;
  stuck_since_s_ = -1.0;
  idle_since_s_ = -1.0;
  record(EventKind::ball_out, std::nullopt, -1,
         spot ? fmt::format("ball out at ({:.2f}, {:.2f}), put back at ({:.2f}, {:.2f})", ball.x,
                            ball.y, spot->x(), spot->y())
              : fmt::format("ball out at ({:.2f}, {:.2f}), no free spot to put it back", ball.x,
                            ball.y));
}

void Referee::check_penalty_areas() {
  World& w = *world_;
  const Field& field = w.config().field;
  const double now = w.time();
  const auto n = static_cast<std::size_t>(w.robot_count());
  if (area_time_s_.size() < n) {  // robots added since the kick-off
    area_time_s_.resize(n, 0.0);
    area_entry_s_.resize(n, -1.0);
    area_violated_.resize(n, false);
  }
  for (int i = 0; i < w.robot_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const RobotConfig& rc = w.robot_config(i);
    const RobotState rs = w.robot(i);
    const End own_end = rc.team == Team::own ? End::own : End::opponent;
    const End other_end = rc.team == Team::own ? End::opponent : End::own;
    std::optional<End> in;
    const auto body = body_corners(rs.pose, rc.length, rc.width);
    if (!is_goalkeeper(i) && overlaps(body, field.penalty_area(own_end))) {
      in = own_end;
    } else if (config_.penalty_areas == RefereeConfig::PenaltyAreas::both &&
               overlaps(body, field.penalty_area(other_end))) {
      in = other_end;
    }
    if (!in) {
      area_entry_s_[k] = -1.0;
      area_time_s_[k] = 0.0;
      area_violated_[k] = false;
      continue;
    }
    // The stay began after the last observation that saw the robot outside.
    if (area_entry_s_[k] < 0.0) area_entry_s_[k] = last_observed_s_;
    area_time_s_[k] = now - area_entry_s_[k];
    if (area_violated_[k] || area_time_s_[k] <= config_.penalty_area_limit_s + kTimeEps) continue;
    area_violated_[k] = true;
    const char* whose = *in == own_end ? "its own" : "the other team's";
    const std::string who = rc.name.empty() ? fmt::format("robot {}", i) : rc.name;
    std::string text = fmt::format("{} ({} team) stayed {:.1f} s in {} penalty area", who,
                                   team_name(rc.team), area_time_s_[k], whose);
    if (config_.consequence == RefereeConfig::PenaltyAreaConsequence::remove_from_area) {
      const auto pose = place_outside_area(w, i, *in);
      text += pose ? fmt::format("; placed outside at ({:.2f}, {:.2f})", pose->x, pose->y)
                   : std::string("; no free spot outside the area");
      area_entry_s_[k] = -1.0;
      area_time_s_[k] = 0.0;
      area_violated_[k] = false;
    }
    record(EventKind::penalty_area_violation, rc.team, i, std::move(text));
  }
}

namespace {

// Whether the ball centre is within `reach` of a wall block or a standing pole.
bool ball_touches_a_wall(const Field& field, const Eigen::Vector2d& ball, double reach) {
  for (const Rect& w : field.wall_blocks()) {
    const double dx = std::max({w.x_min - ball.x(), 0.0, ball.x() - w.x_max});
    const double dy = std::max({w.y_min - ball.y(), 0.0, ball.y() - w.y_max});
    if (std::hypot(dx, dy) <= reach) return true;
  }
  for (const Pole& p : field.poles()) {
    if ((p.centre - ball).norm() <= reach + p.radius) return true;
  }
  return false;
}

}  // namespace

void Referee::check_stuck() {
  World& w = *world_;
  const BallState ball = w.ball();
  const double r = w.config().ball.radius;
  int touching[2] = {0, 0};
  for (int i = 0; i < w.robot_count(); ++i) {
    const RobotConfig& rc = w.robot_config(i);
    const RobotState rs = w.robot(i);
    const double d = distance_to_body(rs.pose, rc.length, rc.width, {ball.x, ball.y});
    if (ball.held_by == i || d <= r + config_.stuck_contact_margin) {
      ++touching[rc.team == Team::own ? 0 : 1];
    }
  }
  bool enclosed = config_.stuck_needs_both_teams ? touching[0] >= 1 && touching[1] >= 1
                                                 : touching[0] + touching[1] >= 2;
  if (!enclosed && config_.stuck_counts_walls && touching[0] + touching[1] >= 1) {
    enclosed =
        ball_touches_a_wall(w.config().field, {ball.x, ball.y}, r + config_.stuck_contact_margin);
  }
  const bool still = std::hypot(ball.vx, ball.vy) < config_.stuck_speed;
  if (!still) {
    idle_since_s_ = -1.0;
  } else if (config_.idle_time_s > 0.0) {
    if (idle_since_s_ < 0.0) idle_since_s_ = last_observed_s_;
    if (w.time() - idle_since_s_ > config_.idle_time_s + kTimeEps) {
      stuck_s_ = w.time() - idle_since_s_;  // for the event's text
      drop_ball();
      return;
    }
  }
  if (!enclosed || !still) {
    stuck_s_ = 0.0;
    stuck_since_s_ = -1.0;
    return;
  }
  if (stuck_since_s_ < 0.0) stuck_since_s_ = last_observed_s_;
  stuck_s_ = w.time() - stuck_since_s_;
  if (stuck_s_ > config_.stuck_time_s + kTimeEps) drop_ball();
}

void Referee::drop_ball() {
  World& w = *world_;
  const BallState ball = w.ball();
  const double stuck_for = stuck_s_;
  const Field& field = w.config().field;
  const auto spot = place_ball_on_first_free(w, neutral_spots(field, {ball.x, ball.y}),
                                             config_.dropped_ball_clearance);
  stuck_s_ = 0.0;
  stuck_since_s_ = -1.0;
  idle_since_s_ = -1.0;
  record(EventKind::dropped_ball, std::nullopt, -1,
         spot ? fmt::format("ball stuck at ({:.2f}, {:.2f}) for {:.1f} s, dropped at ({:.2f}, "
                            "{:.2f})",
                            ball.x, ball.y, stuck_for, spot->x(), spot->y())
              : fmt::format("ball stuck at ({:.2f}, {:.2f}) for {:.1f} s, no free spot to drop it",
                            ball.x, ball.y, stuck_for));
}

}  // namespace csf::sim
