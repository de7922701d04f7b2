// The field terms: each stays in [0, 1] everywhere, and each has its optimum or its zero where
// its formula says.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "csf/fields/bound_term.hpp"
#include "csf/fields/terms.hpp"

namespace {

using csf::fields::Situation;
using csf::fields::term_value;
using csf::fields::TermContext;
using csf::fields::TermShape;
using Eigen::Vector2d;
namespace f = csf::fields;

Situation four_players() {
  Situation s;
  s.self = {-2.0, 0.0, 0.0};
  s.ball = {0.5, 1.0};
  s.teammates = {{{-4.2, 0.0, 0.0}, true}, {{-1.0, 0.8, 0.0}, false}, {{0.0, -1.0, 0.0}, false}};
  s.opponents = {{{4.2, 0.0, 0.0}, true}, {{1.0, 1.2, 0.0}, false}, {{2.0, -0.5, 0.0}, false}};
  s.active = 1;
  return s;
}

TermContext context_of(const Situation& s, double offence) {
  TermContext c;
  c.situation = &s;
  c.offence = offence;
  return c;
}

TEST(Terms, EveryKindStaysInTheUnitInterval) {
  const Situation s = four_players();
  const std::vector<TermShape> shapes{f::BallDistance{},  f::BallPoint{},         f::RepelPlayers{},
                                      f::Behind{},        f::OwnHalf{},           f::Central{},
                                      f::ActivePath{},    f::BehindAsideActive{}, f::PassOffer{},
                                      f::OwnPenaltyArea{}};
  ASSERT_EQ(shapes.size(), f::term_kinds().size());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-4.5, 4.5), y(-2.5, 2.5), t(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const TermContext c = context_of(s, t(rng));
    const Vector2d p(x(rng), y(rng));
    for (const auto& shape : shapes) {
      const double v = term_value(shape, c, p);
      ASSERT_GE(v, 0.0) << "kind " << shape.index() << " at " << p.transpose();
      ASSERT_LE(v, 1.0) << "kind " << shape.index() << " at " << p.transpose();
    }
  }
}

// A bound term copies what it needs from the situation: changed or gone afterwards, the term
// still has the values of the situation it was bound to.
TEST(Terms, ABoundTermKeepsTheSituationItWasBoundTo) {
  const std::vector<TermShape> shapes{f::BallDistance{},
                                      f::BallPoint{},
                                      f::RepelPlayers{},
                                      f::Behind{},
                                      f::Central{.follow_ball = 0.5},
                                      f::ActivePath{},
                                      f::BehindAsideActive{},
                                      f::PassOffer{}};
  const Situation original = four_players();
  const std::vector<Vector2d> points{{-2.0, 0.3}, {0.2, 1.4}, {1.5, -0.6}, {-3.1, -1.9}};
  for (const auto& shape : shapes) {
    auto changing = std::make_unique<Situation>(original);
    const f::BoundTerm bound(shape, context_of(*changing, 0.3));
    changing->ball = {-3.0, -2.0};
    changing->teammates.clear();
    changing->opponents.front().pose = {0.0, 0.0, 0.0};
    changing.reset();
    for (const auto& p : points) {
      EXPECT_DOUBLE_EQ(bound(p), term_value(shape, context_of(original, 0.3), p))
          << "kind " << shape.index() << " at " << p.transpose();
    }
  }
}

TEST(Terms, BallPointPeaksBetweenBallAndOwnGoalInDefence) {
  const Situation s = four_players();
  const f::BallPoint point{.distance = 0.6, .width = 0.3, .angle_width = 0.6};
  const Vector2d towards_goal = (Vector2d(-4.5, 0.0) - s.ball).normalized();
  const Vector2d optimum = s.ball + 0.6 * towards_goal;
  EXPECT_NEAR(term_value(point, context_of(s, 0.0), optimum), 1.0, 1e-12);
  // Offensive: on the line from the opponent goal through the ball, beyond the ball.
  const Vector2d from_goal = (s.ball - Vector2d(4.5, 0.0)).normalized();
  EXPECT_NEAR(term_value(point, context_of(s, 1.0), s.ball + 0.6 * from_goal), 1.0, 1e-12);
  EXPECT_LT(term_value(point, context_of(s, 1.0), optimum), 0.99);
  // The far side of the ball is never good.
  EXPECT_LT(term_value(point, context_of(s, 0.0), s.ball - 0.6 * towards_goal), 1e-3);
}

