// LocalWorldModel's ball memory through the test kit: a ball nobody sees any more is kept while
// it may be hidden (outside the camera's view, behind a player, carried by an opponent) and
// forgotten once it should have been seen; 100 ms cycles on the simulated clock.
#include <gtest/gtest.h>
#include <csf/error.hpp>
#include <csf/model/world_model.hpp>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace {

using csf::model::BallPercept;
using csf::model::GlobalModel;
using csf::model::ObjectIdentity;
using csf::model::PlayerPercepts;
using csf::model::Pose2D;
using csf::model::Source;
using csf::model::WorldModel;
using csf::testing::ComponentHarness;
using namespace csf::world_model::test;

ComponentHarness make(const csf::testing::ParameterList& parameters = {}) {
  return local_world_model(parameters);
}

BallPercept ball_at(const Pose2D& pose, const Eigen::Vector2d& global) {
  const Eigen::Vector2d local = pose.to_local(global);
  return ball_percept(local.norm(), std::atan2(local.y(), local.x()));
}

// One cycle: the robot at `pose`, players seen at `players`, the ball seen at `ball` or not.
const WorldModel& cycle(ComponentHarness& h, const Pose2D& pose,
                        const std::vector<Eigen::Vector2d>& players,
                        const std::optional<Eigen::Vector2d>& ball = std::nullopt) {
  h.put(localized_at(pose));
  h.put(percepts_of(pose, players));
  h.put(ball ? ball_at(pose, *ball) : BallPercept{});
  h.tick();
  return h.get<WorldModel>();
}

std::string sources(const std::vector<std::optional<Source>>& seen) {
  std::string out;
  for (const auto& s : seen) {
    out += !s ? '-' : *s == Source::local ? 'L' : *s == Source::global ? 'G' : 'R';
  }
  return out;
}

const Pose2D kSelf{0.0, 0.0, 0.0};
const Eigen::Vector2d kBall{2.0, 0.0};

TEST(BallMemory, ABallHiddenBehindAPlayerIsRememberedUntilHoldRunsOut) {
  auto h = make({{"ball_memory_s", 3.0}});
  const std::vector<Eigen::Vector2d> blocker{{1.0, 0.0}};  // 1 m from the ball: no carrier
  cycle(h, kSelf, blocker, kBall);
  std::vector<std::optional<Source>> seen;
  for (int i = 0; i < 32; ++i) {  // t = 0.1 .. 3.2 s
    const csf::TimePoint now = h.clock().now();
    const auto& w = cycle(h, kSelf, blocker);
    seen.push_back(w.ball ? std::optional(w.ball->source) : std::nullopt);
    if (w.ball && w.ball->source == Source::remembered) {
      EXPECT_NEAR(w.ball->track.state(0), 2.0, 0.02) << "cycle " << i;
      EXPECT_NEAR(w.ball->track.state(1), 0.0, 0.02) << "cycle " << i;
      EXPECT_EQ(w.ball->track.state(3), 0.0) << "a hidden ball has no speed of its own";
      EXPECT_EQ(w.ball->track.stamp, now);  // predicted to the cycle, like the other sources
    }
  }
  // The own track lasts stale_after (0.5 s), the memory until 3 s after the last sighting.
  EXPECT_EQ(sources(seen), "LLLLL" + std::string(25, 'R') + "--");
}

TEST(BallMemory, TheRememberedSpreadGrowsWithAge) {
  auto h = make();
  const std::vector<Eigen::Vector2d> blocker{{1.0, 0.0}};
  cycle(h, kSelf, blocker, kBall);
  double previous = 0.0;
  for (int i = 0; i < 30; ++i) {
    const auto& w = cycle(h, kSelf, blocker);
    ASSERT_TRUE(w.ball.has_value());
    if (w.ball->source != Source::remembered) continue;
    const double spread = w.ball->track.covariance(0, 0) + w.ball->track.covariance(1, 1);
    EXPECT_GT(spread, previous) << "cycle " << i;
    previous = spread;
  }
  EXPECT_GT(previous, 2 * 0.8 * 0.8);  // 0.3 m/s for 3 s, along both axes
}

