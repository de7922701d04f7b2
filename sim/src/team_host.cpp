// TeamHost: kernel players in the simulated world (see csf/sim/team_host.hpp for the order of a
// step and the rules on inputs, failures and lifetimes).
#include "csf/sim/team_host.hpp"

#include <fmt/format.h>

#include <chrono>
#include <optional>
#include <set>
#include <utility>

#include <csf/error.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/team_message.hpp>

#include "csf/sim/sensor_link.hpp"
#include "csf/sim/sensors.hpp"
#include "csf/sim/world.hpp"

namespace csf::sim {

struct TeamHost::Hosted {
  int robot = -1;
  Address address;
  std::unique_ptr<Player> player;
  std::optional<TeamEndpoint> endpoint;
  std::optional<SuiteSensorSource> suite;     // robot players only: the world's sensors
  std::optional<FramedSensorSource> sensors;  // the same in the host's field frame
  // Filled by the transport's handler whenever it delivers; moved into the inbox by step().
  std::vector<model::TeamMessage> arrived;
  // Components whose failure makes their output untrustworthy for the host.
  std::set<std::string> motion_providers;
  std::set<std::string> outbox_providers;
  std::set<std::string> role_outbox_providers;
  std::set<std::string> skill_outbox_providers;
  model::MotionCommand applied;  // given to the world in the last step (robot players)
};

namespace {

std::string describe(Address a) {
  return fmt::format("team {} player {}", a.team, a.player);
}

// What the setup's components and skills require and provide, as far as the registry knows
// them (an unknown type is left to Player's constructor, which names it).
struct Declared {
  std::set<RepresentationId> required;
  std::set<RepresentationId> provided;
  std::set<std::string> motion_providers;
  std::set<std::string> outbox_providers;
  std::set<std::string> role_outbox_providers;
  std::set<std::string> skill_outbox_providers;
};

Declared declared(const ComponentRegistry& registry, const PlayerSetup& setup) {
  Declared out;
  const RepresentationId motion = representation_id<model::MotionCommand>();
  const RepresentationId outbox = representation_id<model::TeamOutbox>();
  const RepresentationId role_outbox = representation_id<model::RoleOutbox>();
  const RepresentationId skill_outbox = representation_id<model::SkillOutbox>();
  for (const auto* list : {&setup.components, &setup.skills}) {
    for (const auto& c : *list) {
      const ComponentType* type = registry.find(c.type);
      if (type == nullptr) continue;
      for (const auto& r : type->spec.required()) out.required.insert(r.id);
      for (const auto& r : type->spec.provided()) {
        out.provided.insert(r.id);
        if (r.id == motion) out.motion_providers.insert(c.instance_name());
        if (r.id == outbox) out.outbox_providers.insert(c.instance_name());
        if (r.id == role_outbox) out.role_outbox_providers.insert(c.instance_name());
        if (r.id == skill_outbox) out.skill_outbox_providers.insert(c.instance_name());
      }
    }
  }
  return out;
}

// Lists `name` as an input when a component needs it from the host.
void add_input_if_needed(PlayerSetup& setup, const Declared& d, RepresentationId id) {
  const std::string name = representation_name(id);
  if (!d.required.contains(id) || d.provided.contains(id)) return;
  for (const auto& input : setup.inputs) {
    if (input == name) return;
  }
  setup.inputs.push_back(name);
}

bool failed(const CycleReport& report, const std::set<std::string>& components) {
  for (const auto& f : report.failures) {
    if (components.contains(f.component)) return true;
  }
  return false;
}

void host_failure(PlayerCycle& cycle, std::string message) {
  cycle.report.failures.push_back({TeamHost::kHostComponent, std::move(message)});
}

// Sends an outbox's messages unless its provider failed this cycle (its half-written messages are
// not trusted), and empties it. `H` is TeamHost::Hosted (deduced: the type is private).
template <class Outbox, class H>
void publish_messages(H& h, const std::set<std::string>& providers, PlayerCycle& cycle,
                      TimePoint now) {
  Blackboard& board = h.player->blackboard();
  if (!board.has(representation_id<Outbox>())) return;
  auto& outbox = board.get<Outbox>();
  if (!failed(cycle.report, providers)) {
    for (auto& message : outbox.messages) {
      try {
        h.endpoint->send(std::move(message), now);
        ++cycle.sent;
      } catch (const std::exception& e) {
        host_failure(cycle, fmt::format("a team message was not sent: {}", e.what()));
      }
    }
  }
  outbox.messages.clear();  // sent once; the provider fills it afresh
}

}  // namespace

bool HostCycle::ok() const {
  for (const auto& p : players) {
    if (!p.report.ok()) return false;
  }
  return true;
}

std::vector<std::string> HostCycle::failures() const {
  std::vector<std::string> out;
  for (const auto& p : players) {
    for (const auto& f : p.report.failures) {
      out.push_back(
          fmt::format("player '{}': component '{}': {}", p.player, f.component, f.message));
    }
  }
  return out;
}

TeamHost::TeamHost(World& world, SensorSuite& sensors, TeamTransport& transport,
                   const ComponentRegistry& registry, FieldFrame frame)
    : world_(&world),
      sensors_(&sensors),
      transport_(&transport),
      registry_(&registry),
      frame_(frame) {
  // Registered now so that a setup may name it as an input before any plugin mentioned it.
  (void)representation_id<SimulatedRobot>();
}

TeamHost::~TeamHost() {
  for (const auto& hosted : players_) {
    try {
      transport_->unsubscribe(hosted->address);
    } catch (...) {
      // A transport that cannot unsubscribe must not turn destruction into termination.
    }
  }
}

Player& TeamHost::add_robot_player(int robot, Address address, PlayerSetup setup) {
  if (robot < 0 || robot >= world_->robot_count()) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("player '{}': robot {} is not in the world (it has {} robots)",
                            setup.name, robot, world_->robot_count()));
  }
  for (const auto& hosted : players_) {
    if (hosted->robot == robot) {
      throw Error(ErrorCode::config_invalid,
                  fmt::format("player '{}': robot {} is already driven by player '{}'", setup.name,
                              robot, hosted->player->name()));
    }
  }
  return add(robot, address, std::move(setup));
}

