// GlobalIntegration through the test kit: scripted observation messages in its inbox, a
// simulated clock, assertions on the global model it sends and on its counters.
#include <gtest/gtest.h>
#include <csf/error.hpp>
#include <csf/perception/ball_fusion.hpp>

#include <cmath>
#include <cstdio>

#include "test_support.hpp"

namespace {

using csf::global_integration::GlobalIntegrationStatus;
using csf::model::GlobalModel;
using csf::model::ObjectIdentity;
using csf::model::Pose2D;
using csf::model::TeamInbox;
using csf::model::TeamOutbox;
using csf::testing::ComponentHarness;
using namespace csf::global_integration::test;

ComponentHarness make(const csf::testing::ParameterList& parameters = {}) {
  return ComponentHarness(plugin().registry(), "GlobalIntegration", parameters);
}

TEST(GlobalIntegrationPlugin, DescriptorAndEveryParameterWithAUnitOrDimensionless) {
  EXPECT_EQ(plugin().plugin().name, "csf_global_integration");
  const auto& spec = plugin().spec("GlobalIntegration");
  EXPECT_EQ(spec.kind(), csf::ComponentKind::filter);
  for (const char* name : {"send_period", "grid_cell_size", "grid_sigma_v", "kalman_deceleration",
                           "ball_gate_distance", "ball_track_timeout", "player_gate_distance",
                           "player_track_timeout", "observation_sigma_range", "motion_sigma_speed",
                           "seen_sigma_xy", "grid_outlier_probability"})
    EXPECT_NE(spec.find_parameter(name), nullptr) << name;
  EXPECT_EQ(spec.find_parameter("kalman_deceleration")->unit, "m/s^2");
  EXPECT_DOUBLE_EQ(std::get<double>(spec.find_parameter("ball_track_timeout")->default_value), 5.0);
}

// Fig. 7: players 1 and 3 see the ball in front of the opponent goal, player 2 a false ball on
// the centre line. Each reports once per 100 ms cycle, in the order 1, 2, 3 within the cycle.
TEST(GlobalIntegration, PaperFigure7FalseBallOfPlayer2IsRejectedAndTheSentBallIsTrue) {
  auto h = make();
  const Eigen::Vector2d ball(3.5, 0.5), false_ball(0.0, 0.3);
  const Pose2D poses[3] = {{1.5, -1.0, 0.6}, {-1.5, 0.3, 0.0}, {2.5, 1.5, -0.8}};
  std::mt19937 noise(2002);
  double worst = 0.0;
  for (int cycle = 0; cycle < 20; ++cycle) {
    TeamInbox inbox;
    const csf::TimePoint t0 = h.clock().now();
    for (int player = 1; player <= 3; ++player) {
      const Pose2D& pose = poses[player - 1];
      const auto sighting = ball_sighting(pose, player == 2 ? false_ball : ball, &noise);
      // Sent during the previous cycle, received now.
      const auto sent = t0 - std::chrono::milliseconds(100 - 30 * player);
      inbox.messages.push_back(observation_message(player, static_cast<std::uint64_t>(cycle + 1),
                                                   cycle == 0 ? t0 : sent,
                                                   observations(pose, sighting)));
    }
    h.put(inbox);
    h.tick();
    const auto& status = h.get<GlobalIntegrationStatus>();
    if (cycle == 0) {
      // "When integrating the first three measurements, all of them are fused by the Kalman
      // filter since none of them has been detected to be an outlier yet."
      EXPECT_EQ(status.ball.accepted, 3);
      continue;
    }
    const auto model = sent_model(h);
    ASSERT_TRUE(model && model->ball) << "cycle " << cycle;
    worst = std::max(worst, (model->ball->position() - ball).norm());
  }
  const auto& status = h.get<GlobalIntegrationStatus>();
  EXPECT_LT(worst, 0.15);
  ASSERT_NE(robot_status(status, 2), nullptr);
  EXPECT_EQ(robot_status(status, 2)->ball.accepted, 1);
  EXPECT_EQ(robot_status(status, 2)->ball.rejected, 19);
  EXPECT_EQ(robot_status(status, 1)->ball.rejected, 0);
  EXPECT_EQ(robot_status(status, 3)->ball.rejected, 0);
  EXPECT_NEAR(status.rejected_share(), 19.0 / 60.0, 1e-12);
  std::printf("[ measured ] Fig. 7 through GlobalIntegration: worst sent-ball error %.3f m\n",
              worst);
}

TEST(GlobalIntegration, OwnPosesMakeTeammatesWithTheirNumberAndAnUnknownRobotIsAnOpponent) {
  auto h = make();
  const Pose2D p1{-2.0, 0.0, 0.0}, p4{0.0, -1.5, 1.57};
  const Eigen::Vector2d stranger(2.0, 1.0);
  for (int cycle = 0; cycle < 5; ++cycle) {
    const auto t = h.clock().now();
    const auto seq = static_cast<std::uint64_t>(cycle + 1);
    TeamInbox inbox;
    // Player 1 sees player 4 and the stranger; player 4 sees the stranger.
    inbox.messages.push_back(observation_message(
        1, seq, t,
        observations(p1, std::nullopt, {seen_player(0.02, -1.48), seen_player(2.03, 0.98)})));
    inbox.messages.push_back(
        observation_message(4, seq, t, observations(p4, std::nullopt, {seen_player(1.98, 1.02)})));
    h.put(inbox);
    h.tick();
  }
  const auto model = sent_model(h);
  ASSERT_TRUE(model.has_value());
  ASSERT_EQ(model->players.size(), 3u);
  int teammates = 0, opponents = 0;
  for (const auto& p : model->players) {
    if (p.identity == ObjectIdentity::teammate) {
      ++teammates;
      const Pose2D& expected = p.player == 1 ? p1 : p4;
      EXPECT_TRUE(p.player == 1 || p.player == 4) << int{p.player};
      EXPECT_LT((p.position() - expected.position()).norm(), 0.05);
    } else {
      ++opponents;
      EXPECT_EQ(p.identity, ObjectIdentity::opponent);
      EXPECT_EQ(p.player, 0);
      EXPECT_LT((p.position() - stranger).norm(), 0.05);
    }
  }
  EXPECT_EQ(teammates, 2);
  EXPECT_EQ(opponents, 1);
}

TEST(GlobalIntegration, TracksAndTheBallAreLeftOutAfterTheirTimeouts) {
  auto h = make({{"player_track_timeout", 1.0}, {"ball_track_timeout", 1.0}});
  const Pose2D p1{-2.0, 0.0, 0.0};
  std::vector<std::size_t> players;
  std::vector<bool> ball;
  for (int cycle = 0; cycle < 15; ++cycle) {  // t = 0 .. 1.4 s
    const auto t = h.clock().now();
    auto o = cycle == 0 ? observations(p1, ball_sighting(p1, {0.0, 0.5}), {seen_player(1, 1)})
                        : observations(p1);  // later: only the own pose
    h.put(TeamInbox{{observation_message(1, static_cast<std::uint64_t>(cycle + 1), t, o)}});
    h.tick();
    players.push_back(sent_model(h)->players.size());
    ball.push_back(sent_model(h)->ball.has_value());
  }
  // Seen at t = 0; kept while now − last observation ≤ 1 s (cycles 0..10), then gone.
  for (int cycle = 0; cycle < 15; ++cycle) {
    EXPECT_EQ(players[static_cast<std::size_t>(cycle)], cycle <= 10 ? 2u : 1u) << cycle;
    EXPECT_EQ(ball[static_cast<std::size_t>(cycle)], cycle <= 10) << cycle;
  }
}

TEST(GlobalIntegration, TheModelSaysWhenTheBallWasLastSighted) {
  // The ball is predicted to each send, so its stamp is always the send time; ball_observed is
  // the last fused sighting's, for the players to tell a held ball from a seen one.
  auto h = make({{"ball_track_timeout", 1.0}});
  const Pose2D p1{-2.0, 0.0, 0.0};
  csf::TimePoint last_sighting{};
  for (int cycle = 0; cycle < 8; ++cycle) {
    const auto t = h.clock().now();
    const bool sees = cycle < 3;
    if (sees) last_sighting = t;
    auto o = sees ? observations(p1, ball_sighting(p1, {0.0, 0.5})) : observations(p1);
    h.put(TeamInbox{{observation_message(1, static_cast<std::uint64_t>(cycle + 1), t, o)}});
    h.tick();
    const auto model = sent_model(h);
    ASSERT_TRUE(model && model->ball && model->ball_observed) << cycle;
    EXPECT_EQ(model->ball->stamp, t) << cycle;
    EXPECT_EQ(*model->ball_observed, last_sighting) << cycle;
  }
}

TEST(GlobalIntegration, ALostBallIsPredictedNoFurtherThanTheFieldsEdge) {
  // The ball rolls towards the +x wall at 1.5 m/s, seen for 1 s, then never again: the
  // prediction (kept for the 5 s track timeout) would carry it 6 m on, through the wall.
  auto h = make();
  const Pose2D p1{0.0, 0.0, 0.0};
  double x_max = -1e9, last_speed = 1e9;
  for (int cycle = 0; cycle < 45; ++cycle) {  // t = 0 .. 4.4 s
    const auto t = h.clock().now();
    const Eigen::Vector2d ball{1.0 + 0.15 * cycle, 0.8};
    auto o = cycle <= 10 ? observations(p1, ball_sighting(p1, ball)) : observations(p1);
    h.put(TeamInbox{{observation_message(1, static_cast<std::uint64_t>(cycle + 1), t, o)}});
    h.tick();
    const auto model = sent_model(h);
    ASSERT_TRUE(model && model->ball) << cycle;
    const auto& b = model->ball;
    if (cycle == 10) {
      EXPECT_GT(b->state(3), 1.0);  // the filter did pick up the motion
    }
    x_max = std::max(x_max, b->state(0));
    last_speed = b->state(3);
    EXPECT_NEAR(b->state(1), 0.8, 0.2) << cycle;
  }
  EXPECT_LE(x_max, 4.5 + 1e-9);       // half the default field length
  EXPECT_GT(x_max, 4.4);              // it did run on up to the edge
  EXPECT_DOUBLE_EQ(last_speed, 0.0);  // and rests there
}

TEST(GlobalIntegration, SendsOnlyEverySendPeriod) {
  for (const auto& [period, expected] : std::vector<std::pair<double, std::vector<int>>>{
           {0.1, {1, 1, 1, 1, 1, 1, 1}}, {0.3, {1, 0, 0, 1, 0, 0, 1}}}) {
    auto h = make({{"send_period", period}});
    std::vector<int> sent;
    for (int cycle = 0; cycle < 7; ++cycle) {
      h.put(TeamInbox{{observation_message(1, static_cast<std::uint64_t>(cycle + 1),
                                           h.clock().now(), observations({0, 0, 0}))}});
      h.tick();
      const auto& out = h.get<TeamOutbox>().messages;
      sent.push_back(static_cast<int>(out.size()));
      for (const auto& m : out) {
        EXPECT_TRUE(m.global.has_value());
        EXPECT_FALSE(m.observations.has_value());
      }
    }
    EXPECT_EQ(sent, expected) << "send_period " << period;
    EXPECT_EQ(h.get<GlobalIntegrationStatus>().messages, 7);  // integrated every cycle anyway
  }
}

// With covariance = configured the ball is integrated exactly as `csf fuse` does it:
// BallObservation::from_global from the reported pose into a GlobalBallFilter.
TEST(GlobalIntegration, ConfiguredCovariancesIntegrateTheBallLikeCsfFuse) {
  auto h = make({{"covariance", "configured"}});
  csf::perception::GlobalBallFilter reference;
  const Pose2D poses[2] = {{-1.0, 0.0, 0.2}, {2.0, 2.0, -2.0}};
  std::mt19937 noise(5);
  for (int cycle = 0; cycle < 10; ++cycle) {
    const auto t = h.clock().now();
    TeamInbox inbox;
    for (int k = 0; k < 2; ++k) {
      const auto b = ball_sighting(poses[k], {1.0 + 0.05 * cycle, 0.5}, &noise);
      inbox.messages.push_back(observation_message(k + 1, static_cast<std::uint64_t>(cycle + 1), t,
                                                   observations(poses[k], b)));
      reference.integrate(csf::perception::BallObservation::from_global(poses[k], b.position()), t,
                          k + 1);
    }
    h.put(inbox);
    h.tick();
    const auto model = sent_model(h);
    ASSERT_TRUE(model && model->ball);
    ASSERT_TRUE(reference.estimate().has_value());
    EXPECT_LT((model->ball->state - reference.estimate()->state).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(GlobalIntegration, BadParametersAreRefusedNamingTheKey) {
  auto refused = [](const csf::testing::ParameterList& p, const std::string& key) {
    try {
      make(p);
      ADD_FAILURE() << key;
    } catch (const csf::Error& e) {
      EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
    }
  };
  refused({{"ball_gate_distance", -1.0}}, "ball_gate_distance");
  refused({{"send_period", 0.0}}, "send_period");
  refused({{"covariance", "guessed"}}, "covariance");
  refused({{"grid_outlier_probability", 1.0}}, "grid_outlier_probability");
  // In range each, but together more than 10^7 cells: only validate() knows, and its message
  // is reported with the parameter's name.
  refused({{"grid_cell_size", 0.005}, {"field_length", 50.0}, {"field_width", 50.0}},
          "grid_cell_size");
}

}  // namespace
