// The fall-back of a whole team: four players run CompetenceFallback → RoleUtilities →
// RoleNegotiation from the plugin on the shipped role fields and competence areas, with world
// models built from the true poses (perfect perception). Each field player drives to the
// preferred pose of its role with csf::planning::PathFollower on the straight segment, its
// commands integrated kinematically (unicycle, 100 ms steps, the follower's drive limits). The
// network (teammates and global model alike) goes down and comes back.
#include <gtest/gtest.h>

#include <csf/model/motion.hpp>
#include <csf/planning/follower.hpp>
#include <csf/strategy/competence.hpp>
#include <csf/strategy/representations.hpp>

#include <cmath>
#include <iostream>
#include <memory>

#include "test_support.hpp"

namespace {

using csf::model::Pose2D;
using csf::model::Role;
using csf::testing::ComponentHarness;
using namespace csf::strategy::test;

struct Robot {
  Robot(csf::model::PlayerId number, Pose2D start)
      : id(number),
        pose(start),
        fallback(plugin().registry(), "CompetenceFallback", {{"player", std::int64_t{number}}}),
        utilities(plugin().registry(), "RoleUtilities", {{"player", std::int64_t{number}}}),
        negotiation(plugin().registry(), "RoleNegotiation") {}
  csf::model::PlayerId id;
  Pose2D pose;
  ComponentHarness fallback, utilities, negotiation;
  csf::planning::PathFollower follower;
};

csf::model::TrackedObject track(const Pose2D& p, csf::model::ObjectIdentity who,
                                csf::model::PlayerId player) {
  csf::model::TrackedObject t;
  t.identity = who;
  t.player = player;
  t.state << p.x, p.y, p.theta, 0.0, 0.0;
  return t;
}

class Match {
 public:
  Match() : radio_(9, {.latency = 20ms, .jitter = 3ms, .loss = 0.0}, {1, 2, 3, 4}) {
    robots_.push_back(std::make_unique<Robot>(1, Pose2D{-4.2, 0.0, 0.0}));
    robots_.push_back(std::make_unique<Robot>(2, Pose2D{-0.5, 1.5, 0.0}));
    robots_.push_back(std::make_unique<Robot>(3, Pose2D{-2.0, -1.0, 0.0}));
    robots_.push_back(std::make_unique<Robot>(4, Pose2D{1.5, 0.0, 3.0}));
    areas_ = csf::strategy::load_competence_areas(CSF_STRATEGY_DATA_DIR "/competence_areas.toml");
  }

  void step() {
    const csf::TimePoint now(cycle_ * 100ms);
    radio_.deliver(now);
    for (auto& r : robots_) {
      const auto inbox = radio_.inbox(r->id);
      const auto world = world_of(*r, now);
      r->fallback.put(inbox);
      r->fallback.put(world);
      r->fallback.tick();
      const auto& fallback = r->fallback.get<csf::strategy::Fallback>();
      r->utilities.put(world);
      r->utilities.put(inbox);
      r->utilities.put(fallback);
      r->utilities.tick();
      r->negotiation.put(r->utilities.get<csf::strategy::RoleUtilityEstimate>());
      r->negotiation.put(inbox);
      r->negotiation.put(fallback);
      r->negotiation.tick();
      radio_.send(r->id, r->negotiation.get<csf::model::RoleOutbox>().messages, now);
      if (r->id != 1) drive(*r);  // the goalkeeper has its own skills; it stays on its line
    }
    radio_.send_global(now);
    ++cycle_;
  }

  double time() const { return 0.1 * static_cast<double>(cycle_); }
  void network(bool up) { radio_.up = up; }
  bool all_inside() const {
    for (const auto& r : robots_) {
      if (!areas_.of(r->id)->contains({r->pose.x, r->pose.y})) return false;
    }
    return true;
  }
  bool all_negotiating() const {
    for (const auto& r : robots_) {
      const auto& n = r->negotiation.get<csf::strategy::Negotiation>();
      if (n.fallback || (r->id != 1 && n.teammates != 2)) return false;
    }
    return true;
  }
  bool all_fallen_back() const {
    for (const auto& r : robots_) {
      if (!r->negotiation.get<csf::strategy::Negotiation>().fallback) return false;
    }
    return true;
  }
  std::vector<Role> field_roles() const {
    std::vector<Role> roles;
    for (const auto& r : robots_) {
      if (r->id != 1) roles.push_back(r->negotiation.get<csf::model::RoleState>().role);
    }
    return roles;
  }

