// The team-optimal assignment, the take-a-role rule and the hysteresis.
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include <csf/error.hpp>
#include <csf/strategy/negotiation.hpp>
#include <csf/strategy/negotiator.hpp>

namespace {

using csf::model::Role;
using csf::strategy::Announcement;
using csf::strategy::Candidate;
using csf::strategy::Utilities;
using namespace std::chrono_literals;

Utilities u(double active, double strategic, double support) {
  Utilities x{};
  x[static_cast<std::size_t>(Role::active)] = active;
  x[static_cast<std::size_t>(Role::strategic)] = strategic;
  x[static_cast<std::size_t>(Role::support)] = support;
  return x;
}

TEST(BestAssignment, MaximisesTheSummedUtilityNotEachPlayersOwnBest) {
  // Player 2 is best at active (0.9) but 3 is nearly as good there and useless elsewhere: the
  // team sum is larger with 3 active (0.8 + 0.7 + 0.5 = 2.0) than 2 active (0.9 + 0.1 + 0.5).
  const std::vector<Candidate> c{
      {2, Role::none, u(0.9, 0.7, 0.6)},
      {3, Role::none, u(0.8, 0.1, 0.1)},
      {4, Role::none, u(0.3, 0.4, 0.5)},
  };
  EXPECT_EQ(csf::strategy::best_assignment(c, 0.0),
            (std::vector<Role>{Role::strategic, Role::active, Role::support}));
}

TEST(BestAssignment, HysteresisKeepsTheCurrentRolesAgainstASmallAdvantage) {
  std::vector<Candidate> c{{2, Role::active, u(0.70, 0.5, 0.4)},
                           {3, Role::strategic, u(0.75, 0.5, 0.4)}};
  // 3 is 0.05 better at active, less than the bonus of 0.1 on each current role.
  EXPECT_EQ(csf::strategy::best_assignment(c, 0.1),
            (std::vector<Role>{Role::active, Role::strategic}));
  // Without it the small advantage wins: 0.5 + 0.75 > 0.70 + 0.5.
  EXPECT_EQ(csf::strategy::best_assignment(c, 0.0),
            (std::vector<Role>{Role::strategic, Role::active}));
  c[1].utility = u(0.95, 0.5, 0.4);  // now clearly better
  EXPECT_EQ(csf::strategy::best_assignment(c, 0.1),
            (std::vector<Role>{Role::strategic, Role::active}));
}

TEST(BestAssignment, TiesGoToTheLowerPlayerIdWhateverTheOrderGiven) {
  const std::vector<Candidate> c{{4, Role::none, u(0.5, 0.5, 0.5)},
                                 {2, Role::none, u(0.5, 0.5, 0.5)},
                                 {3, Role::none, u(0.5, 0.5, 0.5)}};
  EXPECT_EQ(csf::strategy::best_assignment(c, 0.1),
            (std::vector<Role>{Role::support, Role::active, Role::strategic}));
}

TEST(BestAssignment, HandlesOneToFourFieldPlayers) {
  EXPECT_EQ(
      csf::strategy::best_assignment(std::vector<Candidate>{{5, Role::none, u(.2, .6, .3)}}, 0.1),
      (std::vector<Role>{Role::strategic}));
  // Two players: the two roles that give the largest sum, the third stays open.
  EXPECT_EQ(csf::strategy::best_assignment(std::vector<Candidate>{{2, Role::none, u(.9, .2, .1)},
                                                                  {3, Role::none, u(.9, .3, .8)}},
                                           0.0),
            (std::vector<Role>{Role::active, Role::support}));
  // Four field players: support is taken twice.
  const auto four =
      csf::strategy::best_assignment(std::vector<Candidate>{{2, Role::none, u(.9, .2, .1)},
                                                            {3, Role::none, u(.1, .9, .2)},
                                                            {4, Role::none, u(.1, .2, .5)},
                                                            {5, Role::none, u(.1, .2, .6)}},
                                     0.0);
  EXPECT_EQ(four, (std::vector<Role>{Role::active, Role::strategic, Role::support, Role::support}));
  EXPECT_TRUE(csf::strategy::best_assignment({}, 0.1).empty());
}

TEST(Decide, TakesAFreeRoleAtOnceButWaitsForAHolderThatDoesNotWantToChange) {
  const Candidate me{2, Role::support, u(0.9, 0.3, 0.2)};
  std::vector<Announcement> mates{{{3, Role::strategic, u(0.2, 0.8, 0.3)}, false},
                                  {{4, Role::none, u(0.3, 0.2, 0.6)}, false}};
  auto d = csf::strategy::decide(me, mates, 0.1);
  EXPECT_EQ(d.desired, Role::active);
  EXPECT_EQ(d.role, Role::active);  // nobody holds it
  EXPECT_FALSE(d.wants_change);

  mates[1].candidate.current = Role::active;  // 4 holds active and is happy with it
  d = csf::strategy::decide(me, mates, 0.1);
  EXPECT_EQ(d.desired, Role::active);
  EXPECT_EQ(d.role, Role::support);  // keeps its role...
  EXPECT_TRUE(d.wants_change);       // ...and says it wants another

  mates[1].wants_change = true;  // the holder signals it wants to change: 2 asked last round
  d = csf::strategy::decide(me, mates, 0.1, Role::active);
  EXPECT_EQ(d.role, Role::active);
  EXPECT_FALSE(d.wants_change);
}

TEST(Decide, AGoalkeeperIsNeverPartOfTheAssignmentAndNeverChanges) {
  csf::strategy::RoleNegotiator keeper;
  for (int k = 0; k < 3; ++k) {
    const auto r = keeper.round(1, true, u(1, 1, 1), csf::TimePoint(k * 100ms));
    EXPECT_EQ(r.decision.role, Role::goalkeeper);
  }
  EXPECT_EQ(keeper.role(), Role::goalkeeper);
  // A field player ignores the goalkeeper's announcement.
  csf::strategy::RoleNegotiator field;
  csf::model::TeamMessage m;
  m.header.sender = 1;
  m.role = csf::model::RoleAnnouncement{};
  m.role->state.role = Role::goalkeeper;
  m.role->state.utility = u(5, 5, 5);
  field.receive(m, 2, csf::TimePoint(0ms));
  const auto r = field.round(2, false, u(0.5, 0.4, 0.3), csf::TimePoint(100ms));
  EXPECT_EQ(r.teammates, 0u);
  EXPECT_EQ(r.decision.role, Role::active);
}

TEST(RoleNegotiator, ForgetsStaleAnnouncementsAndIgnoresOlderOnesArrivingLate) {
  csf::strategy::RoleNegotiator n;
  csf::model::TeamMessage m;
  m.header.sender = 3;
  m.header.sent = csf::TimePoint(100ms);
  m.role = csf::model::RoleAnnouncement{};
  m.role->state.role = Role::active;
  m.role->state.utility = u(0.9, 0.1, 0.1);
  n.receive(m, 2, csf::TimePoint(110ms));
  auto r = n.round(2, false, u(0.8, 0.7, 0.1), csf::TimePoint(200ms));
  EXPECT_EQ(r.teammates, 1u);
  EXPECT_EQ(r.decision.role, Role::strategic);
  // A message sent earlier (reordered by jitter) does not replace the newer one.
  auto old = m;
  old.header.sent = csf::TimePoint(0ms);
  old.role->state.role = Role::support;
  n.receive(old, 2, csf::TimePoint(250ms));
  r = n.round(2, false, u(0.8, 0.7, 0.1), csf::TimePoint(300ms));
  EXPECT_EQ(r.teammates, 1u);
  EXPECT_EQ(n.role(), Role::strategic);
  // 0.5 s after its arrival 3 is forgotten, and 2 plays alone: its best role is active (by
  // more than the hysteresis on its current one).
  r = n.round(2, false, u(0.9, 0.6, 0.1), csf::TimePoint(700ms));
  EXPECT_EQ(r.teammates, 0u);
  EXPECT_EQ(n.role(), Role::active);
  EXPECT_EQ(n.since(), csf::TimePoint(700ms));
}

TEST(Decide, AHeldRoleIsTakenOnlyAfterAskingAndOnlyIfStillDesired) {
  const Candidate me{2, Role::support, u(0.95, 0.3, 0.2)};
  std::vector<Announcement> mates{{{3, Role::active, u(0.2, 0.1, 0.9)}, true},
                                  {{4, Role::strategic, u(0.1, 0.95, 0.1)}, false}};
  // The holder of active wants to change, but 2 has not asked yet: it asks first.
  auto d = csf::strategy::decide(me, mates, 0.1);
  EXPECT_EQ(d.desired, Role::active);
  EXPECT_EQ(d.role, Role::support);
  EXPECT_TRUE(d.wants_change);
  // It asked last round: now it switches.
  d = csf::strategy::decide(me, mates, 0.1, Role::active);
  EXPECT_EQ(d.role, Role::active);
  EXPECT_FALSE(d.wants_change);
  // It asked, but no longer desires it (the utilities changed): it does not take it.
  const Candidate changed{2, Role::support, u(0.3, 0.3, 0.95)};
  d = csf::strategy::decide(changed, mates, 0.1, Role::active);
  EXPECT_EQ(d.role, Role::support);
}

TEST(RoleNegotiator, InFallBackTakesTheAreasRoleWithoutNegotiating) {
  csf::strategy::RoleNegotiator n;
  auto r = n.round(4, false, u(0.9, 0.1, 0.1), csf::TimePoint(0ms), Role::support);
  EXPECT_TRUE(r.fallback);
  EXPECT_EQ(n.role(), Role::support);
  r = n.round(4, false, u(0.9, 0.1, 0.1), csf::TimePoint(100ms));
  EXPECT_FALSE(r.fallback);
  EXPECT_EQ(n.role(), Role::active);  // back to negotiating: alone, it takes its best
}

TEST(NegotiationConfig, RefusesBadValues) {
  EXPECT_NO_THROW(csf::strategy::NegotiationConfig{}.validate());
  EXPECT_THROW((csf::strategy::NegotiationConfig{-0.1, 0.5}.validate()), csf::Error);
  EXPECT_THROW((csf::strategy::NegotiationConfig{0.1, 0.0}.validate()), csf::Error);
}

}  // namespace
