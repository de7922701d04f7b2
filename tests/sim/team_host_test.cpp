// TeamHost: kernel players in the simulated world. Small in-process components (registered with
// ComponentRegistry::add_builtin) drive, talk and fail; the real csf_sim_sensors plugin is loaded
// for the plugin path. Everything runs on simulated time with fixed seeds and zero jitter.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <csf/error.hpp>
#include <csf/model/game_state.hpp>
#include <csf/model/motion.hpp>
#include <csf/model/sensors.hpp>
#include <csf/model/team_message.hpp>
#include <csf/plugin.hpp>
#include <csf/registry.hpp>
#include <csf/sim/sensor_link.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/team_host.hpp>
#include <csf/sim/world.hpp>
#include <csf/transport.hpp>

namespace host_test {

// What the test components record on their player's blackboard, for the test to read.
struct DriveLog {
  std::vector<csf::model::Odometry> odometry;  // as read in each cycle
};
struct InboxLog {
  std::vector<std::size_t> per_cycle;  // inbox size in each cycle
  std::vector<csf::model::MessageHeader> headers;
  std::vector<std::uint64_t> cycle_received;  // per header: the cycle it was in the inbox
};
struct ScanLog {
  std::vector<std::size_t> sizes;
  std::vector<csf::TimePoint> stamps;
};
struct GameLog {
  std::vector<csf::model::GameState> per_cycle;
};

}  // namespace host_test

CSF_REPRESENTATION(host_test::DriveLog, "test.host.DriveLog");
CSF_REPRESENTATION(host_test::InboxLog, "test.host.InboxLog");
CSF_REPRESENTATION(host_test::ScanLog, "test.host.ScanLog");
CSF_REPRESENTATION(host_test::GameLog, "test.host.GameLog");

namespace host_test {
namespace {

using csf::Address;
using csf::ComponentConfig;
using csf::ComponentKind;
using csf::ComponentSpec;
using csf::Context;
using csf::ParameterSpec;
using csf::PlayerSetup;
using csf::model::MotionCommand;
using csf::model::Odometry;
using csf::sim::HostCycle;
using csf::sim::SensorConfig;
using csf::sim::SensorSuite;
using csf::sim::SimulatedRobot;
using csf::sim::TeamHost;
using csf::sim::World;
using csf::sim::WorldConfig;
using namespace std::chrono_literals;

// The robot's odometry through the host's link (the plugin's SimOdometry, in-process).
class LinkedOdometry final : public csf::Component {
 public:
  static ComponentSpec describe() {
    return ComponentSpec("LinkedOdometry", ComponentKind::sensor)
        .requires_<SimulatedRobot>()
        .provides<Odometry>();
  }
  void tick(Context& ctx) override {
    const auto& link = ctx.read<SimulatedRobot>();
    if (link.sensors == nullptr) throw csf::Error(csf::ErrorCode::config_invalid, "no link");
    ctx.write<Odometry>() = link.sensors->odometry(ctx.now());
  }
};

// Reads the odometry and commands (v, omega) up to cycle `until` (-1: always), then stops.
class ConstantDrive final : public csf::Component {
 public:
  static ComponentSpec describe() {
    return ComponentSpec("ConstantDrive", ComponentKind::other)
        .parameter(ParameterSpec::real("v", 0.0, "m/s", "speed"))
        .parameter(ParameterSpec::real("omega", 0.0, "rad/s", "turn rate"))
        .parameter(ParameterSpec::integer("until", -1, "last cycle that drives; -1: always"))
        .requires_<Odometry>()
        .provides<MotionCommand>()
        .provides<DriveLog>();
  }
  void configure(const csf::Parameters& p) override {
    v_ = p.real("v");
    omega_ = p.real("omega");
    until_ = p.integer("until");
  }
  void tick(Context& ctx) override {
    ctx.write<DriveLog>().odometry.push_back(ctx.read<Odometry>());
    const bool drive = until_ < 0 || static_cast<std::int64_t>(ctx.cycle()) <= until_;
    ctx.write<MotionCommand>() = drive ? MotionCommand{.v = v_, .omega = omega_} : MotionCommand{};
  }

