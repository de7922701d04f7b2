#pragma once
// Runs kernel players (csf::Player) in the simulated world: the host of a simulated match.
// Robot players drive one robot of the World each and read its sensors through the sensor
// plugins (csf_sim_sensors, via csf/sim/sensor_link.hpp); off-field players (the global sensor
// integration, team player model::kGlobalIntegrator) only exchange team messages. Every
// player talks to the others through the caller's TeamTransport, so latency, jitter and loss
// are the channel model's.
//
//   csf::InProcessBus bus(seed);
//   csf::sim::TeamHost host(world, suite, bus, registry);
//   host.add_robot_player(0, {0, 1}, field_player_setup);
//   host.add_offfield_player({0, csf::model::kGlobalIntegrator}, integration_setup);
//   for (int k = 0; k < 100; ++k) {
//     const auto cycle = host.step();         // one 100 ms control cycle
//     if (!cycle.ok()) report(cycle);         // failures are reported, never fatal
//   }
//
// One step(), at the world's time `now` (World::time(), before the physics step):
//   1. deliver the team messages due by `now` (TeamTransport::deliver); each player's
//      csf.model.TeamInbox holds exactly the messages delivered to it in this step;
//   2. write each robot player's csf.sim.SimulatedRobot (its robot's sensors) and, if it reads
//      it, its csf.model.AppliedCommand (the command given to the world in the last step);
//   3. run every player's cycle (Player::run_cycle(now, period)), in the order they were added;
//   4. publish each player's csf.model.TeamOutbox, then its csf.model.RoleOutbox (role
//      negotiation's messages), then its csf.model.SkillOutbox (the running skill's),
//      through its TeamEndpoint (which stamps team, sender, sequence number and `now`), then
//      empty the outboxes;
//   5. give each robot player's csf.model.MotionCommand to the world (World::set_command);
//   6. advance the world by one control period (World::step_cycle).
// So sensors see the world at `now`, and a command computed in cycle k moves the robot in cycle
// k's physics step; a message sent in cycle k arrives in the first cycle at or after its arrival
// time (never in cycle k itself).
//
// Two teams in one world: each has its own host (and its own transport: a team's messages are
// its own), and the caller runs one cycle as host_a.run_cycle(), host_b.run_cycle() (steps 1–5:
// both teams sense the same world and command their robots), then world.step_cycle() once.
//
// Field frame: a host gives its players the world in a FieldFrame (csf/sim/field_frame.hpp): the
// world's own (default, the own team's, defending −x) or mirrored (the second team's, defending
// +x, whose stack still assumes its own goal at −x). Each robot player's sensors go through a
// FramedSensorSource in that frame; commands and applied commands are in the robot frame and
// need nothing. Whatever the caller gives a player in field coordinates (e.g. a localization
// start pose) it converts with frame().to_player().
//
// Inputs: a player's setup gets "csf.model.TeamInbox" and "csf.model.GameState" (every player),
// "csf.sim.SimulatedRobot" and "csf.model.AppliedCommand" (robot players) added to
// PlayerSetup::inputs when one of its components or skills requires it and none provides it
// (and it is not listed yet), so a setup that does not use them is scheduled exactly as
// written. The host writes the inbox and the sensors every cycle regardless (an unused value is
// harmless), the applied command and the game state when the player's blackboard has a slot for
// them. The game state is the caller's: the referee's decisions as seen by this host's team
// (set_game_state, in the players' own terms: "own" is this host's team); until it is set it
// is the default, phase unknown.
//
// Failures never stop the host: a component that throws is in that player's CycleReport and
// the other players run. What the host itself cannot do for a player (a command the world
// refuses, a message the transport refuses) is reported in the same report under the
// component name "<host>". When the component providing the motion command failed in a cycle,
// the robot is commanded to stop (its half-written command is not trusted); likewise the
// outbox of a failed provider is emptied without being sent. A robot player without any
// motion command provider is commanded to stop every cycle.
//
// Lifetimes: the World, the SensorSuite (built on that World), the TeamTransport and the
// ComponentRegistry are the caller's and must outlive the host; the host keeps references. The
// host subscribes each player's address on the transport (replacing any handler already there)
// and unsubscribes them in its destructor. One thread: step() is not reentrant.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <csf/model/game_state.hpp>
#include <csf/player.hpp>
#include <csf/registry.hpp>
#include <csf/time.hpp>
#include <csf/transport.hpp>

