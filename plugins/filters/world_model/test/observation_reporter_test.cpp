// ObservationReporter through the test kit: what goes into the observation messages, and when.
#include <gtest/gtest.h>
#include <csf/error.hpp>
#include <csf/model/world_model.hpp>
#include <csf/perception/ball_observation.hpp>

#include <cmath>

#include "test_support.hpp"

namespace {

using csf::model::ObjectIdentity;
using csf::model::PlayerEstimate;
using csf::model::Source;
using csf::model::TeamOutbox;
using csf::model::WorldModel;
using csf::testing::ComponentHarness;
using namespace csf::world_model::test;

WorldModel world_with_local_and_global_objects() {
  WorldModel w;
  w.localized = true;
  w.self = object_at(-1.0, 0.5, ObjectIdentity::self, 2, {}, 0);
  w.self.state(2) = 0.4;
  w.ball =
      csf::model::BallEstimate{object_at(3, 3, ObjectIdentity::ball, 0, {}, 0), Source::global};
  w.teammates = {
      PlayerEstimate{object_at(1, 1, ObjectIdentity::teammate, 3, {}, 1), Source::local},
      PlayerEstimate{object_at(2, 2, ObjectIdentity::teammate, 4, {}, 2), Source::global}};
  w.opponents = {
      PlayerEstimate{object_at(0, -1, ObjectIdentity::opponent, 0, {}, 3), Source::local},
      PlayerEstimate{object_at(0, -2, ObjectIdentity::unknown, 0, {}, 4), Source::local},
      PlayerEstimate{object_at(4, 0, ObjectIdentity::opponent, 0, {}, 5), Source::global}};
  return w;
}

TEST(ObservationReporter, SendsOwnPoseTheBallSightingAndOnlyLocallyObservedPlayers) {
  ComponentHarness h(plugin().registry(), "ObservationReporter");
  const auto world = world_with_local_and_global_objects();
  h.put(world);
  h.put(ball_percept(2.0, -0.2));
  h.tick();
  ASSERT_TRUE(h.provided<TeamOutbox>());
  const auto& out = h.get<TeamOutbox>().messages;
  ASSERT_EQ(out.size(), 1u);
  ASSERT_TRUE(out[0].observations.has_value());
  EXPECT_FALSE(out[0].global.has_value());
  const auto& o = *out[0].observations;
  EXPECT_EQ(o.self.identity, ObjectIdentity::self);
  EXPECT_EQ(o.self.player, 2);
  EXPECT_DOUBLE_EQ(o.self.state(0), -1.0);
  // The ball: this cycle's sighting with eqs. 7–8 from the own pose, not the global ball.
  ASSERT_TRUE(o.ball.has_value());
  const auto expected =
      csf::perception::BallObservation::from_percept(world.self.pose(), 2.0, -0.2);
  EXPECT_NEAR(o.ball->state(0), -1.0 + 2.0 * std::cos(0.2), 1e-12);
  EXPECT_NEAR(o.ball->state(1), 0.5 + 2.0 * std::sin(0.2), 1e-12);
  EXPECT_TRUE(o.ball->covariance.isApprox(expected.covariance, 1e-12));
  // Players: the three local ones, none of the two from the global model.
  ASSERT_EQ(o.players.size(), 3u);
  EXPECT_EQ(o.players[0].id, 1u);
  EXPECT_EQ(o.players[1].id, 3u);
  EXPECT_EQ(o.players[2].id, 4u);
}

TEST(ObservationReporter, WithoutABallSightingSendsNoBall) {
  ComponentHarness h(plugin().registry(), "ObservationReporter");
  h.put(world_with_local_and_global_objects());
  csf::model::BallPercept unseen;
  h.put(unseen);
  h.tick();
  ASSERT_EQ(h.get<TeamOutbox>().messages.size(), 1u);
  EXPECT_FALSE(h.get<TeamOutbox>().messages[0].observations->ball.has_value());
  // A percept from an earlier cycle (not updated) is not sent again either.
  h.put(ball_percept(1.0, 0.0));
  h.tick();
  h.put(world_with_local_and_global_objects());
  h.tick();
  EXPECT_FALSE(h.get<TeamOutbox>().messages[0].observations->ball.has_value());
}

TEST(ObservationReporter, SendsAtItsPeriod) {
  for (const auto& [period, expected] :
       std::vector<std::pair<double, std::vector<int>>>{{0.1, {1, 1, 1, 1, 1, 1, 1}},
                                                        {0.3, {1, 0, 0, 1, 0, 0, 1}},
                                                        {0.25, {1, 0, 0, 1, 0, 1, 0}}}) {
    ComponentHarness h(plugin().registry(), "ObservationReporter", {{"period", period}});
    h.put(world_with_local_and_global_objects());
    std::vector<int> sent;
    for (int i = 0; i < 7; ++i) {
      h.tick();
      EXPECT_TRUE(h.provided<TeamOutbox>());  // written every cycle, empty between sends
      sent.push_back(static_cast<int>(h.get<TeamOutbox>().messages.size()));
    }
    EXPECT_EQ(sent, expected) << "period " << period;
  }
}

TEST(ObservationReporter, SendsNothingWhileNotLocalized) {
  ComponentHarness h(plugin().registry(), "ObservationReporter");
  auto world = world_with_local_and_global_objects();
  world.localized = false;
  h.put(world);
  h.put(ball_percept(2.0, 0.0));
  h.tick();
  EXPECT_TRUE(h.get<TeamOutbox>().messages.empty());
  world.localized = true;  // localized again: sends at once
  h.put(world);
  h.tick();
  EXPECT_EQ(h.get<TeamOutbox>().messages.size(), 1u);
}

TEST(ObservationReporter, BadParametersAreRefusedNamingTheKey) {
  for (const char* name : {"period", "observation_sigma_bearing", "observation_min_range"}) {
    try {
      ComponentHarness h(plugin().registry(), "ObservationReporter", {{name, -1.0}});
      ADD_FAILURE() << name;
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::parameter_range);
      EXPECT_NE(std::string(e.what()).find(std::string("'") + name + "'"), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
