#pragma once
// The referee of a simulated match: kick-off placement, goals and the restart after a goal, the
// halves, the 10-second rule for penalty areas, a dropped ball when the ball is stuck between
// robots, and (2002 field, no walls) the ball put back in play when it leaves the field. It knows
// nothing about skills or strategy: it watches a World and moves ball and robots only through
// World::place_ball and World::place_robot. Deterministic: no wall clock, no randomness; it reads
// the simulated clock (World::time) and judges robots in index order.
//
//   csf::sim::World world(config);
//   csf::sim::Referee referee(world, {.half_duration_s = 60});
//   referee.kick_off(csf::sim::Team::own);       // starts the first half
//   while (!referee.finished()) {
//     /* set the robots' commands */
//     world.step_cycle();
//     referee.observe();
//     for (const auto& event : referee.take_new_events()) { /* ... */ }
//   }
//
// Sources of the rules. The paper (CS Freiburg 2002, section I): "a game lasts 2×10 minutes";
// section V-B and its footnote 5: "a player is allowed to enter a goal area for no more than 10
// seconds" (the skill LeavePenaltyArea keeps track of "the time it is spending in a penalty
// area"); the WaitAndBlock skill: "the ball is stuck between himself and an opponent"; footnote
// 2: "from 2002 on, all walls around the field are removed". Everything else is marked below as
// a rule of the middle-size league of the time or as an assumption of this simulator.
//
// Choices, each configurable where a number or an alternative is involved:
//  * Ends. The own team always defends −x (End::own) and the opponent +x, in both halves: the
//    world's frame, the goal colours and the field's End are all seen from the own team, so the
//    referee does not swap ends at half time (the rules do; a simplification). What changes at
//    half time is the kick-off: the team that did not kick off the first half kicks off the
//    second (and so on, alternating, for further halves).
//  * Clock. A half lasts half_duration_s of simulated time from its kick-off; the clock runs on
//    through the pause after a goal (as in football; no added time). When a half ends during
//    that pause, the half-time (or full-time) whistle wins and the goal's restart is dropped.
//  * Kick-off placement. The referee places every robot itself, at rest, facing the opponent
//    goal (the simulated equivalent of placing robots by hand; the paper's players drive there
//    by self-localization, section VI — that is the players' business, not the referee's). The
//    ball lies still on the centre spot. Every robot's whole body is in its own half; the
//    non-kicking team's bodies are wholly outside the centre circle (rules of the time). The
//    spots, for up to kMaxRobotsPerTeam robots per team, are fixed: a team's goalkeeper stands
//    in front of the middle of its own goal; the kicking team's first field player stands just
//    behind the ball; the others spread over the own half (kSpreadSpots in referee.cpp, given
//    for the 9×5 m field and scaled with the field's length and width). Field players take the
//    spots in robot index order. Robots may stand on each other's spots: whatever fits is
//    placed, repeatedly; robots still left over are first parked out of the way of every spot
//    (a fixed scan from the side lines inwards), then placed. All placement goes through the
//    World's own checks, so nothing overlaps a robot, the ball, a wall or a pole.
//  * Goal. The ball has wholly crossed the goal line between the posts: its centre lies inside
//    the goal (Field::goal(end).inside) and more than one ball radius behind the goal line (rules
//    of the time, as in football). A goal in the goal at End::own counts for Team::opponent and
//    vice versa (own goals count for the other team, as in football). It is counted once: the
//    game stops, and at the first observe() restart_pause_s after the goal the conceding team
//    kicks off.
//  * 10-second rule. A robot is "in" a penalty area when any part of its body rectangle (the
//    flippers not counted) overlaps the area (assumption: the stricter reading, what a human
//    referee sees). Its time in the area is the simulated time of an uninterrupted stay,
//    sampled at every observe(); leaving the area resets it. Which areas count is configurable:
//    both (default, the paper's footnote 5 and LeavePenaltyArea say "a goal area", "a penalty
//    area", without "own") or only the robot's own. The goalkeepers (RefereeConfig::goalkeepers,
//    robot indices) are exempt in their own penalty area, never in the other one. A stay longer
//    than penalty_area_limit_s is one violation event (one per stay, however long it lasts);
//    the consequence is configurable: record it only (default; the paper does not say what a
//    violation cost) or also place the robot just outside the area (its time then resets).
//    The limit is exceeded when the time is strictly greater than the limit.
//  * Dropped ball. The ball is stuck when it moves slower than stuck_speed and at least two
//    robots touch it — of both teams unless stuck_needs_both_teams is false (the paper's
//    WaitAndBlock situation; "touch": the ball is within stuck_contact_margin of a robot's body
//    rectangle, or held in its flippers), or — with stuck_counts_walls — one robot touches it
//    and it touches a wall block or a pole (within the same margin). A ball slower than
//    stuck_speed for idle_time_s, touched or not, is dropped the same way (play at a
//    standstill). Stuck for longer than
//    stuck_time_s (uninterrupted, sampled at every observe()) the referee drops the ball: it is
//    placed still on the nearest neutral spot with no robot body within dropped_ball_clearance of
//    the ball's edge. Neutral spots (assumption, not from the paper or the rules): the centre spot
//    and the four points (±L/4, ±W/4) of a field L long and W wide. If none is clear, the nearest
//    one where the ball fits is taken. Robots are not moved; play goes on at once.
//  * Ball out (2002 field, Boundary::poles, only). The ball has wholly crossed a side line or a
//    goal line outside the goal: its centre is more than a ball radius beyond the line. The
//    referee puts it back in play at once, still, ball_out_inset inside the lines at the
//    nearest point of the field (its position clamped into the field shrunk by the inset); if a
//    robot is within dropped_ball_clearance of it, the nearest clear spot along that line, in
//    0.25 m steps, alternating sides; failing that, a neutral spot as for a dropped ball
//    (assumption: the 2002 rules' throw-ins, corner and goal kicks are not modelled; no team
//    gets the ball). With walls the ball cannot leave the field, and this rule is not applied.
//  * Stopped play. Between a goal or the end of a half and the next kick-off, nothing is judged
//    (no goals, no 10-second times, no stuck ball); the timers restart from zero at kick-off.
//  * Sampling. The referee sees the world only when observe() is called (after every
//    World::step_cycle, 100 ms). A ball that entered and left a goal within one call is not
//    seen; with a 0.5 m deep goal and the walls' restitution of 0.6 that takes a ball faster
//    than about 7.5 m/s, nearly twice a strong kick.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <csf/model/game_state.hpp>