Player& TeamHost::add_offfield_player(Address address, PlayerSetup setup) {
  return add(-1, address, std::move(setup));
}

Player& TeamHost::add(int robot, Address address, PlayerSetup setup) {
  for (const auto& hosted : players_) {
    if (hosted->address == address) {
      throw Error(ErrorCode::config_invalid,
                  fmt::format("player '{}': address {} is already taken by player '{}'", setup.name,
                              describe(address), hosted->player->name()));
    }
  }
  const Declared d = declared(*registry_, setup);
  add_input_if_needed(setup, d, representation_id<model::TeamInbox>());
  add_input_if_needed(setup, d, representation_id<model::GameState>());
  if (robot >= 0) add_input_if_needed(setup, d, representation_id<SimulatedRobot>());
  if (robot >= 0) add_input_if_needed(setup, d, representation_id<model::AppliedCommand>());

  auto hosted = std::make_unique<Hosted>();
  hosted->robot = robot;
  hosted->address = address;
  hosted->player = std::make_unique<Player>(*registry_, setup);  // throws naming the player
  hosted->endpoint.emplace(*transport_, address);
  if (robot >= 0) {
    hosted->suite.emplace(*sensors_, robot);
    hosted->sensors.emplace(*hosted->suite, frame_);  // points into *hosted: stable address
  }
  hosted->motion_providers = d.motion_providers;
  hosted->outbox_providers = d.outbox_providers;
  hosted->role_outbox_providers = d.role_outbox_providers;
  hosted->skill_outbox_providers = d.skill_outbox_providers;
  Hosted* target = hosted.get();
  transport_->subscribe(address,
                        [target](const model::TeamMessage& m) { target->arrived.push_back(m); });
  players_.push_back(std::move(hosted));
  return *target->player;
}