 private:
  csf::model::WorldModel world_of(const Robot& self, csf::TimePoint now) const {
    csf::model::WorldModel w;
    w.stamp = now;
    w.localized = true;
    w.self = track(self.pose, csf::model::ObjectIdentity::self, self.id);
    w.ball = csf::model::BallEstimate{track({2.0, -1.0, 0.0}, csf::model::ObjectIdentity::ball, 0)};
    for (const auto& r : robots_) {
      if (r.get() == &self) continue;
      w.teammates.push_back({track(r->pose, csf::model::ObjectIdentity::teammate, r->id)});
    }
    for (const Pose2D& o : {Pose2D{2.0, 1.0, 3.1}, Pose2D{0.0, -1.8, 3.1}}) {
      w.opponents.push_back({track(o, csf::model::ObjectIdentity::opponent, 0)});
    }
    return w;
  }

  static void drive(Robot& r) {
    const auto& state = r.negotiation.get<csf::model::RoleState>();
    if (state.role == Role::none) return;
    const Pose2D target = state.preferred_pose[idx(state.role)];
    const csf::planning::Polyline path{{r.pose.x, r.pose.y}, {target.x, target.y}};
    const auto c = r.follower.step(r.pose, path);
    constexpr double dt = 0.1;
    r.pose.theta += c.omega * dt;
    r.pose.x += c.v * std::cos(r.pose.theta) * dt;
    r.pose.y += c.v * std::sin(r.pose.theta) * dt;
  }

  Radio radio_;
  std::vector<std::unique_ptr<Robot>> robots_;
  csf::strategy::CompetenceAreas areas_;
  std::int64_t cycle_ = 0;
};

TEST(Fallback, PlayersKeepToTheirAreasWithin3sOfTheLastGlobalModelAndNegotiateAgainWithin2s) {
  Match match;
  for (int k = 0; k < 50; ++k) match.step();  // 5 s of normal play
  ASSERT_TRUE(match.all_negotiating());
  ASSERT_TRUE(unique_roles(match.field_roles()));
  // With the ball in the attack the active player (4, of midfield) is outside its area: it
  // has to come back when the network fails.
  const bool inside_before = match.all_inside();
  EXPECT_FALSE(inside_before);

  match.network(false);
  const double down_at = match.time();
  double inside_after = -1.0;
  for (int k = 0; k < 60; ++k) {
    match.step();
    if (inside_after < 0 && match.all_inside()) inside_after = match.time() - down_at;
  }
  EXPECT_TRUE(match.all_fallen_back());
  EXPECT_TRUE(match.all_inside());
  ASSERT_GE(inside_after, 0.0);
  EXPECT_LE(inside_after, 3.0);
  // The areas' roles are unique by construction.
  EXPECT_EQ(match.field_roles(), (std::vector<Role>{Role::active, Role::strategic, Role::support}));

  match.network(true);
  const double up_at = match.time();
  double negotiating_after = -1.0;
  for (int k = 0; k < 30; ++k) {
    match.step();
    if (negotiating_after < 0 && match.all_negotiating()) negotiating_after = match.time() - up_at;
  }
  ASSERT_GE(negotiating_after, 0.0);
  EXPECT_LE(negotiating_after, 2.0);
  EXPECT_TRUE(unique_roles(match.field_roles()));
  std::cout << "[ measured ] fall-back: all inside their areas " << inside_after
            << " s after the last global model (inside before: " << inside_before
            << "), negotiating again " << negotiating_after << " s after messages returned\n";
}

}  // namespace
