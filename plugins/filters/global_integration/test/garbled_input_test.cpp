// GlobalIntegration on bad input: every kind of garbled or out-of-order message is skipped and
// counted, the good messages of the same inbox are still integrated, nothing throws.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_support.hpp"

namespace {

using csf::global_integration::GlobalIntegrationStatus;
using csf::model::Pose2D;
using csf::model::TeamInbox;
using csf::model::TeamMessage;
using csf::testing::ComponentHarness;
using namespace csf::global_integration::test;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(GlobalIntegrationGarbledInput, EachBadMessageIsSkippedAndCountedTheGoodOneIntegrated) {
  ComponentHarness h(plugin().registry(), "GlobalIntegration", {{"max_player", std::int64_t{5}}});
  h.advance(std::chrono::seconds(1));
  const auto now = h.clock().now();
  const Pose2D pose{0.0, 0.0, 0.0};
  const auto good = observations(pose, ball_sighting(pose, {1.0, 0.0}), {seen_player(2, 0)});

  TeamInbox inbox;
  // Not for the integrator: a role announcement, and a message with nothing in it.
  TeamMessage role;
  role.header.sender = 2;
  role.role = csf::model::RoleAnnouncement{};
  inbox.messages.push_back(role);
  inbox.messages.push_back(TeamMessage{});
  // Garbled:
  auto nan_self = good;
  nan_self.self.state(0) = kNaN;
  inbox.messages.push_back(observation_message(2, 1, now, nan_self));
  auto nan_ball = good;
  nan_ball.ball->state(1) = kNaN;
  inbox.messages.push_back(observation_message(3, 1, now, nan_ball));
  auto inf_player = good;
  inf_player.players[0].covariance(0, 0) = INFINITY;
  inbox.messages.push_back(observation_message(4, 1, now, inf_player));
  auto not_pd = good;
  not_pd.ball->covariance(0, 0) = -1.0;
  inbox.messages.push_back(observation_message(5, 1, now, not_pd));
  inbox.messages.push_back(observation_message(0, 1, now, good));   // the integrator's own id
  inbox.messages.push_back(observation_message(77, 1, now, good));  // not a player of ours
  inbox.messages.push_back(
      observation_message(1, 1, now + std::chrono::seconds(5), good));  // from the future
  // The good one.
  inbox.messages.push_back(observation_message(1, 1, now - std::chrono::milliseconds(50), good));
  h.put(inbox);
  ASSERT_NO_THROW(h.tick());

  const auto& s = h.get<GlobalIntegrationStatus>();
  EXPECT_EQ(s.without_observations, 2);
  EXPECT_EQ(s.garbled, 7);
  EXPECT_EQ(s.messages, 1);
  EXPECT_EQ(s.ball.sightings, 1);
  ASSERT_EQ(s.robots.size(), 1u);
  EXPECT_EQ(s.robots[0].robot, 1);
  EXPECT_FALSE(s.last_problem.empty());
  const auto model = sent_model(h);
  ASSERT_TRUE(model && model->ball);
  EXPECT_LT((model->ball->position() - Eigen::Vector2d(1.0, 0.0)).norm(), 0.1);
  EXPECT_EQ(model->players.size(), 2u);  // player 1 and the one it sees
}

TEST(GlobalIntegrationGarbledInput, RepeatedAndLateMessagesAreOutOfOrder) {
  ComponentHarness h(plugin().registry(), "GlobalIntegration");
  const Pose2D pose{0.0, 0.0, 0.0};
  h.advance(std::chrono::seconds(1));
  const auto t = h.clock().now();
  h.put(TeamInbox{{observation_message(1, 7, t, observations(pose))}});
  h.tick();
  // Next cycle: the same message again (sequence 7), one sent before the last integrated, and
  // a good one.
  h.put(TeamInbox{
      {observation_message(1, 7, t, observations(pose)),
       observation_message(2, 1, t - std::chrono::milliseconds(10), observations(pose)),
       observation_message(1, 8, t + std::chrono::milliseconds(50), observations(pose))}});
  h.tick();
  const auto& s = h.get<GlobalIntegrationStatus>();
  EXPECT_EQ(s.out_of_order, 2);
  EXPECT_EQ(s.messages, 2);
  // An inbox the host did not write this cycle is not integrated again.
  h.tick();
  EXPECT_EQ(h.get<GlobalIntegrationStatus>().messages, 2);
  EXPECT_EQ(h.get<GlobalIntegrationStatus>().out_of_order, 2);
}

TEST(GlobalIntegrationGarbledInput, ATeamFilterSkipsTheOtherTeam) {
  ComponentHarness h(plugin().registry(), "GlobalIntegration", {{"team", std::int64_t{1}}});
  auto other = observation_message(1, 1, h.clock().now(), observations({0, 0, 0}));
  other.header.team = 2;
  auto ours = observation_message(2, 1, h.clock().now(), observations({1, 0, 0}));
  ours.header.team = 1;
  h.put(TeamInbox{{other, ours}});
  h.tick();
  EXPECT_EQ(h.get<GlobalIntegrationStatus>().garbled, 1);
  EXPECT_EQ(h.get<GlobalIntegrationStatus>().messages, 1);
}

}  // namespace