TEST(BallMemory, ABallInPlainViewIsForgottenAfterDisproveCycles) {
  auto h = make({{"ball_disprove_cycles", std::int64_t{3}}});
  cycle(h, kSelf, {}, kBall);
  std::vector<std::optional<Source>> seen;
  for (int i = 0; i < 10; ++i) {
    const auto& w = cycle(h, kSelf, {});
    seen.push_back(w.ball ? std::optional(w.ball->source) : std::nullopt);
  }
  // Remembered for two cycles in plain view; the third without a sighting disproves it.
  EXPECT_EQ(sources(seen), "LLLLLRR---");
}

TEST(BallMemory, ABallOutsideTheCamerasViewIsRemembered) {
  // The robot turns its back on the ball: the camera (90°, facing forward) cannot see it.
  auto h = make();
  cycle(h, kSelf, {}, kBall);
  const Pose2D turned{0.0, 0.0, std::numbers::pi};
  for (int i = 0; i < 40; ++i) cycle(h, turned, {});
  const auto& w = h.get<WorldModel>();
  ASSERT_TRUE(w.ball.has_value());
  EXPECT_EQ(w.ball->source, Source::remembered);
  EXPECT_NEAR(w.ball->track.state(0), 2.0, 0.02);

  // Facing it again, in plain view, it is gone within the disprove cycles.
  for (int i = 0; i < 3; ++i) cycle(h, kSelf, {});
  EXPECT_FALSE(h.get<WorldModel>().ball.has_value());
}

TEST(BallMemory, ASideMountedCameraLooksWhereTheMountPoints) {
  // The goalkeeper's camera looks 90° to the left: a ball straight ahead is out of its view.
  auto h = make({{"camera_mount", std::numbers::pi / 2}});
  cycle(h, kSelf, {}, kBall);
  for (int i = 0; i < 20; ++i) cycle(h, kSelf, {});
  ASSERT_TRUE(h.get<WorldModel>().ball.has_value());
  EXPECT_EQ(h.get<WorldModel>().ball->source, Source::remembered);

  // A ball to the left is in its view and is disproved.
  auto left = make({{"camera_mount", std::numbers::pi / 2}});
  cycle(left, kSelf, {}, Eigen::Vector2d(0.0, 2.0));
  for (int i = 0; i < 8; ++i) cycle(left, kSelf, {});
  EXPECT_FALSE(left.get<WorldModel>().ball.has_value());
}

TEST(BallMemory, ABallBeyondTheCameraRangeIsRemembered) {
  auto h = make({{"camera_range", 3.0}});
  const Pose2D back{-1.5, 0.0, 0.0};  // 3.5 m from the ball after stepping back
  cycle(h, kSelf, {}, kBall);
  for (int i = 0; i < 20; ++i) cycle(h, back, {});
  ASSERT_TRUE(h.get<WorldModel>().ball.has_value());
  EXPECT_EQ(h.get<WorldModel>().ball->source, Source::remembered);
}

TEST(BallMemory, AnOpponentAtTheBallCarriesIt) {
  // The opponent stands between the robot and the ball, 0.4 m from it, and walks 1 m to the
  // left: the remembered ball goes with it and stays hidden behind it.
  auto h = make();
  Eigen::Vector2d opponent{1.6, 0.0};
  for (int i = 0; i < 3; ++i) cycle(h, kSelf, {opponent}, kBall);
  for (int i = 0; i < 6; ++i) cycle(h, kSelf, {opponent});  // lost: remembered at rest
  for (int i = 0; i < 10; ++i) {
    opponent.y() += 0.1;
    cycle(h, kSelf, {opponent});
  }
  const auto& w = h.get<WorldModel>();
  ASSERT_TRUE(w.ball.has_value());
  EXPECT_EQ(w.ball->source, Source::remembered);
  EXPECT_NEAR(w.ball->track.state(0), 2.0, 0.05);
  EXPECT_NEAR(w.ball->track.state(1), 1.0, 0.05);
  // It moves at the carrier's velocity: 1 m/s to the left.
  EXPECT_NEAR(w.ball->track.state(3), 1.0, 0.2);
  EXPECT_NEAR(w.ball->track.state(2), std::numbers::pi / 2, 0.2);
}