#include "csf/sim/field_frame.hpp"

namespace csf::sim {

class World;
class SensorSuite;

/// What one player did in one step.
struct PlayerCycle {
  std::string player;  // the player's name (PlayerSetup::name)
  Address address;
  int robot = -1;  // the world's robot index; -1 for an off-field player
  CycleReport report;
  std::size_t received = 0;  // messages in its inbox this cycle
  std::size_t sent = 0;      // messages published from its outbox this cycle
};

/// One step of the whole team(s): every player's report, in the order the players were added.
struct HostCycle {
  std::uint64_t cycle = 0;  // counted from 0, per host
  TimePoint time{};         // the world's time at the start of the step
  std::vector<PlayerCycle> players;
  bool ok() const;
  /// Every failure, as "player 'name': component 'c': message", one per entry.
  std::vector<std::string> failures() const;
};

class TeamHost {
 public:
  /// The name under which the host reports its own failures in a player's CycleReport.
  static constexpr const char* kHostComponent = "<host>";

  /// `frame`: the field frame the players sense in (see the header comment).
  TeamHost(World& world, SensorSuite& sensors, TeamTransport& transport,
           const ComponentRegistry& registry, FieldFrame frame = FieldFrame::world());
  ~TeamHost();
  TeamHost(const TeamHost&) = delete;
  TeamHost& operator=(const TeamHost&) = delete;

  /// Adds a player driving robot `robot` of the world. Throws csf::Error(config_invalid) for a
  /// robot the world does not have, a robot or address already taken, and whatever Player's
  /// constructor throws (unknown component, schedule problems), naming the player.
  Player& add_robot_player(int robot, Address address, PlayerSetup setup);
  /// Adds a player with no robot (e.g. the global sensor integration at player
  /// model::kGlobalIntegrator). Same errors, robot aside.
  Player& add_offfield_player(Address address, PlayerSetup setup);

  /// One control cycle (see the header comment for the order). Never throws for a failing
  /// component; throws only if the world itself cannot step.
  HostCycle step();
  /// Steps 1–5 of a cycle, without the physics: for several hosts sharing one world, whose
  /// caller steps the world once after every host ran (World::step_cycle). Counts as a cycle.
  HostCycle run_cycle();

  /// What every player of this host reads as csf.model.GameState from the next cycle on (the
  /// kick-off time in the host's clock: now() of the cycle of the whistle).
  void set_game_state(const model::GameState& state) { game_state_ = state; }
  const model::GameState& game_state() const { return game_state_; }

  /// The world's time: where the next step() runs.
  TimePoint now() const;
  /// The control period (WorldConfig::control_period_s).
  Duration period() const;
  std::uint64_t cycles() const { return cycle_; }
  std::size_t player_count() const { return players_.size(); }
  /// The field frame of this host's players.
  FieldFrame frame() const { return frame_; }
  /// The player at an address; throws csf::Error(config_invalid) if there is none.
  Player& player(Address address);

 private:
  struct Hosted;
  Player& add(int robot, Address address, PlayerSetup setup);
  void apply_command(Hosted& hosted, PlayerCycle& cycle);
  void publish_outbox(Hosted& hosted, PlayerCycle& cycle, TimePoint now);

  World* world_;
  SensorSuite* sensors_;
  TeamTransport* transport_;
  const ComponentRegistry* registry_;
  FieldFrame frame_;
  std::vector<std::unique_ptr<Hosted>> players_;  // stable addresses: handlers point into them
  std::uint64_t cycle_ = 0;
  model::GameState game_state_;
};

}  // namespace csf::sim