TEST(Terms, RepulsionIsZeroOnAPlayerAndOneBeyondItsDistance) {
  const Situation s = four_players();
  const f::RepelPlayers repel{.of = {true, false, false}, .distance = 1.0};
  EXPECT_DOUBLE_EQ(term_value(repel, context_of(s, 0.0), {-1.0, 0.8}), 0.0);
  EXPECT_DOUBLE_EQ(term_value(repel, context_of(s, 0.0), {-2.5, 2.2}), 1.0);
  // Opponents are not in this set.
  EXPECT_GT(term_value(repel, context_of(s, 0.0), {2.0, -0.5}), 0.99);
  EXPECT_DOUBLE_EQ(f::smoothstep(0.5), 0.5);
}

TEST(Terms, BehindPeaksAtTheMarginBehindTheRearmostFieldPlayer) {
  const Situation s = four_players();
  const f::Behind behind{
      .of = {true, true, true}, .margin = 1.0, .ahead_width = 0.4, .behind_width = 1.5};
  // Rearmost without the keepers: the teammate at x = -1.0; the keeper at -4.2 does not count.
  EXPECT_NEAR(term_value(behind, context_of(s, 0.0), {-2.0, 0.3}), 1.0, 1e-12);
  EXPECT_LT(term_value(behind, context_of(s, 0.0), {-1.0, 0.3}), 0.1);
  EXPECT_GT(term_value(behind, context_of(s, 0.0), {-2.5, 0.3}),
            term_value(behind, context_of(s, 0.0), {-1.5, 0.3}));
}

TEST(Terms, ActivePathRepelsAlongTheWayToTheBallAndBeyond) {
  const Situation s = four_players();
  const f::ActivePath path{.width = 0.8, .beyond_ball = 1.5};
  const Vector2d midway = (s.teammates[1].pose.position() + s.ball) / 2;
  EXPECT_NEAR(term_value(path, context_of(s, 0.0), midway), 0.0, 1e-12);
  const Vector2d beyond = s.ball + 1.0 * (Vector2d(4.5, 0.0) - s.ball).normalized();
  EXPECT_NEAR(term_value(path, context_of(s, 0.0), beyond), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(term_value(path, context_of(s, 0.0), {-3.0, -2.0}), 1.0);
  Situation nobody = s;
  nobody.active.reset();
  EXPECT_DOUBLE_EQ(term_value(path, context_of(nobody, 0.0), midway), 1.0);
}

TEST(Terms, RegionsPreferTheOwnHalfTheCentreAndNotThePenaltyArea) {
  const Situation s = four_players();
  EXPECT_DOUBLE_EQ(term_value(f::OwnHalf{}, context_of(s, 0.0), {0.0, 1.0}), 0.5);
  EXPECT_GT(term_value(f::OwnHalf{}, context_of(s, 0.0), {-2.0, 1.0}), 0.98);
  EXPECT_DOUBLE_EQ(term_value(f::Central{}, context_of(s, 0.0), {-2.0, 0.0}), 1.0);
  const f::Central follow{.width = 1.0, .follow_ball = 0.5};
  EXPECT_DOUBLE_EQ(term_value(follow, context_of(s, 0.0), {-2.0, 0.5}), 1.0);
  EXPECT_DOUBLE_EQ(term_value(f::OwnPenaltyArea{}, context_of(s, 0.0), {-4.0, 0.0}), 0.0);
  EXPECT_DOUBLE_EQ(term_value(f::OwnPenaltyArea{}, context_of(s, 0.0), {-2.0, 0.0}), 1.0);
}

TEST(Terms, SupportPointsAreBehindAsideTheActiveAndFarSideForAPass) {
  const Situation s = four_players();
  const f::BehindAsideActive aside{.back = 1.0, .aside = 1.2, .width = 0.5};
  EXPECT_DOUBLE_EQ(term_value(aside, context_of(s, 0.0), {-2.0, 2.0}), 1.0);
  EXPECT_DOUBLE_EQ(term_value(aside, context_of(s, 0.0), {-2.0, -0.4}), 1.0);
  const f::PassOffer pass{.from_goal = 1.5, .aside = 1.2, .width = 0.8};
  // The ball is on the left (y > 0): the offer is on the right.
  EXPECT_DOUBLE_EQ(term_value(pass, context_of(s, 1.0), {3.0, -1.2}), 1.0);
  EXPECT_LT(term_value(pass, context_of(s, 1.0), {3.0, 1.2}), 0.1);
}

TEST(Terms, PhaseInterpolatesLinearlyBetweenItsEnds) {
  const f::Phase phase{.defensive_x = -1.0, .offensive_x = 1.0};
  EXPECT_DOUBLE_EQ(phase.at(-3.0), 0.0);
  EXPECT_DOUBLE_EQ(phase.at(0.0), 0.5);
  EXPECT_DOUBLE_EQ(phase.at(2.0), 1.0);
}

}  // namespace
