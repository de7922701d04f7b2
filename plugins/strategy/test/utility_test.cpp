// Eq. 16 on hand-computed cases, its fuzzy functions and the checks on its weights.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <csf/error.hpp>
#include <csf/strategy/utility.hpp>

namespace {

using csf::model::Pose2D;
using csf::model::Role;
using csf::strategy::Ramp;
using csf::strategy::UtilityConfig;

TEST(Ramp, FallsOrRisesLinearlyBetweenItsEndsAndIsClampedToTheUnitInterval) {
  const Ramp falling{0.0, 4.0};
  EXPECT_DOUBLE_EQ(falling(-1.0), 1.0);
  EXPECT_DOUBLE_EQ(falling(0.0), 1.0);
  EXPECT_DOUBLE_EQ(falling(1.0), 0.75);
  EXPECT_DOUBLE_EQ(falling(4.0), 0.0);
  EXPECT_DOUBLE_EQ(falling(9.0), 0.0);
  const Ramp rising{1.2, 0.4};
  EXPECT_DOUBLE_EQ(rising(0.0), 0.0);
  EXPECT_DOUBLE_EQ(rising(0.8), 0.5);
  EXPECT_DOUBLE_EQ(rising(std::numeric_limits<double>::infinity()), 1.0);
  const Ramp step{2.0, 2.0};
  EXPECT_DOUBLE_EQ(step(2.0), 1.0);
  EXPECT_DOUBLE_EQ(step(2.1), 0.0);
}

// Robot at the origin facing +x, preferred pose (3, 4) facing +y; one object beside the way at
// (2, 1), one behind the robot at (−1, 0) that is not between.
//   u_d = 5, u_tr = atan2(4, 3) = 0.927295, u_tp = |0.927295 − π/2| = 0.643501,
//   u_o = |(2, 1) × (0.6, 0.8)| = |0.6·1 − 0.8·2| = 1.0
//   f_d = 1 − 5/6, f_tr = 1 − 0.927295/π = 0.704833, f_o = (1.0 − 0.4)/0.8 = 0.75,
//   f_tp = 1 − 0.643501/π = 0.795167
//   U = 0.5·0.166667 + 0.15·0.704833 + 0.15·0.75 + 0.2·0.795167 = 0.460592
TEST(Eq16, HandComputedPoseWithAnObjectBesideTheWay) {
  const std::vector<Eigen::Vector2d> objects{{2.0, 1.0}, {-1.0, 0.0}};
  const auto t =
      csf::strategy::utility_terms({0, 0, 0}, {3, 4, std::numbers::pi / 2}, objects, 0.1);
  EXPECT_NEAR(t.u_d, 5.0, 1e-12);
  EXPECT_NEAR(t.u_tr, 0.927295, 1e-6);
  EXPECT_NEAR(t.u_tp, 0.643501, 1e-6);
  EXPECT_NEAR(t.u_o, 1.0, 1e-9);
  const UtilityConfig c;
  EXPECT_NEAR(csf::strategy::pose_utility(t, c), 0.460592, 1e-6);
  // Role importance scales the same pose: active 1.0, strategic 0.9, support 0.8.
  EXPECT_NEAR(csf::strategy::role_utility(Role::active, t, c), 0.460592, 1e-6);
  EXPECT_NEAR(csf::strategy::role_utility(Role::strategic, t, c), 0.414533, 1e-6);
  EXPECT_NEAR(csf::strategy::role_utility(Role::support, t, c), 0.368473, 1e-6);
  EXPECT_EQ(csf::strategy::role_utility(Role::goalkeeper, t, c), 0.0);
}

// At the target (closer than at_target) the robot's heading stands in for the direction:
// robot (1, 1, 0.5), target (1.05, 1, 2.0): u_tr = 0, u_tp = |0.5 − 2.0| = 1.5, no object:
//   U = 0.5·(1 − 0.05/6) + 0.15 + 0.15 + 0.2·(1 − 1.5/π) = 0.900340
TEST(Eq16, AtTheTargetTheHeadingReplacesTheDirectionOfTravel) {
  const auto t = csf::strategy::utility_terms({1, 1, 0.5}, {1.05, 1, 2.0}, {}, 0.1);
  EXPECT_DOUBLE_EQ(t.u_tr, 0.0);
  EXPECT_NEAR(t.u_tp, 1.5, 1e-12);
  EXPECT_TRUE(std::isinf(t.u_o));
  EXPECT_NEAR(csf::strategy::pose_utility(t, UtilityConfig{}), 0.900340, 1e-6);
}

// A player with the ball in its mouth stands 0.27 m in front of its active pose (0.6 m behind
// the ball, facing the same way). Within the default at_target (0.3 m) it rates that pose
// almost 1; with 0.1 m the direction to the pose pointed backwards, u_tr and u_tp were π, and a
// teammate 1.6 m away at 68° rated the pose higher (0.73 against 0.64): in 10 matches, in 863
// of 1652 cycles a player holding the ball was not the one the utilities made active.
//   holder (−0.33, 0, 0) → (−0.6, 0, 0): U = 0.5·(1 − 0.27/6) + 0.15 + 0.15 + 0.2 = 0.977500
//   teammate (−1.2, 1.5, 0): d = (0.6, −1.5), u_d = 1.615549, u_tr = u_tp = 1.190290,
//   U = 0.5·0.730742 + 0.15·0.621122 + 0.15 + 0.2·0.621122 = 0.732763
TEST(Eq16, APlayerHoldingTheBallRatesItsActivePoseAboveAFartherTeammate) {
  const UtilityConfig c;  // at_target 0.3 m
  const Pose2D pose{-0.6, 0.0, 0.0};
  const auto holder = csf::strategy::utility_terms({-0.33, 0.0, 0.0}, pose, {}, c.at_target);
  const auto teammate = csf::strategy::utility_terms({-1.2, 1.5, 0.0}, pose, {}, c.at_target);
  EXPECT_NEAR(csf::strategy::pose_utility(holder, c), 0.977500, 1e-6);
  EXPECT_NEAR(csf::strategy::pose_utility(teammate, c), 0.732763, 1e-6);
  const auto before = csf::strategy::utility_terms({-0.33, 0.0, 0.0}, pose, {}, 0.1);
  EXPECT_LT(csf::strategy::pose_utility(before, c), csf::strategy::pose_utility(teammate, c));
}

TEST(Eq16, AnglesAreWrappedSoTurningIsAtMostHalfACircle) {
  // Heading 3.0 rad and a target orientation of −3.0 rad lie across the ±π seam: 0.28 apart.
  const auto t = csf::strategy::utility_terms({0, 0, 3.0}, {-2, -0.3, -3.0}, {}, 0.1);
  const double travel = std::atan2(-0.3, -2.0);
  EXPECT_NEAR(t.u_tr, std::abs(std::remainder(travel - 3.0, 2 * std::numbers::pi)), 1e-12);
  EXPECT_LE(t.u_tr, std::numbers::pi);
  EXPECT_NEAR(t.u_tp, std::abs(travel + 3.0), 1e-12);
}

TEST(Eq16, EveryTermMakesThePoseBetterWhenItImproves) {
  const UtilityConfig c;
  const csf::strategy::UtilityTerms base{2.0, 1.0, 0.6, 1.0};
  const double u = csf::strategy::pose_utility(base, c);
  auto better = base;
  better.u_d = 1.0;
  EXPECT_GT(csf::strategy::pose_utility(better, c), u);
  better = base;
  better.u_tr = 0.5;
  EXPECT_GT(csf::strategy::pose_utility(better, c), u);
  better = base;
  better.u_o = 1.0;
  EXPECT_GT(csf::strategy::pose_utility(better, c), u);
  better = base;
  better.u_tp = 0.5;
  EXPECT_GT(csf::strategy::pose_utility(better, c), u);
  // The best possible pose rates 1, the worst 0.
  EXPECT_DOUBLE_EQ(csf::strategy::pose_utility({0, 0, 10, 0}, c), 1.0);
  EXPECT_DOUBLE_EQ(csf::strategy::pose_utility({10, std::numbers::pi, 0, std::numbers::pi}, c),
                   0.0);
}

TEST(UtilityConfig, RefusesWeightsThatDoNotSumToOneAndImportancesOutOfOrder) {
  EXPECT_NO_THROW(UtilityConfig{}.validate());
  UtilityConfig c;
  c.w_d = 0.6;
  EXPECT_THROW(c.validate(), csf::Error);
  c = {};
  c.importance_strategic = 1.0;  // not below active
  EXPECT_THROW(c.validate(), csf::Error);
  c = {};
  c.importance_support = 0.95;  // above strategic
  try {
    c.validate();
    ADD_FAILURE();
  } catch (const csf::Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("importance_support", 0), 0u) << e.what();
  }
}

}  // namespace