TimePoint TeamHost::now() const {
  return TimePoint(from_seconds(world_->time()));
}

Duration TeamHost::period() const {
  return from_seconds(world_->config().control_period_s);
}

Player& TeamHost::player(Address address) {
  for (const auto& hosted : players_) {
    if (hosted->address == address) return *hosted->player;
  }
  throw Error(ErrorCode::config_invalid,
              fmt::format("no player at {} in this host", describe(address)));
}

HostCycle TeamHost::step() {
  HostCycle out = run_cycle();
  // 6. Physics.
  world_->step_cycle();
  return out;
}

HostCycle TeamHost::run_cycle() {
  HostCycle out;
  out.cycle = cycle_;
  out.time = now();
  const Duration period = this->period();
  out.players.resize(players_.size());

  // 1. Messages due by now; each inbox holds what arrived since the previous step.
  transport_->deliver(out.time);
  for (std::size_t i = 0; i < players_.size(); ++i) {
    Hosted& h = *players_[i];
    PlayerCycle& cycle = out.players[i];
    cycle.player = h.player->name();
    cycle.address = h.address;
    cycle.robot = h.robot;
    cycle.received = h.arrived.size();
    h.player->blackboard().put(model::TeamInbox{std::move(h.arrived)});
    h.arrived.clear();
    // 2. The robot's sensors, for the sensor plugins.
    if (h.sensors) h.player->blackboard().put(SimulatedRobot{&*h.sensors, h.robot});
    // What the robot executed in the last cycle (stall detection), if a component reads it.
    Blackboard& board = h.player->blackboard();
    if (h.robot >= 0 && board.has(representation_id<model::AppliedCommand>())) {
      board.put(model::AppliedCommand{h.applied});
    }
    // What the referee has decided, if a component reads it.
    if (board.has(representation_id<model::GameState>())) board.put(game_state_);
  }
  // 3. Every player's cycle.
  for (std::size_t i = 0; i < players_.size(); ++i) {
    PlayerCycle& cycle = out.players[i];
    try {
      cycle.report = players_[i]->player->run_cycle(out.time, period);
    } catch (const std::exception& e) {
      cycle.report.cycle = players_[i]->player->cycles_run();
      cycle.report.time = out.time;
      host_failure(cycle, fmt::format("the player's cycle failed: {}", e.what()));
    }
  }
  // 4. and 5. What the players produced leaves them.
  for (std::size_t i = 0; i < players_.size(); ++i) {
    publish_outbox(*players_[i], out.players[i], out.time);
    if (players_[i]->robot >= 0) apply_command(*players_[i], out.players[i]);
  }
  ++cycle_;
  return out;
}

void TeamHost::publish_outbox(Hosted& h, PlayerCycle& cycle, TimePoint now) {
  // The observation reporter's outbox first, then role negotiation's, then the running
  // skill's: all are sent alike.
  publish_messages<model::TeamOutbox>(h, h.outbox_providers, cycle, now);
  publish_messages<model::RoleOutbox>(h, h.role_outbox_providers, cycle, now);
  publish_messages<model::SkillOutbox>(h, h.skill_outbox_providers, cycle, now);
}

void TeamHost::apply_command(Hosted& h, PlayerCycle& cycle) {
  model::MotionCommand command;  // the default stops the robot
  const Blackboard& board = h.player->blackboard();
  if (board.has(representation_id<model::MotionCommand>()) &&
      !failed(cycle.report, h.motion_providers)) {
    command = board.get<model::MotionCommand>();
  }
  try {
    world_->set_command(h.robot, command);
    h.applied = command;
  } catch (const std::exception& e) {
    host_failure(
        cycle, fmt::format("the world refused the motion command, the robot stops: {}", e.what()));
    world_->set_command(h.robot, model::MotionCommand{});
    h.applied = model::MotionCommand{};
  }
}

}  // namespace csf::sim
