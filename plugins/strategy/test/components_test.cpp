// The three components one at a time through the test kit.
#include <gtest/gtest.h>

#include <csf/error.hpp>
#include <csf/strategy/negotiation.hpp>
#include <csf/strategy/representations.hpp>
#include <csf/strategy/utility.hpp>

#include "test_support.hpp"

namespace {

using csf::model::Role;
using csf::strategy::Fallback;
using csf::strategy::RoleUtilityEstimate;
using csf::testing::ComponentHarness;
using namespace csf::strategy::test;

csf::model::TrackedObject at(double x, double y, double theta, csf::model::ObjectIdentity who,
                             std::uint8_t player) {
  csf::model::TrackedObject t;
  t.identity = who;
  t.player = player;
  t.state << x, y, theta, 0.0, 0.0;
  return t;
}

csf::model::WorldModel world(std::uint8_t self, double x, double y) {
  csf::model::WorldModel w;
  w.localized = true;
  w.self = at(x, y, 0.3, csf::model::ObjectIdentity::self, self);
  w.ball = csf::model::BallEstimate{at(1.0, 0.5, 0, csf::model::ObjectIdentity::ball, 0)};
  w.teammates.push_back({at(-4.2, 0, 0, csf::model::ObjectIdentity::teammate, 1)});
  w.teammates.push_back({at(-1.5, -1.0, 0, csf::model::ObjectIdentity::teammate, 3)});
  w.opponents.push_back({at(2.0, 0.0, 3.1, csf::model::ObjectIdentity::opponent, 0)});
  return w;
}

csf::model::TeamInbox global_inbox() {
  csf::model::TeamMessage m;
  m.global = csf::model::GlobalModel{};
  return {{m}};
}

TEST(RoleUtilities, AnnouncesEq16OfItsOwnPreferredPosesScaledByImportance) {
  ComponentHarness h(plugin().registry(), "RoleUtilities");
  const auto w = world(2, -0.5, 1.0);
  h.put(w);
  h.put(csf::model::TeamInbox{});
  h.put(Fallback{});
  h.tick();
  const auto& e = h.get<RoleUtilityEstimate>();
  ASSERT_TRUE(e.valid);
  EXPECT_EQ(e.player, 2);
  EXPECT_FALSE(e.goalkeeper);
  std::vector<Eigen::Vector2d> objects{{-4.2, 0}, {-1.5, -1.0}, {2.0, 0.0}};
  const csf::strategy::UtilityConfig config;
  for (Role r : {Role::active, Role::strategic, Role::support}) {
    const auto terms =
        csf::strategy::utility_terms(w.self.pose(), e.preferred_pose[idx(r)], objects, 0.1);
    EXPECT_NEAR(e.utility[idx(r)], csf::strategy::role_utility(r, terms, config), 1e-12);
    EXPECT_GT(e.utility[idx(r)], 0.0);
    EXPECT_LE(e.utility[idx(r)], config.importance(r));
  }
  EXPECT_EQ(e.utility[idx(Role::goalkeeper)], 0.0);
}

TEST(RoleUtilities, InFallBackThePosesAreInsideTheAreaAndTheKeeperAndUnlocalizedAreSpecial) {
  ComponentHarness h(plugin().registry(), "RoleUtilities");
  Fallback f;
  f.active = true;
  f.area = csf::strategy::CompetenceArea{2, Role::active, 1.0, 4.5, -2.5, 2.5};
  h.put(world(2, -0.5, 1.0));
  h.put(csf::model::TeamInbox{});
  h.put(f);
  h.tick();
  for (Role r : {Role::active, Role::strategic, Role::support}) {
    const auto& p = h.get<RoleUtilityEstimate>().preferred_pose[idx(r)];
    EXPECT_GE(p.x, 1.35) << to_string(r);
    EXPECT_LE(std::abs(p.y), 2.15) << to_string(r);
  }
  ComponentHarness keeper(plugin().registry(), "RoleUtilities");
  keeper.put(world(1, -4.2, 0.0));
  keeper.put(csf::model::TeamInbox{});
  keeper.put(Fallback{});
  keeper.tick();
  EXPECT_TRUE(keeper.get<RoleUtilityEstimate>().goalkeeper);
  EXPECT_EQ(keeper.get<RoleUtilityEstimate>().utility, (csf::strategy::Utilities{}));
  auto lost = world(2, 0, 0);
  lost.localized = false;
  h.put(lost);
  h.tick();
  EXPECT_FALSE(h.get<RoleUtilityEstimate>().valid);
}

TEST(RoleUtilities, RefusesWeightsThatDoNotSumToOneNamingTheParameter) {
  try {
    ComponentHarness h(plugin().registry(), "RoleUtilities", {{"w_d", 0.9}});
    ADD_FAILURE();
  } catch (const csf::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'w_d'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ComponentHarness(plugin().registry(), "RoleUtilities", {{"fields", "/nonexistent"}}),
               csf::Error);
}

TEST(RoleNegotiation, AnnouncesItsRoleUtilitiesAndWishEveryCycleThroughTheRoleOutbox) {
  ComponentHarness h(plugin().registry(), "RoleNegotiation");
  RoleUtilityEstimate e;
  e.player = 3;
  e.valid = true;
  e.utility = utilities(0.4, 0.8, 0.3);
  h.put(e);
  h.put(csf::model::TeamInbox{});
  h.put(Fallback{});
  h.tick();
  EXPECT_EQ(h.get<csf::model::RoleState>().role, Role::strategic);  // alone: its best
  const auto& out = h.get<csf::model::RoleOutbox>().messages;
  ASSERT_EQ(out.size(), 1u);
  ASSERT_TRUE(out[0].role.has_value());
  EXPECT_EQ(out[0].role->state.role, Role::strategic);
  EXPECT_EQ(out[0].role->state.utility, e.utility);
  EXPECT_FALSE(out[0].role->wants_change);
  // Teammate 2 holds strategic and is much better at it: the team optimum gives 3 active, which
  // nobody holds, so 3 takes it at once.
  csf::model::TeamMessage m;
  m.header.sender = 2;
  m.role = csf::model::RoleAnnouncement{};
  m.role->state.role = Role::strategic;
  m.role->state.utility = utilities(0.2, 0.9, 0.2);
  h.put(csf::model::TeamInbox{{m}});
  h.tick();
  EXPECT_EQ(h.get<csf::strategy::Negotiation>().desired, Role::active);
  EXPECT_EQ(h.get<csf::model::RoleState>().role, Role::active);  // active is free: taken
  // Not localized: nothing announced, the role kept.
  e.valid = false;
  h.put(e);
  h.put(csf::model::TeamInbox{});
  h.tick();
  EXPECT_TRUE(h.get<csf::model::RoleOutbox>().messages.empty());
  EXPECT_EQ(h.get<csf::model::RoleState>().role, Role::active);
}

TEST(CompetenceFallback, FallsBackWhenTheGlobalModelIsOlderThanTheTimeoutAndReturnsAtOnce) {
  ComponentHarness h(plugin().registry(), "CompetenceFallback", {{"timeout", 0.5}});
  h.put(world(4, 0.2, 0.0));
  std::vector<int> active;
  for (int k = 0; k < 14; ++k) {
    // Global models in cycles 0..3 and from 11 on.
    h.put(k < 4 || k >= 11 ? global_inbox() : csf::model::TeamInbox{});
    h.tick();
    active.push_back(h.get<Fallback>().active ? 1 : 0);
  }
  // Last model at 0.3 s: down once more than 0.5 s old (from 0.9 s), up with the next.
  EXPECT_EQ(active, (std::vector<int>{0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0, 0}));
  const auto& f = h.get<Fallback>();
  ASSERT_TRUE(f.area.has_value());
  EXPECT_EQ(f.area->role, Role::support);  // player 4 in the shipped file
  EXPECT_TRUE(f.inside);                   // (0.2, 0) is midfield
  EXPECT_THROW(
      ComponentHarness(plugin().registry(), "CompetenceFallback", {{"areas", "/nonexistent.toml"}}),
      csf::Error);
}

}  // namespace
