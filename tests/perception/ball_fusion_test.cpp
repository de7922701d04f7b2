// Paper III-E/F: the Markov grid as observation filter for the ball Kalman filter, in the
// situations the paper describes (Fig. 7) and in longer scripted games.
#include "csf/perception/ball_fusion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "perception_test_util.hpp"

namespace csf::perception {
namespace {

using csf::model::Pose2D;
using testing::at_seconds;
using testing::Noise;
using testing::sight;
using Outcome = GlobalBallFilter::Outcome;

double error_to(const GlobalBallFilter& f, const Eigen::Vector2d& truth) {
  const auto e = f.estimate();
  return e ? (e->position() - truth).norm() : INFINITY;
}

// A ball that follows eq. 10 (the kinematic form the filter uses, so model error is only what
// kicks introduce).
struct ScriptedBall {
  TrackState x = TrackState::Zero();
  void step(double dt) { x = ball_motion(x, dt, 0.4); }
  Eigen::Vector2d position() const { return x.head<2>(); }
  void kick(double heading, double speed) {
    x(2) = heading;
    x(3) = speed;
  }
};

TEST(GlobalBallFilter, NothingBeforeTheFirstSightingAndNoTrackAfterTheTimeout) {
  GlobalBallFilter f;
  EXPECT_FALSE(f.estimate());
  f.predict_to(at_seconds(1.0));
  EXPECT_FALSE(f.estimate());
  const auto r =
      f.integrate(BallObservation::from_global(Pose2D{0, 0, 0}, {1, 0}), at_seconds(1.0), 1);
  EXPECT_EQ(r.outcome, Outcome::initiated);
  ASSERT_TRUE(f.estimate());
  f.predict_to(at_seconds(5.9));
  EXPECT_TRUE(f.estimate());  // 4.9 s without sightings: still there
  f.predict_to(at_seconds(6.1));
  EXPECT_FALSE(f.estimate());  // 5.1 s > track_timeout (paper III-B: 5 s)
  // A new sighting starts a new track.
  EXPECT_EQ(f.integrate(BallObservation::from_global(Pose2D{0, 0, 0}, {1, 0}), at_seconds(6.2), 1)
                .outcome,
            Outcome::initiated);
}

TEST(GlobalBallFilter, OutOfOrderSightingsAreIgnoredAndCounted) {
  GlobalBallFilter f;
  const auto o = BallObservation::from_global(Pose2D{0, 0, 0}, {1, 0});
  f.integrate(o, at_seconds(2.0), 1);
  const auto before = *f.estimate();
  EXPECT_EQ(f.integrate(o, at_seconds(2.0), 2).outcome, Outcome::accepted);  // equal t is fine
  EXPECT_EQ(f.integrate(o, at_seconds(1.9), 3).outcome, Outcome::stale);
  EXPECT_EQ(f.counters(3).stale, 1);
  EXPECT_EQ(f.counters(3).accepted + f.counters(3).rejected, 0);
  EXPECT_EQ(f.estimate()->stamp, before.stamp);
}

// Fig. 7: players 1 and 3 see the ball in front of the opponent goal, player 2 a false ball on
// the centre line close to itself, with a low uncertainty.
TEST(GlobalBallFilter, PaperFigure7FalseBallOfPlayer2IsFilteredAfterTheFirstRound) {
  const Eigen::Vector2d ball(3.5, 0.5), false_ball(0.0, 0.3);
  const Pose2D players[3] = {{1.5, -1.0, 0.6}, {-1.5, 0.3, 0.0}, {2.5, 1.5, -0.8}};
  GlobalBallFilter f;
  Noise noise(2002);
  double worst_after_first_round = 0.0;
  for (int k = 0; k < 300; ++k) {  // 30 s, one sighting every 100 ms, players 1, 2, 3, 1, ...
    const int player = k % 3 + 1;
    const Pose2D& pose = players[player - 1];
    const auto o = sight(pose, player == 2 ? false_ball : ball, noise);
    const auto r = f.integrate(o, at_seconds(0.1 * k), player);
    if (k < 3) {
      // "When integrating the first three measurements, all of them are fused by the Kalman
      // filter since none of them has been detected to be an outlier yet."
      EXPECT_TRUE(r.fused) << "sighting " << k << ": " << to_string(r.outcome);
    } else {
      if (player == 2) {
        EXPECT_EQ(r.outcome, Outcome::rejected) << "sighting " << k;
      }
      worst_after_first_round = std::max(worst_after_first_round, error_to(f, ball));
    }
  }
  // Two sightings per 300 ms with σ ≈ 0.12–0.16 m along the line of sight: the Kalman estimate's
  // error is a few cm; 15 cm is the brief's bound.
  EXPECT_LT(worst_after_first_round, 0.15);
  EXPECT_EQ(f.counters(2).accepted, 1);
  EXPECT_EQ(f.counters(2).rejected, 99);
  EXPECT_EQ(f.counters(1).rejected, 0);
  EXPECT_EQ(f.counters(3).rejected, 0);
  std::printf("[ measured ] Fig. 7: worst error after the first round %.3f m\n",
              worst_after_first_round);
}

TEST(GlobalBallFilter, OneRobotSendingAWrongBallFor30sIsAlwaysRejected) {
  const Eigen::Vector2d ball(-2.0, -1.0), wrong(2.0, 1.3);
  // The liar sees its false ball at 1 m, sharper than the honest robots see the truth at 2–3 m.
  // It reports between the two honest robots, as player 2 in Fig. 7. (Were it first in every
  // round, its second sighting would still win: two sharp sightings at one place out-weigh two
  // wider ones at another under Bayes' rule; the third honest sighting settles it.)
  const Pose2D liar{1.0, 1.3, 0.0};
  const Pose2D honest[2] = {{-3.5, 0.5, 0.0}, {0.0, -2.0, 0.0}};
  GlobalBallFilter f;
  Noise noise(30);
  double worst = 0.0, round1 = 0.0;
  for (int round = 0; round < 100; ++round) {  // 30 s at 100 ms per sighting
    const double t0 = 0.3 * round;
    f.integrate(sight(honest[0], ball, noise), at_seconds(t0), 1);
    const auto lie = f.integrate(sight(liar, wrong, noise), at_seconds(t0 + 0.1), 0);
    if (round > 0) {
      EXPECT_EQ(lie.outcome, Outcome::rejected) << "round " << round;
    }
    f.integrate(sight(honest[1], ball, noise), at_seconds(t0 + 0.2), 2);
    // Round 0 ends with a re-initialisation from the grid (the liar's sighting had won the
    // grid for one step); round 1 still carries its cell-sized error, measured separately.
    if (round == 1) round1 = error_to(f, ball);
    if (round > 1) worst = std::max(worst, error_to(f, ball));
  }
  EXPECT_LT(round1, 0.25);
  EXPECT_LT(worst, 0.15);
  EXPECT_EQ(f.counters(0).rejected, 99);
  EXPECT_EQ(f.counters(1).rejected + f.counters(2).rejected, 0);
  std::printf(
      "[ measured ] constant liar: error after round 1 %.3f m, worst from round 2 %.3f m, "
      "liar rejected %ld/100\n",
      round1, worst, f.counters(0).rejected);
}

TEST(GlobalBallFilter, DeceleratingBallHandedFromOneObserverToAnother) {
  // Start at (−3, −1) with 2 m/s along 0.3 rad; stops after 5 s, 5 m further.
  ScriptedBall ball;
  ball.x << -3.0, -1.0, 0.3, 2.0, 0.0;
  const Pose2D first{-3.5, 1.0, 0.0}, second{1.5, -1.0, 0.0};
  GlobalBallFilter f;
  Noise noise(4);
  double worst = 0.0, worst_raw = 0.0, rejected = 0;
  for (int k = 0; k <= 100; ++k) {  // 10 s at 10 Hz
    const double t = 0.1 * k;
    if (k > 0) ball.step(0.1);
    const Pose2D& observer = t < 2.0 ? first : second;
    const auto o = sight(observer, ball.position(), noise);
    const auto r = f.integrate(o, at_seconds(t), 0);
    if (r.outcome == Outcome::rejected) ++rejected;
    if (t >= 1.0) worst_raw = std::max(worst_raw, (o.position() - ball.position()).norm());
    // From 1 s on: the velocity needs a few sightings to be estimated from positions alone.
    if (t >= 1.0) worst = std::max(worst, error_to(f, ball.position()));
  }
  const Eigen::Vector2d stop(-3.0 + 5.0 * std::cos(0.3), -1.0 + 5.0 * std::sin(0.3));
  EXPECT_LT((ball.position() - stop).norm(), 1e-9);
  // One observer at 10 Hz and 2–3.5 m: a sighting's range σ is 0.14–0.19 m. Bound: 0.25 m, about
  // 1.5 range σ, and below the worst raw sighting.
  EXPECT_LT(worst, 0.25);
  EXPECT_LT(worst, worst_raw);
  EXPECT_EQ(rejected, 0);
  // 5 s after the stop the estimate is at the stop and (nearly) at rest.
  EXPECT_LT(error_to(f, stop), 0.08);
  EXPECT_LT(f.estimate()->state(3), 0.2);
  std::printf(
      "[ measured ] hand-over: worst error from 1 s %.3f m (worst raw sighting %.3f m), "
      "final %.3f m, v %.3f m/s\n",
      worst, worst_raw, error_to(f, stop), f.estimate()->state(3));
}

TEST(GlobalBallFilter, BallHiddenFor2sIsPredictedAndReacquired) {
  ScriptedBall ball;
  ball.x << -3.0, 0.0, 0.0, 1.6, 0.0;  // stops after 4 s, 3.2 m further
  const Pose2D observers[3] = {{-3.0, 2.0, 0.0}, {0.0, -2.0, 0.0}, {2.0, 1.5, 0.0}};
  GlobalBallFilter f;
  Noise noise(5);
  std::vector<Outcome> after;
  double error_at_reacquire = 0.0, worst_late = 0.0;
  for (int k = 0; k <= 240; ++k) {  // 8 s, one sighting per 33 ms, round robin
    const double t = k / 30.0;
    if (k > 0) ball.step(1.0 / 30.0);
    const bool hidden = t > 1.5 && t < 3.5;
    if (hidden) {
      f.predict_to(at_seconds(t));
      continue;
    }
    if (t >= 3.5 && error_at_reacquire == 0.0) error_at_reacquire = error_to(f, ball.position());
    const auto r =
        f.integrate(sight(observers[k % 3], ball.position(), noise), at_seconds(t), k % 3);
    if (t >= 3.5 && after.size() < 10) after.push_back(r.outcome);
    if (t >= 3.5 + 0.2) worst_late = std::max(worst_late, error_to(f, ball.position()));
  }
  ASSERT_EQ(after.size(), 10u);
  for (Outcome o : after) EXPECT_NE(o, Outcome::rejected) << to_string(o);
  EXPECT_LT(worst_late, 0.15);  // within 6 sightings (200 ms) the error is back below the bound
  std::printf(
      "[ measured ] hidden 2 s: error of the prediction when seen again %.3f m, worst "
      "from 200 ms later %.3f m\n",
      error_at_reacquire, worst_late);
}

// A minute of play: a scripted ball kicked every 4–6 s towards a random point, four observers
// with eq.-7 noise, a 5 m camera range, 10% missed sightings and 1% false balls anywhere.
TEST(GlobalBallFilter, FusedErrorOverAMinuteBeatsTheBestSingleRobot) {
  const Pose2D observers[4] = {
      {-3.0, -1.5, 0.0}, {-1.0, 2.0, 0.0}, {1.5, -2.0, 0.0}, {3.5, 1.0, 0.0}};
  ScriptedBall ball;
  ball.x << 0.0, 0.0, 0.0, 0.0, 0.0;
  GlobalBallFilter f;
  Noise noise(60);
  double next_kick = 1.0;
  double fused_sq = 0.0, single_sq[4] = {0, 0, 0, 0};
  long fused_n = 0, single_n[4] = {0, 0, 0, 0}, sightings = 0, false_balls = 0, false_rejected = 0;
  const double dt = 0.025;  // each robot every 100 ms, staggered by 25 ms
  for (int k = 0; k < static_cast<int>(60.0 / dt); ++k) {
    const double t = k * dt;
    ball.step(dt);
    if (t >= next_kick) {
      const Eigen::Vector2d target(8 * noise.uniform() - 4, 4 * noise.uniform() - 2);
      const Eigen::Vector2d d = target - ball.position();
      // Speed to stop at the target (v² = 2 a d), at most 3 m/s.
      ball.kick(std::atan2(d.y(), d.x()), std::min(3.0, std::sqrt(2 * 0.4 * d.norm())));
      next_kick = t + 4.0 + 2.0 * noise.uniform();
    }
    const int robot = k % 4;
    const Pose2D& pose = observers[robot];
    if ((ball.position() - pose.position()).norm() > 5.0 || noise.uniform() < 0.1) {
      f.predict_to(at_seconds(t));
      continue;
    }
    ++sightings;
    if (noise.uniform() < 0.01) {
      const Eigen::Vector2d ghost(9 * noise.uniform() - 4.5, 5 * noise.uniform() - 2.5);
      ++false_balls;
      const auto r = f.integrate(BallObservation::from_global(pose, ghost), at_seconds(t), robot);
      if (r.outcome == Outcome::rejected) ++false_rejected;
    } else {
      const auto o = sight(pose, ball.position(), noise);
      single_sq[robot] += (o.position() - ball.position()).squaredNorm();
      ++single_n[robot];
      f.integrate(o, at_seconds(t), robot);
    }
    if (t >= 1.0) {
      const double e = error_to(f, ball.position());
      fused_sq += e * e;
      ++fused_n;
    }
  }
  const double fused_rms = std::sqrt(fused_sq / fused_n);
  double best_single = INFINITY;
  for (int i = 0; i < 4; ++i)
    best_single = std::min(best_single, std::sqrt(single_sq[i] / single_n[i]));
  long rejected = 0;
  for (const auto& [robot, c] : f.all_counters()) rejected += c.rejected;
  const double rejected_share = static_cast<double>(rejected) / static_cast<double>(sightings);
  std::printf(
      "[ measured ] 1 min: fused RMS %.3f m; single robots' raw RMS %.3f %.3f %.3f %.3f m (best "
      "%.3f); rejected %ld of %ld sightings (%.2f%%), false balls %ld, of them rejected %ld\n",
      fused_rms, std::sqrt(single_sq[0] / single_n[0]), std::sqrt(single_sq[1] / single_n[1]),
      std::sqrt(single_sq[2] / single_n[2]), std::sqrt(single_sq[3] / single_n[3]), best_single,
      rejected, sightings, 100 * rejected_share, false_balls, false_rejected);
  EXPECT_LT(fused_rms, best_single);
  EXPECT_LT(rejected_share, 0.05);
}

}  // namespace
}  // namespace csf::perception