 private:
  double v_ = 0.0, omega_ = 0.0;
  std::int64_t until_ = -1;
};

// Publishes one (empty) message every cycle.
class Announcer final : public csf::Component {
 public:
  static ComponentSpec describe() {
    return ComponentSpec("Announcer", ComponentKind::other).provides<csf::model::TeamOutbox>();
  }
  void tick(Context& ctx) override {
    ctx.write<csf::model::TeamOutbox>().messages.push_back(csf::model::TeamMessage{});
  }
};

// Announces a two-point path every cycle through the path outbox (as a path-following skill).
class PathAnnouncer final : public csf::Component {
 public:
  static ComponentSpec describe() {
    return ComponentSpec("PathAnnouncer", ComponentKind::other).provides<csf::model::SkillOutbox>();
  }
  void tick(Context& ctx) override {
    csf::model::TeamMessage m;
    m.path = csf::model::PathAnnouncement{csf::model::Role::active, {{0.0, 0.0}, {1.0, 0.5}}, 0.9};
    ctx.write<csf::model::SkillOutbox>().messages.push_back(m);
  }
};

// Publishes one role announcement every cycle through the role outbox, and fails when told to.
class RoleAnnouncer final : public csf::Component {
 public:
  static ComponentSpec describe() {
    return ComponentSpec("RoleAnnouncer", ComponentKind::other)
        .parameter(csf::ParameterSpec::integer("fail_from", -1, "cycle from which it throws"))
        .provides<csf::model::RoleOutbox>();
  }
  void configure(const csf::Parameters& p) override { fail_from_ = p.integer("fail_from"); }
  void tick(Context& ctx) override {
    csf::model::TeamMessage m;
    m.role = csf::model::RoleAnnouncement{};
    m.role->state.role = csf::model::Role::support;
    ctx.write<csf::model::RoleOutbox>().messages.push_back(m);
    if (fail_from_ >= 0 && static_cast<std::int64_t>(ctx.cycle()) >= fail_from_) {
      throw std::runtime_error("role announcer failed");
    }
  }