#include "csf/sim/config.hpp"
#include "csf/sim/world.hpp"

namespace csf::sim {

/// Kick-off spots exist for this many robots per team (goalkeeper included).
inline constexpr int kMaxRobotsPerTeam = 6;

struct RefereeConfig {
  // "A game lasts 2×10 minutes" (paper, section I).
  double half_duration_s = 600.0;  // s, > 0
  int halves = 2;                  // [1, 10]
  // The pause between a goal and the kick-off, and between the halves (assumed, short to keep
  // simulated matches brisk; the paper gives no figure).
  double restart_pause_s = 2.0;    // s, >= 0
  double half_time_break_s = 2.0;  // s, >= 0

  // The 10-second rule (paper, footnote 5).
  double penalty_area_limit_s = 10.0;  // s, > 0
  enum class PenaltyAreas : std::uint8_t {
    both,      // any penalty area (the paper's wording)
    own_only,  // only the robot's own penalty area
  };
  PenaltyAreas penalty_areas = PenaltyAreas::both;
  enum class PenaltyAreaConsequence : std::uint8_t {
    record,            // an event, nothing else
    remove_from_area,  // an event, and the robot is placed just outside the area
  };
  PenaltyAreaConsequence consequence = PenaltyAreaConsequence::record;
  // Robot indices of the goalkeepers, at most one per team; exempt in their own penalty area.
  std::vector<int> goalkeepers{};

  // Dropped ball (assumed figures; the paper gives none).
  double stuck_time_s = 5.0;           // s, > 0
  double stuck_speed = 0.1;            // m/s, >= 0: the ball is "nearly still" below this
  double stuck_contact_margin = 0.05;  // m, [0, 0.5]: gap between ball and body still "touching"
  bool stuck_needs_both_teams = true;  // false: any two robots
  // A ball pinned against a wall, a goal wall or a pole by one robot is stuck too (assumed: a
  // robot pressing the ball into the wall blocks play as two robots do; without this a ball
  // pushed into the wall by one opponent stays there, out of everyone's view, for minutes).
  bool stuck_counts_walls = true;
  // A ball nearly still (below stuck_speed) this long, touched or not, is dropped too (assumed:
  // play that has come to a standstill, e.g. a ball hidden in a corner behind a cluster of
  // robots that push against each other). 0: never.
  double idle_time_s = 15.0;            // s, >= 0
  double dropped_ball_clearance = 0.5;  // m, >= 0: robot bodies at least this far from the
                                        // edge of a dropped or put-back ball, if possible

