// KickOff through the test kit, in a closed kinematic loop with a scripted ball, from the
// referee's kick-off placement (the kicker 0.1 m behind the ball on the centre spot, facing +x;
// the opponents outside the centre circle, running for the ball from the whistle on): it drives
// onto the ball, closes the flippers, turns to the line into the opponent half within its angle
// range that the running opponents leave freest, and kicks once, strongly, past them; then it
// stands with the flippers open.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <csf/error.hpp>
#include <csf/skills/ball_play/situation.hpp>
#include <csf/skills/ball_play/test/closed_loop.hpp>
#include <csf/testing/harness.hpp>

namespace {

namespace bp = csf::skills::ball_play;
using bp::test::ClosedLoop;
using bp::test::KickEvent;
using bp::test::ScriptedBall;
using csf::model::Flippers;
using csf::model::Kick;
using csf::model::Pose2D;
using csf::testing::ComponentHarness;
using csf::testing::PluginUnderTest;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

const PluginUnderTest& plugin() {
  static const PluginUnderTest p(CSF_KICK_OFF_PLUGIN);
  return p;
}

// The referee's kick-off spot for the kicker: plate 0.1 m behind the ball's edge.
const Pose2D kKicker{-(0.225 + 0.11 + 0.1), 0.0, 0.0};

// Where the ball goes: the kick's direction, in degrees off the +x axis.
double direction_deg(const KickEvent& kick) {
  return std::atan2(kick.velocity.y(), kick.velocity.x()) / kDeg;
}

TEST(KickOff, DeclaresItsAnglesAndKickAsTheNetworkWritesThem) {
  const csf::ComponentSpec& spec = plugin().spec("KickOff");
  for (const char* angle : {"min_angle", "max_angle", "aim_tolerance"}) {
    ASSERT_NE(spec.find_parameter(angle), nullptr) << angle;
    EXPECT_EQ(spec.find_parameter(angle)->unit, "rad") << angle;
  }
  EXPECT_NEAR(std::get<double>(spec.find_parameter("min_angle")->default_value), 20 * kDeg, 1e-12);
  EXPECT_NEAR(std::get<double>(spec.find_parameter("max_angle")->default_value), 40 * kDeg, 1e-12);
  EXPECT_EQ(std::get<std::string>(spec.find_parameter("kick")->default_value), "strong");
}

// Opponents that run for the ball as the rushers do: straight at it, from rest at the whistle,
// accelerating at 1.5 m/s² up to 1.5 m/s, until they touch it.
void run_for_the_ball(ClosedLoop& loop, int cycle) {
  auto ran = [](double t) { return t <= 1.0 ? 0.75 * t * t : 1.5 * (t - 0.5); };
  const double step = ran((cycle + 1) * 0.1) - ran(cycle * 0.1);
  const Eigen::Vector2d ball = loop.ball->position();
  for (Pose2D& o : loop.opponents) {
    const Eigen::Vector2d to_ball = ball - o.position();
    const double go = std::min(step, std::max(0.0, to_ball.norm() - 0.42));
    o.x += go * to_ball.normalized().x();
    o.y += go * to_ball.normalized().y();
  }
}

struct KickOffPlay {
  KickEvent kick;
  int kick_cycle = -1;
  double closest = 1e9;  // m, between the rolling ball's centre and an opponent's, after the kick
  std::vector<csf::model::MotionCommand> commands;
};

// The kick-off against opponents running from `spots`, played until a second after the kick.
KickOffPlay play_against(ComponentHarness& skill, std::vector<Pose2D> spots) {
  ClosedLoop loop{skill, kKicker, ScriptedBall(Eigen::Vector2d::Zero()), std::move(spots)};
  KickOffPlay play;
  int kicked_at = -1;
  loop.script = [&](int k, ClosedLoop& l) {
    run_for_the_ball(l, k);
    if (kicked_at < 0) return;
    for (const Pose2D& o : l.opponents) {
      play.closest = std::min(play.closest, (o.position() - l.ball->position()).norm());
    }
  };
  for (int k = 0; k < 30 && (kicked_at < 0 || k < kicked_at + 10); ++k) {
    loop.run(1);
    if (kicked_at < 0 && loop.kicks() > 0) kicked_at = k;
  }
  EXPECT_EQ(loop.kicks(), 1u);
  if (loop.kicks() > 0) play.kick = loop.ball->kicks().front();
  play.kick_cycle = kicked_at;
  play.commands = loop.commands;
  return play;
}

TEST(KickOff, KicksPastOpponentsRunningForTheBallFromTheirKickOffSpots) {
  ComponentHarness skill(plugin().registry(), "KickOff");
  // The referee's spots for the defending team (csf::sim::Referee).
  const KickOffPlay play =
      play_against(skill, {{1.6, 0.0, kPi}, {1.2, 1.5, kPi}, {1.2, -1.5, kPi}});
  RecordProperty("kick_cycle", play.kick_cycle);
  RecordProperty("direction_deg", std::to_string(direction_deg(play.kick)));
  RecordProperty("closest", std::to_string(play.closest));
  EXPECT_LE(play.kick_cycle, 6);  // onto the ball, close, turn 20-40 degrees: about half a second
  EXPECT_EQ(play.kick.strength, Kick::strong);
  // Within the angle range (less the aim tolerance), and past all of them as they come.
  EXPECT_GT(std::abs(direction_deg(play.kick)), 20.0 - 4.0);
  EXPECT_LT(std::abs(direction_deg(play.kick)), 40.0 + 4.0);
  EXPECT_GT(play.closest, bp::kRobotRadius + 0.11);
  // The flippers were closed on the ball before it turned with it; it drove onto the ball first.
  bool closed = false;
  ASSERT_GE(play.kick_cycle, 0);
  for (int k = 0; k < play.kick_cycle; ++k) {
    const auto& c = play.commands[static_cast<std::size_t>(k)];
    if (c.flippers == Flippers::closed) closed = true;
    if (!closed) {
      EXPECT_GT(c.v, 0.0) << "cycle " << k;
    }
  }
  EXPECT_TRUE(closed);
  // Then it stands, flippers open, and does not kick again.
  const auto& after = play.commands.back();
  EXPECT_EQ(after.flippers, Flippers::open);
  EXPECT_EQ(after.v, 0.0);
  EXPECT_EQ(after.omega, 0.0);
  EXPECT_EQ(after.kick, Kick::none);
}

TEST(KickOff, KicksAwayFromTheSideWhoseOpponentIsNearer) {
  ComponentHarness left(plugin().registry(), "KickOff");
  const KickOffPlay from_left =
      play_against(left, {{1.6, 0.0, kPi}, {1.0, 1.2, kPi}, {1.2, -1.5, kPi}});
  EXPECT_LT(direction_deg(from_left.kick), 0.0);
  EXPECT_GT(from_left.closest, bp::kRobotRadius + 0.11);
  ComponentHarness right(plugin().registry(), "KickOff");
  const KickOffPlay from_right =
      play_against(right, {{1.6, 0.0, kPi}, {1.0, -1.2, kPi}, {1.2, 1.5, kPi}});
  EXPECT_GT(direction_deg(from_right.kick), 0.0);
  EXPECT_GT(from_right.closest, bp::kRobotRadius + 0.11);
}

TEST(KickOff, KeepsToItsAngleRangeAndKicksAsConfigured) {
  ComponentHarness skill(plugin().registry(), "KickOff",
                         {{"min_angle", 10 * kDeg}, {"max_angle", 15 * kDeg}, {"kick", "normal"}});
  // Nobody near: the smaller turn wins, on either side.
  ClosedLoop loop{skill, kKicker, ScriptedBall(Eigen::Vector2d::Zero())};
  loop.run(20, true);
  ASSERT_EQ(loop.kicks(), 1u);
  const KickEvent& kick = loop.ball->kicks().front();
  EXPECT_NEAR(std::abs(direction_deg(kick)), 10.0, 3.0 + 1.0);  // aim_tolerance, about 3°
  EXPECT_EQ(kick.strength, Kick::normal);
}

TEST(KickOff, WithoutABallItHoldsStillAndNeverKicks) {
  ComponentHarness skill(plugin().registry(), "KickOff");
  ClosedLoop loop{skill, kKicker};
  loop.run(5);
  for (const auto& c : loop.commands) {
    EXPECT_EQ(c.v, 0.0);
    EXPECT_EQ(c.omega, 0.0);
    EXPECT_EQ(c.kick, Kick::none);
  }
}

TEST(KickOff, ABallLostOnTheTurnIsFetchedAgainBeforeItKicks) {
  ComponentHarness skill(plugin().registry(), "KickOff");
  // An opponent right in front blocks every line it could kick along at once: it has to turn.
  ClosedLoop loop{skill, kKicker, ScriptedBall(Eigen::Vector2d::Zero()), {{0.9, 0.0, kPi}}};
  bool moved = false;
  loop.script = [&](int, ClosedLoop& l) {
    // The first time it turns with the ball, the ball is knocked out, 0.35 m ahead of the mouth.
    if (!moved && l.last.omega != 0.0 && l.last.flippers == Flippers::closed &&
        l.last.kick == Kick::none) {
      moved = true;
      const Eigen::Vector2d ahead = (l.pose * Pose2D{0.7, 0.0, 0.0}).position();
      l.ball.emplace(ahead);
    }
  };
  loop.run(40, true);
  ASSERT_TRUE(moved);
  ASSERT_EQ(loop.kicks(), 1u);
  const KickEvent& kick = loop.ball->kicks().front();
  // It drove after the ball, closed on it again and kicked within the range.
  EXPECT_GT(kick.robot.x, kKicker.x + 0.2);
  EXPECT_GT(std::abs(direction_deg(kick)), 20.0 - 3.0);
  EXPECT_LT(std::abs(direction_deg(kick)), 40.0 + 3.0);
}

TEST(KickOff, RefusesParametersOutOfRangeOrInTheWrongOrder) {
  EXPECT_THROW(ComponentHarness(plugin().registry(), "KickOff", {{"max_angle", 2.0}}), csf::Error);
  EXPECT_THROW(
      ComponentHarness(plugin().registry(), "KickOff", {{"min_angle", 0.6}, {"max_angle", 0.5}}),
      csf::Error);
  EXPECT_THROW(ComponentHarness(plugin().registry(), "KickOff", {{"kick", "hard"}}), csf::Error);
}

}  // namespace