 private:
  std::int64_t fail_from_ = -1;
};

// Counts what arrives in the inbox each cycle.
class InboxCounter final : public csf::Component {
 public:
  static ComponentSpec describe() {
    return ComponentSpec("InboxCounter", ComponentKind::other)
        .requires_<csf::model::TeamInbox>()
        .provides<InboxLog>();
  }
  void tick(Context& ctx) override {
    const auto& inbox = ctx.read<csf::model::TeamInbox>();
    auto& log = ctx.write<InboxLog>();
    log.per_cycle.push_back(inbox.messages.size());
    for (const auto& m : inbox.messages) {
      log.headers.push_back(m.header);
      log.cycle_received.push_back(ctx.cycle());
    }
  }
};

// Records the game state it reads each cycle.
class GameWatcher final : public csf::Component {
 public:
  static ComponentSpec describe() {
    return ComponentSpec("GameWatcher", ComponentKind::other)
        .requires_<csf::model::GameState>()
        .provides<GameLog>();
  }
  void tick(Context& ctx) override {
    ctx.write<GameLog>().per_cycle.push_back(ctx.read<csf::model::GameState>());
  }
};

// Always throws.
class Thrower final : public csf::Component {
 public:
  static ComponentSpec describe() { return ComponentSpec("Thrower", ComponentKind::other); }
  void tick(Context&) override { throw std::runtime_error("broken on purpose"); }
};

// Writes a fast command, then throws: the host must not trust the half-written command.
class FailingDrive final : public csf::Component {
 public:
  static ComponentSpec describe() {
    return ComponentSpec("FailingDrive", ComponentKind::other).provides<MotionCommand>();
  }
  void tick(Context& ctx) override {
    ctx.write<MotionCommand>() = {.v = 1.0};
    throw std::runtime_error("failed after writing");
  }
};

// Writes a command the world refuses (not finite).
class NanDrive final : public csf::Component {
 public:
  static ComponentSpec describe() {
    return ComponentSpec("NanDrive", ComponentKind::other).provides<MotionCommand>();
  }
  void tick(Context& ctx) override {
    ctx.write<MotionCommand>() = {.v = std::numeric_limits<double>::quiet_NaN()};
  }
};

// Records the size and stamp of the laser scan every cycle.
class ScanCounter final : public csf::Component {
 public:
  static ComponentSpec describe() {
    return ComponentSpec("ScanCounter", ComponentKind::filter)
        .requires_<csf::model::LaserScan>()
        .provides<ScanLog>();
  }
  void tick(Context& ctx) override {
    const auto& scan = ctx.read<csf::model::LaserScan>();
    auto& log = ctx.write<ScanLog>();
    log.sizes.push_back(ctx.updated<csf::model::LaserScan>() ? scan.ranges.size() : 0);
    log.stamps.push_back(scan.stamp);
  }
};

WorldConfig three_robots() {
  WorldConfig config;
  config.ball_position = {0.0, -2.0};
  for (const auto& [name, x, y] :
       {std::tuple{"a", -2.0, 0.0}, std::tuple{"b", 1.0, 1.0}, std::tuple{"c", 2.5, -1.0}}) {
    csf::sim::RobotConfig rc;
    rc.name = name;
    rc.pose = {x, y, 0.0};
    config.robots.push_back(rc);
  }
  return config;
}

SensorConfig noise_free_odometry() {
  SensorConfig s;
  s.odometry.translation_sigma = 0.0;
  s.odometry.rotation_sigma = 0.0;
  s.odometry.heading_drift = 0.0;
  return s;
}

ComponentConfig component(std::string type, std::vector<csf::RawParameter> parameters = {}) {
  return {std::move(type), std::move(parameters)};
}

PlayerSetup setup(std::string name, std::vector<ComponentConfig> components) {
  PlayerSetup s;
  s.name = std::move(name);
  s.components = std::move(components);
  return s;
}

class TeamHostTest : public ::testing::Test {
 protected:
  TeamHostTest() {
    registry.add_builtin<LinkedOdometry>();
    registry.add_builtin<ConstantDrive>();
    registry.add_builtin<Announcer>();
    registry.add_builtin<RoleAnnouncer>();
    registry.add_builtin<PathAnnouncer>();
    registry.add_builtin<InboxCounter>();
    registry.add_builtin<Thrower>();
    registry.add_builtin<FailingDrive>();
    registry.add_builtin<NanDrive>();
    registry.add_builtin<ScanCounter>();
    registry.add_builtin<GameWatcher>();
  }