  // 2002: where the ball is put back, measured inside the lines (assumed).
  double ball_out_inset = 0.5;  // m, (ball radius, half the field width)
};

enum class EventKind : std::uint8_t {
  kick_off,                // team: the kicking team
  goal,                    // team: the scoring team
  half_time,               // the end of a half that is not the last
  full_time,               // the end of the last half: finished()
  penalty_area_violation,  // team, robot: the robot stayed too long in a penalty area
  dropped_ball,            // the ball was stuck and is dropped on a neutral spot
  ball_out,                // 2002: the ball left the field and is put back
};

const char* to_string(EventKind kind);

struct RefereeEvent {
  double t_s = 0.0;  // World::time() when the referee saw it
  EventKind kind = EventKind::kick_off;
  std::optional<Team> team;  // see EventKind
  int robot = -1;            // penalty_area_violation: the robot; otherwise -1
  std::string text;          // one sentence for people, e.g. "goal for the opponent team (1:2)"
};

struct Score {
  int own = 0;
  int opponent = 0;
  int of(Team team) const { return team == Team::own ? own : opponent; }
  bool operator==(const Score&) const = default;
};

class Referee {
 public:
  /// Watches `world`, which must outlive the referee. Throws csf::Error(config_invalid) naming
  /// the key, the value and the allowed range, e.g. "referee.half_duration_s = -1 must be a
  /// positive finite number of seconds"; goalkeepers must be robots of the world, at most one
  /// per team.
  explicit Referee(World& world, RefereeConfig config = {});

  /// Places all robots and the ball for a kick-off by `kicking` (see the header comment) and
  /// restarts the 10-second and stuck-ball timers. The first call starts the match (half 1, its
  /// clock from now). Later calls re-place a kick-off (and resume play) without touching the
  /// clock, except during the half-time break: that kick-off begins the next half. observe()
  /// calls it itself after a goal and after the break.
  /// Throws config_invalid if a team has more than kMaxRobotsPerTeam robots or the spots do not
  /// fit the field; throws if the match is finished.
  void kick_off(Team kicking);

  /// Starts the match (half 1, its clock from now) with robots and ball where they are, for
  /// scripted play; `kicking` counts as the team that kicked off (the next half's kick-off goes
  /// to the other). Records a kick_off event. Throws config_invalid if the match has started.
  void start_in_place(Team kicking);

  /// Judges the world as it is now; call after every World::step_cycle(). Does nothing before
  /// the first kick_off() and after full time. May place the ball and robots (restarts, dropped
  /// ball, ball out, removal from a penalty area).
  void observe();

  Score score() const { return score_; }
  /// 0 before the first kick-off, then 1, 2, ... (stays at the last half after full time).
  int half() const { return half_; }
  bool finished() const { return finished_; }
  /// True between the kick-off and the next goal or end of a half.
  bool in_play() const { return state_ == State::playing; }
  /// Every event so far, in order.
  const std::vector<RefereeEvent>& events() const { return events_; }
  /// The events since the last call, in order.
  std::vector<RefereeEvent> take_new_events();
  /// The referee's decisions as the team `team` is told them (the referee box): stopped before
  /// the first kick-off, between a goal or the end of a half and the next kick-off, and after
  /// full time; playing from a kick-off on. The last kick-off's time (its event's, in the
  /// world's clock) and whether `team` kicked it off.
  model::GameState game_state(Team team) const;
  /// The robot's current uninterrupted time in a penalty area that counts for it (0 outside).
  /// Throws config_invalid on an unknown robot.
  double time_in_penalty_area(int robot) const;
  /// How long the ball has been stuck (0 if it is not).
  double time_stuck() const { return stuck_s_; }
  const RefereeConfig& config() const { return config_; }

 private:
  enum class State : std::uint8_t { not_started, playing, stopped, finished };

  void record(EventKind kind, std::optional<Team> team, int robot, std::string text);
  void reset_timers();
  void restart();
  bool check_goal();
  bool check_half_end();
  void check_ball_out();
  void check_penalty_areas();
  void check_stuck();
  void drop_ball();
  bool is_goalkeeper(int robot) const;

  World* world_;
  RefereeConfig config_;
  State state_ = State::not_started;
  bool finished_ = false;
  int half_ = 0;
  Team first_kick_off_ = Team::own;
  double half_start_s_ = 0.0;
  double restart_at_s_ = 0.0;
  Team restart_kicking_ = Team::own;
  bool restart_new_half_ = false;  // the pending restart begins the next half
  double last_observed_s_ = 0.0;
  Score score_;
  std::vector<double> area_time_s_;   // per robot: the current stay
  std::vector<double> area_entry_s_;  // per robot: when the stay began; < 0: outside
  std::vector<bool> area_violated_;   // per robot: this stay already recorded
  double stuck_s_ = 0.0;
  double stuck_since_s_ = -1.0;  // < 0: the ball is not stuck
  double idle_since_s_ = -1.0;   // < 0: the ball moves
  std::vector<RefereeEvent> events_;
  std::size_t taken_ = 0;
};

}  // namespace csf::sim
