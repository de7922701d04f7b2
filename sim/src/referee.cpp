// The referee: the match's state (halves, clock, score, stopped play) and its rules. Where it
// puts robots and ball is in referee_placement.cpp. All rule choices are documented in
// csf/sim/referee.hpp.
#include "csf/sim/referee.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include <csf/error.hpp>
#include <csf/time.hpp>

#include "referee_placement.hpp"

namespace csf::sim {
namespace {

using namespace referee_detail;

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

Team other(Team team) {
  return team == Team::own ? Team::opponent : Team::own;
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

model::GameState Referee::game_state(Team team) const {
  // Before the first kick-off there is no kick-off event: stopped, nothing whistled.
  model::GameState state;
  state.phase = state_ == State::playing ? model::GameState::Phase::playing
                                         : model::GameState::Phase::stopped;
  const auto last = std::find_if(events_.rbegin(), events_.rend(), [](const RefereeEvent& e) {
    return e.kind == EventKind::kick_off;
  });
  if (last != events_.rend()) {
    state.kick_off = TimePoint(from_seconds(last->t_s));
    state.own_kick_off = last->team == team;
  }
  return state;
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
