// LocalWorldModel through the test kit: scripted self-localization, percepts and global models,
// a simulated clock (100 ms cycles), assertions on the world model it provides.
#include <gtest/gtest.h>
#include <csf/error.hpp>
#include <csf/model/world_model.hpp>

#include <cmath>
#include <string>

#include "test_support.hpp"

namespace {

using csf::model::BallPercept;
using csf::model::GlobalModel;
using csf::model::ObjectIdentity;
using csf::model::PlayerPercepts;
using csf::model::Pose2D;
using csf::model::SelfLocalization;
using csf::model::Source;
using csf::model::TeamInbox;
using csf::model::WorldModel;
using csf::testing::ComponentHarness;
using namespace csf::world_model::test;

ComponentHarness make(const csf::testing::ParameterList& parameters = {}) {
  return local_world_model(parameters);
}

TEST(LocalWorldModel, BallPerceptGoesToTheGlobalFrameWithTheCovarianceOfEq8) {
  auto h = make();
  const Pose2D pose{1.0, 2.0, 0.5};
  const double range = 2.0, heading = 0.3;
  h.put(localized_at(pose));
  h.put(ball_percept(range, heading));
  h.tick();
  ASSERT_TRUE(h.provided<WorldModel>());
  const auto& world = h.get<WorldModel>();
  EXPECT_TRUE(world.localized);
  ASSERT_TRUE(world.ball.has_value());
  EXPECT_EQ(world.ball->source, Source::local);
  const double a = pose.theta + heading;
  EXPECT_NEAR(world.ball->track.state(0), 1.0 + range * std::cos(a), 1e-9);
  EXPECT_NEAR(world.ball->track.state(1), 2.0 + range * std::sin(a), 1e-9);
  // Eq. 7: var(r) = r·σ_rb² = 2 · 0.1², var(φ) = σ_φb²; eq. 8 turns them into an ellipse whose
  // long axis lies along the line of sight (direction a) with variance r σ_rb², the short one
  // across it with variance (r σ_φb)².
  const double along = range * 0.1 * 0.1, across = std::pow(range * 0.0175, 2);
  const Eigen::Vector2d u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
  const Eigen::Matrix2d expected = along * u * u.transpose() + across * v * v.transpose();
  const Eigen::Matrix2d got = world.ball->track.covariance.topLeftCorner<2, 2>();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(got(i, j), expected(i, j), 1e-12) << i << j;
  EXPECT_NEAR(u.dot(got * u), along, 1e-12);
  EXPECT_NEAR(v.dot(got * v), across, 1e-12);

  // The same sighting again is fused by the Kalman filter: the variance along the line of sight
  // roughly halves (plus the process noise of 0.1 s).
  h.put(ball_percept(range, heading));
  h.tick();
  const Eigen::Matrix2d fused = h.get<WorldModel>().ball->track.covariance.topLeftCorner<2, 2>();
  EXPECT_LT(u.dot(fused * u), 0.6 * along);
  EXPECT_GT(u.dot(fused * u), 0.4 * along);
}

TEST(LocalWorldModel, OwnPoseFromSelfLocalizationAndSpeedsFromOdometry) {
  auto h = make({{"player", std::int64_t{4}}});
  csf::model::Odometry odometry;
  odometry.velocity = {0.7, 0.0, -0.4};
  h.put(localized_at({-1.0, 0.5, 2.0}));
  h.put(odometry);
  h.tick();
  const auto& self = h.get<WorldModel>().self;
  EXPECT_EQ(self.identity, ObjectIdentity::self);
  EXPECT_EQ(self.player, 4);
  EXPECT_DOUBLE_EQ(self.state(0), -1.0);
  EXPECT_DOUBLE_EQ(self.state(2), 2.0);
  EXPECT_DOUBLE_EQ(self.state(3), 0.7);
  EXPECT_DOUBLE_EQ(self.state(4), -0.4);
  EXPECT_NEAR(self.covariance(0, 0), 0.02 * 0.02, 1e-15);
  EXPECT_NEAR(self.covariance(3, 3), 0.05 * 0.05, 1e-15);
}

TEST(LocalWorldModel, GlobalBallFillsInOnlyWhileTheRobotDoesNotSeeTheBall) {
  auto h = make();
  const Pose2D pose{0.0, 0.0, 0.0};
  h.put(localized_at(pose));
  GlobalModel global;
  global.ball = object_at(3.0, -1.0, ObjectIdentity::ball, 0, h.clock().now(), 7);
  h.put(global_message(global, h.clock().now()));
  h.tick();
  ASSERT_TRUE(h.get<WorldModel>().ball.has_value());
  EXPECT_EQ(h.get<WorldModel>().ball->source, Source::global);
  EXPECT_NEAR(h.get<WorldModel>().ball->track.state(0), 3.0, 1e-9);  // at rest: not moved
  EXPECT_NEAR(h.get<WorldModel>().ball->track.state(1), -1.0, 1e-9);

  // Now the robot sees a ball itself (at (1, 1)): the own sighting wins, the global one is not
  // merged in, although it is fresh.
  for (int i = 0; i < 3; ++i) {
    h.put(global_message(global, h.clock().now()));
    h.put(ball_percept(std::sqrt(2.0), std::atan2(1.0, 1.0)));
    h.tick();
    const auto& ball = h.get<WorldModel>().ball;
    ASSERT_TRUE(ball.has_value());
    EXPECT_EQ(ball->source, Source::local);
    EXPECT_NEAR(ball->track.state(0), 1.0, 0.02);
    EXPECT_NEAR(ball->track.state(1), 1.0, 0.02);
  }
  // The robot loses the ball: its own track lasts stale_after (0.5 s), then the global ball
  // comes back.
  for (int i = 0; i < 5; ++i) {
    h.put(global_message(global, h.clock().now()));
    h.tick();
    EXPECT_EQ(h.get<WorldModel>().ball->source, Source::local) << "cycle " << i;
  }
  h.put(global_message(global, h.clock().now()));
  h.tick();
  EXPECT_EQ(h.get<WorldModel>().ball->source, Source::global);
}

TEST(LocalWorldModel, IdentityOfObservedPlayersComesFromTheGlobalModel) {
  auto h = make({{"player", std::int64_t{1}}});
  const Pose2D pose{-2.0, 0.0, 0.3};
  h.put(localized_at(pose));
  const auto now = h.clock().now();
  GlobalModel global;
  global.players = {
      object_at(-2.02, 0.01, ObjectIdentity::teammate, 1, now, 10),  // this robot: ignored
      object_at(0.1, 1.05, ObjectIdentity::teammate, 3, now, 11),    // the one it sees
      object_at(1.0, -1.5, ObjectIdentity::opponent, 0, now, 12),    // the one it sees
      object_at(3.0, 2.0, ObjectIdentity::opponent, 0, now, 13),     // hidden from it
  };
  h.put(global_message(global, now));
  h.put(percepts_of(pose, {{0.0, 1.0}, {1.05, -1.45}}));
  h.tick();
  const auto& world = h.get<WorldModel>();
  ASSERT_EQ(world.teammates.size(), 1u);
  EXPECT_EQ(world.teammates[0].source, Source::local);
  EXPECT_EQ(world.teammates[0].track.identity, ObjectIdentity::teammate);
  EXPECT_EQ(world.teammates[0].track.player, 3);
  EXPECT_NEAR(world.teammates[0].track.state(0), 0.0, 1e-9);  // the own sighting's position
  EXPECT_NEAR(world.teammates[0].track.state(1), 1.0, 1e-9);
  ASSERT_EQ(world.opponents.size(), 2u);
  EXPECT_EQ(world.opponents[0].source, Source::local);
  EXPECT_EQ(world.opponents[0].track.identity, ObjectIdentity::opponent);
  EXPECT_NEAR(world.opponents[0].track.state(0), 1.05, 1e-9);
  EXPECT_EQ(world.opponents[1].source, Source::global);
  EXPECT_NEAR(world.opponents[1].track.state(0), 3.0, 1e-9);

  // The identity stays with the local object when a newer global model no longer has it.
  h.put(percepts_of(pose, {{0.02, 1.0}, {1.07, -1.45}}));
  h.put(global_message(GlobalModel{}, h.clock().now()));
  h.tick();
  EXPECT_EQ(h.get<WorldModel>().teammates.size(), 1u);
  EXPECT_EQ(h.get<WorldModel>().teammates[0].track.player, 3);
}

TEST(LocalWorldModel, WithoutAShirtNumberTheOwnGlobalTrackIsRecognisedByDistance) {
  auto h = make();  // player = 0
  const Pose2D pose{2.0, 1.0, 0.0};
  h.put(localized_at(pose));
  GlobalModel global;
  global.players = {object_at(2.1, 1.1, ObjectIdentity::teammate, 2, h.clock().now(), 1),
                    object_at(-1.0, 0.0, ObjectIdentity::teammate, 3, h.clock().now(), 2)};
  h.put(global_message(global, h.clock().now()));
  h.tick();
  ASSERT_EQ(h.get<WorldModel>().teammates.size(), 1u);
  EXPECT_EQ(h.get<WorldModel>().teammates[0].track.player, 3);
  EXPECT_EQ(h.get<WorldModel>().teammates[0].source, Source::global);
}

TEST(LocalWorldModel, LocalObjectsAgeOutAfterStaleAfterAndGlobalModelsAfterGlobalStaleAfter) {
  auto h = make({{"stale_after", 0.3}, {"global_stale_after", 0.5}});
  const Pose2D pose{0.0, 0.0, 0.0};
  h.put(localized_at(pose));
  GlobalModel global;
  global.players = {object_at(-3.0, 2.0, ObjectIdentity::opponent, 0, h.clock().now(), 5)};
  h.put(global_message(global, h.clock().now()));  // sent at t = 0, never again
  h.put(percepts_of(pose, {{1.0, 0.0}}));          // seen at t = 0 only
  h.tick();
  std::vector<std::size_t> local, from_global;
  for (int i = 0; i < 8; ++i) {  // t = 0 .. 0.7
    if (i > 0) {
      h.put(PlayerPercepts{});  // scans without the player
      h.tick();
    }
    std::size_t l = 0, g = 0;
    for (const auto& p : h.get<WorldModel>().opponents) (p.source == Source::local ? l : g)++;
    local.push_back(l);
    from_global.push_back(g);
  }
  // Local: seen at 0, kept while now − last_seen ≤ 0.3 s.
  EXPECT_EQ(local, (std::vector<std::size_t>{1, 1, 1, 1, 0, 0, 0, 0}));
  // Global: sent at 0, kept while now − sent ≤ 0.5 s.
  EXPECT_EQ(from_global, (std::vector<std::size_t>{1, 1, 1, 1, 1, 1, 0, 0}));
}

TEST(LocalWorldModel, PlayersAtConstantVelocityGetHeadingAndSpeedByDifferentiation) {
  auto h = make();
  const Pose2D pose{1.0, -1.0, 0.7};  // rotated robot: percepts are in its frame
  h.put(localized_at(pose));
  const Eigen::Vector2d start(2.0, 0.5), velocity(-0.4, 0.3);
  for (int i = 0; i < 6; ++i) {
    const double t = 0.1 * i;
    h.put(percepts_of(pose, {start + velocity * t}));
    h.tick();
  }
  const auto& world = h.get<WorldModel>();
  ASSERT_EQ(world.opponents.size(), 1u);
  const auto& track = world.opponents[0].track;
  EXPECT_EQ(track.identity, ObjectIdentity::unknown);  // no global model: not identified
  EXPECT_NEAR(track.state(0), start.x() + velocity.x() * 0.5, 1e-9);
  EXPECT_NEAR(track.state(2), std::atan2(0.3, -0.4), 1e-6);
  EXPECT_NEAR(track.state(3), 0.5, 1e-6);
  EXPECT_NEAR(track.state(4), 0.0, 1e-6);
  // A known heading gets the player_sigma_* figures, not the uninformative ones.
  EXPECT_NEAR(track.covariance(2, 2), 0.3 * 0.3, 1e-12);
  EXPECT_NEAR(track.covariance(0, 0), 0.1 * 0.1, 1e-12);
}

TEST(LocalWorldModel, NotLocalizedIgnoresPerceptsAndTakesEverythingFromTheGlobalModel) {
  auto h = make({{"player", std::int64_t{2}}});
  const Pose2D pose{0.0, 0.0, 0.0};
  h.put(localized_at(pose, false));
  GlobalModel global;
  global.ball = object_at(1.0, 1.0, ObjectIdentity::ball, 0, h.clock().now(), 1);
  global.players = {object_at(0.05, 0.0, ObjectIdentity::teammate, 2, h.clock().now(), 2),
                    object_at(0.2, 0.1, ObjectIdentity::opponent, 0, h.clock().now(), 3)};
  h.put(global_message(global, h.clock().now()));
  h.put(ball_percept(3.0, 0.0));
  h.put(percepts_of(pose, {{2.0, 2.0}}));
  h.tick();
  const auto& world = h.get<WorldModel>();
  EXPECT_FALSE(world.localized);
  ASSERT_TRUE(world.ball.has_value());
  EXPECT_EQ(world.ball->source, Source::global);  // the percept at (3, 0) was not used
  EXPECT_NEAR(world.ball->track.state(0), 1.0, 1e-9);
  EXPECT_TRUE(world.teammates.empty());  // own track dropped by shirt number
  // The opponent 0.2 m from the (unreliable) pose is kept: no proximity rule while lost.
  ASSERT_EQ(world.opponents.size(), 1u);
  EXPECT_EQ(world.opponents[0].source, Source::global);
}

TEST(LocalWorldModel, GarbledPerceptsAndGlobalEntriesAreSkipped) {
  auto h = make();
  h.put(localized_at({0.0, 0.0, 0.0}));
  GlobalModel global;
  global.ball = object_at(NAN, 1.0, ObjectIdentity::ball, 0, h.clock().now(), 1);
  global.players = {object_at(1.0, INFINITY, ObjectIdentity::opponent, 0, h.clock().now(), 2)};
  h.put(global_message(global, h.clock().now()));
  h.put(ball_percept(NAN, 0.0));
  PlayerPercepts p;
  p.players.push_back({Eigen::Vector2d(NAN, 1.0), 0.3});
  h.put(p);
  h.tick();
  EXPECT_FALSE(h.get<WorldModel>().ball.has_value());
  EXPECT_TRUE(h.get<WorldModel>().opponents.empty());
}

TEST(LocalWorldModel, BadParametersAreRefusedNamingTheKey) {
  for (const auto& [name, value] : std::vector<std::pair<std::string, csf::ParameterValue>>{
           {"stale_after", -1.0},
           {"identity_gate", 0.0},
           {"differentiation_history", std::int64_t{1}},
           {"observation_sigma_range", 0.0},
           {"kalman_deceleration", 100.0}}) {
    try {
      make({{name, value}});
      ADD_FAILURE() << name << " = " << csf::to_string(value) << " should be refused";
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::parameter_range) << e.what();
      EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
