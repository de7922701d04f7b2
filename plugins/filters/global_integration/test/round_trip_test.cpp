// Robot → global integration → robots, with the real components of both plugins: three robots
// each run LocalWorldModel and ObservationReporter (csf_world_model), their messages go to
// GlobalIntegration, its global model goes back to the robots' inboxes the next cycle. The host
// (csf::sim::TeamHost in a match) is played by the test: it stamps headers and moves messages.
#include <gtest/gtest.h>
#include <csf/model/localization.hpp>
#include <csf/model/sensors.hpp>
#include <csf/model/world_model.hpp>

#include <cmath>
#include <memory>

#include "test_support.hpp"

namespace {

using csf::global_integration::GlobalIntegrationStatus;
using csf::model::ObjectIdentity;
using csf::model::Pose2D;
using csf::model::Source;
using csf::model::TeamInbox;
using csf::model::TeamMessage;
using csf::model::TeamOutbox;
using csf::model::WorldModel;
using csf::testing::ComponentHarness;
using csf::testing::PluginUnderTest;
using namespace csf::global_integration::test;

const PluginUnderTest& world_model_plugin() {
  static const PluginUnderTest loaded(CSF_WORLD_MODEL_PLUGIN);
  return loaded;
}

struct Robot {
  int number;
  Pose2D pose;
  bool sees_ball;
  std::vector<Eigen::Vector2d> sees;  // global positions of the players it sees
  ComponentHarness world;
  ComponentHarness reporter;
  std::uint64_t sequence = 0;

  Robot(int n, Pose2D p, bool ball, std::vector<Eigen::Vector2d> players)
      : number(n),
        pose(p),
        sees_ball(ball),
        sees(std::move(players)),
        world(world_model_plugin().registry(), "LocalWorldModel", {{"player", std::int64_t{n}}}),
        reporter(world_model_plugin().registry(), "ObservationReporter") {}

  // One cycle: percepts and the last global model in, observation messages out (stamped as the
  // host would).
  std::vector<TeamMessage> cycle(const Eigen::Vector2d& ball, const TeamInbox& inbox) {
    csf::model::SelfLocalization self;
    self.pose = pose;
    self.covariance = Eigen::Vector3d(4e-4, 4e-4, 3e-4).asDiagonal();
    self.localized = true;
    csf::model::BallPercept percept;
    if (sees_ball) {
      const Eigen::Vector2d local = pose.to_local(ball);
      percept.seen = true;
      percept.range = local.norm();
      percept.heading = std::atan2(local.y(), local.x());
    }
    csf::model::PlayerPercepts players;
    for (const auto& g : sees) players.players.push_back({pose.to_local(g), 0.4});
    world.put(self);
    world.put(percept);
    world.put(players);
    world.put(inbox);
    world.tick();
    reporter.put(world.get<WorldModel>());
    reporter.put(percept);
    const auto now = reporter.clock().now();
    reporter.tick();
    auto out = reporter.get<TeamOutbox>().messages;
    for (auto& m : out) {
      m.header.sender = static_cast<csf::model::PlayerId>(number);
      m.header.sequence = ++sequence;
      m.header.sent = now;
    }
    return out;
  }
};

TEST(RoundTrip, ReporterMessagesAreWhatGlobalIntegrationConsumesAndTheGlobalModelComesBack) {
  const Eigen::Vector2d ball(1.0, 0.5), opponent(2.5, -1.0);
  const Pose2D p1{-1.0, 0.0, 0.0}, p2{0.5, -2.0, 1.2}, p3{-3.0, 2.0, -0.5};
  std::vector<std::unique_ptr<Robot>> robots;
  robots.push_back(
      std::make_unique<Robot>(1, p1, true, std::vector<Eigen::Vector2d>{p2.position(), opponent}));
  robots.push_back(std::make_unique<Robot>(2, p2, true, std::vector<Eigen::Vector2d>{opponent}));
  robots.push_back(std::make_unique<Robot>(3, p3, false, std::vector<Eigen::Vector2d>{}));
  ComponentHarness integration(plugin().registry(), "GlobalIntegration");

  TeamInbox to_robots;
  for (int cycle = 0; cycle < 10; ++cycle) {
    TeamInbox to_integration;
    for (auto& r : robots) {
      for (auto& m : r->cycle(ball, to_robots)) {
        if (r->number == 3) {  // robot 3 observes nothing itself: it must not echo the global model
          EXPECT_FALSE(m.observations->ball.has_value()) << "cycle " << cycle;
          EXPECT_TRUE(m.observations->players.empty()) << "cycle " << cycle;
        }
        to_integration.messages.push_back(std::move(m));
      }
    }
    const auto now = integration.clock().now();
    integration.put(to_integration);
    integration.tick();
    to_robots.messages = integration.get<TeamOutbox>().messages;
    for (auto& m : to_robots.messages) {
      m.header.sender = csf::model::kGlobalIntegrator;
      m.header.sent = now;
    }
  }

  const auto& status = integration.get<GlobalIntegrationStatus>();
  EXPECT_EQ(status.messages, 30);
  EXPECT_EQ(status.garbled, 0);
  EXPECT_EQ(status.ball.sightings, 20);
  EXPECT_EQ(status.ball.rejected, 0);
  const auto global = sent_model(integration);
  ASSERT_TRUE(global && global->ball);
  EXPECT_LT((global->ball->position() - ball).norm(), 0.05);
  ASSERT_EQ(global->players.size(), 4u);  // three teammates and the opponent

  // Robot 3 sees nothing: ball and players come from the global model, itself excluded.
  const auto& w3 = robots[2]->world.get<WorldModel>();
  ASSERT_TRUE(w3.ball.has_value());
  EXPECT_EQ(w3.ball->source, Source::global);
  EXPECT_LT((w3.ball->track.position() - ball).norm(), 0.05);
  ASSERT_EQ(w3.teammates.size(), 2u);
  for (const auto& t : w3.teammates) {
    EXPECT_EQ(t.source, Source::global);
    EXPECT_TRUE(t.track.player == 1 || t.track.player == 2);
  }
  ASSERT_EQ(w3.opponents.size(), 1u);
  EXPECT_LT((w3.opponents[0].track.position() - opponent).norm(), 0.05);

  // Robot 1 sees robot 2 and the opponent: its own observations, identified by the global model;
  // robot 3 (hidden from it) is filled in from the global model.
  const auto& w1 = robots[0]->world.get<WorldModel>();
  EXPECT_EQ(w1.ball->source, Source::local);
  ASSERT_EQ(w1.teammates.size(), 2u);
  EXPECT_EQ(w1.teammates[0].source, Source::local);
  EXPECT_EQ(w1.teammates[0].track.player, 2);
  EXPECT_EQ(w1.teammates[1].source, Source::global);
  EXPECT_EQ(w1.teammates[1].track.player, 3);
  ASSERT_EQ(w1.opponents.size(), 1u);
  EXPECT_EQ(w1.opponents[0].source, Source::local);
  EXPECT_EQ(w1.opponents[0].track.identity, ObjectIdentity::opponent);
}

}  // namespace