  csf::ComponentRegistry registry;
  World world{three_robots()};
  SensorSuite suite{world, noise_free_odometry(), 17};
  // 150 ms latency, no jitter, no loss: a message sent in cycle k is due 50 ms after k + 1.
  csf::InProcessBus bus{5, csf::LinkModel{.latency = 150ms, .jitter = 0ns, .loss = 0.0}};
  TeamHost host{world, suite, bus, registry};
};

PlayerSetup driver(std::string name, double v, double omega, std::int64_t until = -1) {
  return setup(
      std::move(name),
      {component("LinkedOdometry"),
       component("ConstantDrive", {{"v", v, {}}, {"omega", omega, {}}, {"until", until, {}}})});
}

TEST_F(TeamHostTest, TheRobotDrivesExactlyAsTheWorldDoesUnderTheSameCommands) {
  host.add_robot_player(1, {0, 2}, driver("b", 0.3, 0.2));
  World reference(three_robots());
  for (int k = 0; k < 20; ++k) {
    const HostCycle cycle = host.step();
    ASSERT_TRUE(cycle.ok()) << ::testing::PrintToString(cycle.failures());
    EXPECT_EQ(cycle.cycle, static_cast<std::uint64_t>(k));
    EXPECT_EQ(cycle.time, csf::TimePoint(k * 100ms));
    reference.set_command(1, {.v = 0.3, .omega = 0.2});
    reference.step_cycle();
  }
  const auto got = world.robot(1).pose, want = reference.robot(1).pose;
  EXPECT_EQ(got.x, want.x);
  EXPECT_EQ(got.y, want.y);
  EXPECT_EQ(got.theta, want.theta);
  EXPECT_GT(std::hypot(got.x - 1.0, got.y - 1.0), 0.5);  // 2 s at 0.3 m/s, less the ramp
  EXPECT_NEAR(world.robot(1).velocity.vx, 0.3, 1e-3);
  // The robots nobody drives stay where they were.
  EXPECT_EQ(world.robot(0).pose.x, -2.0);
  EXPECT_EQ(world.robot(2).pose.x, 2.5);
  EXPECT_EQ(host.now(), csf::TimePoint(2s));
  EXPECT_EQ(host.cycles(), 20u);
}

TEST_F(TeamHostTest, ACommandOfCycleKMovesTheRobotInCycleKsPhysicsStep) {
  auto& player = host.add_robot_player(0, {0, 1}, driver("a", 0.5, 0.0, /*until=*/0));
  const auto start = world.robot(0).pose;
  host.step();  // cycle 0: sense at t = 0, command v = 0.5, physics
  const auto after_first = world.robot(0).pose;
  EXPECT_GT(after_first.x, start.x);  // moved within cycle 0 already
  World reference(three_robots());
  reference.set_command(0, {.v = 0.5});
  reference.step_cycle();
  EXPECT_EQ(after_first.x, reference.robot(0).pose.x);

  host.step();  // cycle 1: the odometry sees the state after cycle 0's step; it commands a stop
  reference.set_command(0, {});
  reference.step_cycle();
  EXPECT_EQ(world.robot(0).pose.x, reference.robot(0).pose.x);
  EXPECT_LT(world.robot(0).velocity.vx, reference.robot(0).velocity.vx + 1e-12);

  const auto& log = player.blackboard().get<DriveLog>();
  ASSERT_EQ(log.odometry.size(), 2u);
  EXPECT_EQ(log.odometry[0].stamp, csf::TimePoint(0ms));
  EXPECT_NEAR(log.odometry[0].pose.x, start.x, 1e-9);  // before any physics
  EXPECT_EQ(log.odometry[1].stamp, csf::TimePoint(100ms));
  EXPECT_NEAR(log.odometry[1].pose.x, after_first.x, 1e-6);  // noise-free dead reckoning
}

TEST_F(TeamHostTest, MessagesArriveInAnotherPlayersInboxAfterTheChannelLatency) {
  host.add_robot_player(0, {0, 1}, setup("talker", {component("Announcer")}));
  auto& listener = host.add_robot_player(
      1, {0, 2}, setup("listener", {component("Announcer"), component("InboxCounter")}));
  std::vector<std::size_t> received, sent;
  for (int k = 0; k < 5; ++k) {
    const HostCycle cycle = host.step();
    ASSERT_TRUE(cycle.ok()) << ::testing::PrintToString(cycle.failures());
    received.push_back(cycle.players[1].received);
    sent.push_back(cycle.players[0].sent);
  }
  // Sent at 0, 100, 200 ms; due 150 ms later; delivered at the first step at or after that.
  EXPECT_EQ(sent, (std::vector<std::size_t>{1, 1, 1, 1, 1}));
  EXPECT_EQ(received, (std::vector<std::size_t>{0, 0, 1, 1, 1}));
  const auto& log = listener.blackboard().get<InboxLog>();
  EXPECT_EQ(log.per_cycle, received);  // what the component read is what the host delivered
  ASSERT_EQ(log.headers.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    // Only the talker's messages: a player never receives its own.
    EXPECT_EQ(log.headers[i].sender, 1);
    EXPECT_EQ(log.headers[i].team, 0);
    EXPECT_EQ(log.headers[i].sequence, i + 1);
    EXPECT_EQ(log.headers[i].sent, csf::TimePoint(static_cast<int>(i) * 100ms));
    EXPECT_EQ(log.cycle_received[i], i + 2);
  }
  EXPECT_EQ(bus.statistics({0, 1}, {0, 2}).delivered, 3u);
}

TEST_F(TeamHostTest, RoleOutboxMessagesAreSentAfterTheTeamOutboxOnesAndNotWhenItsProviderFails) {
  host.add_robot_player(0, {0, 1},
                        setup("talker", {component("Announcer"),
                                         component("RoleAnnouncer", {{"fail_from", 3, {}}})}));
  auto& listener = host.add_robot_player(1, {0, 2}, setup("listener", {component("InboxCounter")}));
  std::vector<std::size_t> sent;
  for (int k = 0; k < 6; ++k) sent.push_back(host.step().players[0].sent);
  // Both outboxes each cycle; from cycle 3 the role announcer throws, so only its half-written
  // outbox is held back and the observation outbox still goes out.
  EXPECT_EQ(sent, (std::vector<std::size_t>{2, 2, 2, 1, 1, 1}));
  const auto& log = listener.blackboard().get<InboxLog>();
  // Cycles 0..2 arrive in cycles 2..4 (150 ms latency): two per cycle, the team outbox first.
  EXPECT_EQ(log.per_cycle, (std::vector<std::size_t>{0, 0, 2, 2, 2, 1}));
  for (std::size_t i = 0; i + 1 < log.headers.size(); i += 2) {
    EXPECT_EQ(log.headers[i].sequence + 1, log.headers[i + 1].sequence);
  }
  EXPECT_EQ(bus.statistics({0, 1}, {0, 2}).sent, 9u);
}

TEST_F(TeamHostTest, SkillOutboxMessagesAreSentLikeTheOthersAndArriveWithTheirPath) {
  host.add_robot_player(0, {0, 1}, setup("driver", {component("PathAnnouncer")}));
  auto& listener = host.add_robot_player(1, {0, 2}, setup("listener", {component("InboxCounter")}));
  std::vector<std::size_t> sent;
  for (int k = 0; k < 4; ++k) sent.push_back(host.step().players[0].sent);
  EXPECT_EQ(sent, (std::vector<std::size_t>{1, 1, 1, 1}));
  EXPECT_EQ(listener.blackboard().get<InboxLog>().per_cycle,
            (std::vector<std::size_t>{0, 0, 1, 1}));
  EXPECT_TRUE(listener.blackboard().get<csf::model::TeamInbox>().messages.at(0).path.has_value());
  // The host emptied the outbox after sending it.
  EXPECT_TRUE(host.player({0, 1}).blackboard().get<csf::model::SkillOutbox>().messages.empty());
}

TEST_F(TeamHostTest, TheOffFieldPlayerReceivesTheRobotPlayersMessages) {
  bus.set_link({0, 1}, {0, csf::model::kGlobalIntegrator}, {.latency = 10ms, .jitter = 0ns});
  bus.set_link({0, 2}, {0, csf::model::kGlobalIntegrator}, {.latency = 10ms, .jitter = 0ns});
  host.add_robot_player(0, {0, 1}, setup("one", {component("Announcer")}));
  host.add_robot_player(2, {0, 2}, setup("two", {component("Announcer")}));
  auto& integrator = host.add_offfield_player({0, csf::model::kGlobalIntegrator},
                                              setup("integration", {component("InboxCounter")}));
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(host.step().ok());
  const auto& log = integrator.blackboard().get<InboxLog>();
  EXPECT_EQ(log.per_cycle, (std::vector<std::size_t>{0, 2, 2}));
  ASSERT_EQ(log.headers.size(), 4u);
  EXPECT_EQ(log.headers[0].sender + log.headers[1].sender, 1 + 2);  // one from each
  EXPECT_EQ(log.headers[0].sent, csf::TimePoint(0ms));
  // The off-field player has no robot: the robots it does not drive keep still.
  EXPECT_EQ(world.robot(1).pose.x, 1.0);
}

TEST_F(TeamHostTest, EveryPlayerReadsTheGameStateSetBeforeTheCycleAndUnknownUntilThen) {
  auto& robot = host.add_robot_player(0, {0, 1}, setup("one", {component("GameWatcher")}));
  auto& offfield = host.add_offfield_player({0, csf::model::kGlobalIntegrator},
                                            setup("integration", {component("GameWatcher")}));
  // The host lists the game state as an input: nobody provides it.
  EXPECT_TRUE(robot.blackboard().has(csf::representation_id<csf::model::GameState>()));
  ASSERT_TRUE(host.step().ok());
  const csf::model::GameState whistle{.phase = csf::model::GameState::Phase::playing,
                                      .kick_off = csf::TimePoint(100ms),
                                      .own_kick_off = true};
  host.set_game_state(whistle);
  ASSERT_TRUE(host.step().ok());
  ASSERT_TRUE(host.step().ok());
  host.set_game_state(
      {.phase = csf::model::GameState::Phase::stopped, .kick_off = csf::TimePoint(100ms)});
  ASSERT_TRUE(host.step().ok());
  for (const csf::Player* p : {&robot, &offfield}) {
    const auto& seen = p->blackboard().get<GameLog>().per_cycle;
    ASSERT_EQ(seen.size(), 4u);
    EXPECT_EQ(seen[0], csf::model::GameState{});
    EXPECT_EQ(seen[0].phase, csf::model::GameState::Phase::unknown);
    EXPECT_EQ(seen[1], whistle);
    EXPECT_EQ(seen[2], whistle);
    EXPECT_EQ(seen[3].phase, csf::model::GameState::Phase::stopped);
    EXPECT_FALSE(seen[3].own_kick_off);
  }
  EXPECT_EQ(host.game_state().phase, csf::model::GameState::Phase::stopped);
}

TEST_F(TeamHostTest, AThrowingComponentIsReportedEveryCycleAndTheOtherPlayersRun) {
  host.add_robot_player(0, {0, 1}, setup("broken", {component("Thrower")}));
  host.add_robot_player(1, {0, 2}, driver("fine", 0.4, 0.0));
  for (int k = 0; k < 3; ++k) {
    const HostCycle cycle = host.step();
    EXPECT_FALSE(cycle.ok());
    ASSERT_EQ(cycle.players.size(), 2u);
    EXPECT_EQ(cycle.players[0].player, "broken");
    ASSERT_EQ(cycle.players[0].report.failures.size(), 1u);
    EXPECT_EQ(cycle.players[0].report.failures[0].component, "Thrower");
    EXPECT_EQ(cycle.players[0].report.failures[0].message, "broken on purpose");
    EXPECT_TRUE(cycle.players[1].report.ok());
    ASSERT_EQ(cycle.failures().size(), 1u);
    EXPECT_EQ(cycle.failures()[0], "player 'broken': component 'Thrower': broken on purpose");
  }
  EXPECT_GT(world.robot(1).pose.x, 1.05);  // the other player drove on
  EXPECT_EQ(world.robot(0).pose.x, -2.0);  // no motion provider: the host commands a stop
}

TEST_F(TeamHostTest, AMotionProviderThatFailsLeavesTheRobotStopped) {
  host.add_robot_player(0, {0, 1}, setup("a", {component("FailingDrive")}));
  for (int k = 0; k < 5; ++k) {
    const HostCycle cycle = host.step();
    ASSERT_EQ(cycle.players[0].report.failures.size(), 1u);
    EXPECT_EQ(cycle.players[0].report.failures[0].component, "FailingDrive");
  }
  // Its half-written v = 1 m/s was never applied.
  EXPECT_EQ(world.robot(0).pose.x, -2.0);
  EXPECT_EQ(world.robot(0).velocity.vx, 0.0);
}

TEST_F(TeamHostTest, ACommandTheWorldRefusesIsReportedUnderTheHostAndTheRobotStops) {
  host.add_robot_player(0, {0, 1}, setup("a", {component("NanDrive")}));
  host.add_robot_player(1, {0, 2}, driver("b", 0.4, 0.0));
  for (int k = 0; k < 3; ++k) {
    const HostCycle cycle = host.step();
    ASSERT_EQ(cycle.players[0].report.failures.size(), 1u);
    EXPECT_EQ(cycle.players[0].report.failures[0].component, TeamHost::kHostComponent);
    EXPECT_NE(cycle.players[0].report.failures[0].message.find("motion command"),
              std::string::npos);
    EXPECT_TRUE(cycle.players[1].report.ok());
  }
  EXPECT_EQ(world.robot(0).pose.x, -2.0);
  EXPECT_GT(world.robot(1).pose.x, 1.05);
}

TEST_F(TeamHostTest, RefusesBadRobotsAndAddressesWithClearErrors) {
  auto message_of = [](auto&& fn) -> std::string {
    try {
      fn();
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(message_of([&] {
              host.add_robot_player(3, {0, 4}, setup("x", {}));
            }),
            "player 'x': robot 3 is not in the world (it has 3 robots)");
  EXPECT_EQ(message_of([&] {
              host.add_robot_player(-1, {0, 4}, setup("x", {}));
            }),
            "player 'x': robot -1 is not in the world (it has 3 robots)");
  host.add_robot_player(0, {0, 1}, setup("a", {}));
  EXPECT_EQ(message_of([&] {
              host.add_robot_player(0, {0, 2}, setup("b", {}));
            }),
            "player 'b': robot 0 is already driven by player 'a'");
  EXPECT_EQ(message_of([&] {
              host.add_offfield_player({0, 1}, setup("c", {}));
            }),
            "player 'c': address team 0 player 1 is already taken by player 'a'");
  EXPECT_EQ(message_of([&] {
              (void)host.player({1, 1});
            }),
            "no player at team 1 player 1 in this host");
  EXPECT_EQ(host.player_count(), 1u);
  EXPECT_EQ(&host.player({0, 1}).blackboard(), &host.player({0, 1}).blackboard());
}

TEST_F(TeamHostTest, AnOffFieldPlayerGetsNoRobotLinkSoARobotSensorIsRefusedAtSetUp) {
  // The host writes csf.sim.SimulatedRobot for robot players only: for an off-field player it
  // is not an input, and the schedule names what is missing.
  try {
    host.add_offfield_player({0, 0}, driver("integration", 0.1, 0.0));
    FAIL() << "expected csf::Error";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::schedule_missing_provider);
    EXPECT_NE(std::string(e.what()).find("csf.sim.SimulatedRobot"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("integration"), std::string::npos);
  }
  EXPECT_EQ(host.player_count(), 0u);
  // An input the caller listed already is not listed twice (which the player would accept, but
  // the schedule must stay as written).
  PlayerSetup listed = driver("a", 0.1, 0.0);
  listed.inputs = {"csf.sim.SimulatedRobot"};
  host.add_robot_player(0, {0, 1}, listed);
  EXPECT_TRUE(host.step().ok());
}

TEST_F(TeamHostTest, UnsubscribesItsPlayersWhenDestroyed) {
  {
    TeamHost other(world, suite, bus, registry);
    other.add_offfield_player({1, 0}, setup("gone", {component("InboxCounter")}));
  }
  // A message to team 1 now has no receiver at all.
  csf::TeamEndpoint sender(bus, {1, 3});
  sender.send({}, csf::TimePoint{});
  bus.deliver(csf::TimePoint(1s));
  EXPECT_EQ(bus.statistics({1, 3}, {1, 0}).delivered, 0u);
  EXPECT_EQ(bus.statistics({1, 3}, {1, 0}).sent, 0u);
}

TEST_F(TeamHostTest, RunsTheRealSensorPluginWithAScanEveryCycle) {
  const auto refused = registry.load_all({CSF_SIM_SENSORS_PLUGIN});
  ASSERT_TRUE(refused.empty()) << refused.front().message;
  PlayerSetup s = setup("sensing", {component("SimLaser"), component("SimBallSensor"),
                                    component("SimOdometry"), component("ScanCounter")});
  auto& player = host.add_robot_player(0, {0, 1}, s);
  for (int k = 0; k < 5; ++k) {
    const HostCycle cycle = host.step();
    ASSERT_TRUE(cycle.ok()) << ::testing::PrintToString(cycle.failures());
  }
  const auto& log = player.blackboard().get<ScanLog>();
  EXPECT_EQ(log.sizes, (std::vector<std::size_t>(5, 361)));  // fresh every cycle
  ASSERT_EQ(log.stamps.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(log.stamps[k], csf::TimePoint(k * 100ms));
  // The ball sensor and the odometry ran in every cycle too.
  EXPECT_EQ(player.blackboard().get<Odometry>().stamp, csf::TimePoint(400ms));
  EXPECT_EQ(player.blackboard().get<csf::model::BallPercept>().stamp, csf::TimePoint(400ms));
}

}  // namespace
}  // namespace host_test