TEST(BallMemory, ADisprovedSpotMovesBehindTheNearestOpponent) {
  // The opponent is 0.76 m from the ball and beyond it, so it does not hide the spot; once the
  // spot is seen empty, the ball is taken to lie behind that opponent, seen from the robot.
  auto h = make({{"ball_carry_distance", 0.6}});
  const Eigen::Vector2d opponent{2.3, 0.7};
  cycle(h, kSelf, {opponent}, kBall);
  for (int i = 0; i < 15; ++i) cycle(h, kSelf, {opponent});
  const auto& w = h.get<WorldModel>();
  ASSERT_TRUE(w.ball.has_value());
  EXPECT_EQ(w.ball->source, Source::remembered);
  const Eigen::Vector2d expected = opponent + 0.32 * opponent.normalized();
  EXPECT_NEAR(w.ball->track.state(0), expected.x(), 0.03);
  EXPECT_NEAR(w.ball->track.state(1), expected.y(), 0.03);
}

TEST(BallMemory, AStaleGlobalBallGivesWayAndADisprovedOneIsNotTakenBack) {
  // The global model keeps sending a ball the team last saw 2 s ago, in the robot's plain view.
  auto h = make();
  GlobalModel global;
  global.ball = object_at(2.0, 0.0, ObjectIdentity::ball, 0, h.clock().now(), 7);
  global.ball_observed = h.clock().now() - std::chrono::seconds(2);
  std::vector<std::optional<Source>> seen;
  for (int i = 0; i < 8; ++i) {
    global.ball->stamp = h.clock().now();
    h.put(global_message(global, h.clock().now()));
    const auto& w = cycle(h, kSelf, {});
    seen.push_back(w.ball ? std::optional(w.ball->source) : std::nullopt);
  }
  EXPECT_EQ(sources(seen), "RR------");

  // A fresh global ball (observed now) is used as it comes.
  global.ball_observed = h.clock().now();
  h.put(global_message(global, h.clock().now()));
  const auto& w = cycle(h, kSelf, {});
  ASSERT_TRUE(w.ball.has_value());
  EXPECT_EQ(w.ball->source, Source::global);
}

TEST(BallMemory, WithBallMemoryOffEstimatesAreUsedAsTheyCome) {
  auto h = make({{"ball_memory_s", 0.0}});
  const std::vector<Eigen::Vector2d> blocker{{1.0, 0.0}};
  cycle(h, kSelf, blocker, kBall);
  for (int i = 0; i < 10; ++i) cycle(h, kSelf, blocker);
  EXPECT_FALSE(h.get<WorldModel>().ball.has_value());  // the own track expired; nothing else

  GlobalModel global;
  global.ball = object_at(2.0, 0.0, ObjectIdentity::ball, 0, h.clock().now(), 7);
  global.ball_observed = h.clock().now() - std::chrono::seconds(2);
  h.put(global_message(global, h.clock().now()));
  const auto& w = cycle(h, kSelf, {});
  ASSERT_TRUE(w.ball.has_value());
  EXPECT_EQ(w.ball->source, Source::global);  // stale, but used
}

TEST(BallMemory, NotLocalizedTheRobotRecallsNothing) {
  auto h = make();
  cycle(h, kSelf, {{1.0, 0.0}}, kBall);
  for (int i = 0; i < 10; ++i) {
    h.put(localized_at(kSelf, false));
    h.put(PlayerPercepts{});
    h.put(BallPercept{});
    h.tick();
  }
  EXPECT_FALSE(h.get<WorldModel>().ball.has_value());
}

TEST(BallMemory, BadMemoryParametersAreRefusedNamingTheKey) {
  for (const auto& [name, value] : std::vector<std::pair<std::string, csf::ParameterValue>>{
           {"ball_memory_s", -1.0},
           {"ball_memory_after", 0.0},
           {"ball_carry_distance", -0.1},
           {"occluder_radius", 2.0},
           {"ball_disprove_cycles", std::int64_t{0}},
           {"camera_fov", 0.0},
           {"camera_range", -5.0},
           {"camera_mount", 4.0}}) {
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
