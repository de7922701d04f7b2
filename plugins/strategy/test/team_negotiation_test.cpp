// Role negotiation of a whole team: four players (goalkeeper 1, field players 2–4), each with
// its CompetenceFallback and RoleNegotiation components loaded from the plugin, exchanging
// their role outboxes over csf::InProcessBus (seeded latency, jitter, loss) every 100 ms of
// simulated time, as TeamHost would. The utilities are scripted (RoleUtilities is tested on its
// own), so that changes, near-ties and noise are exactly what each case needs.
#include <gtest/gtest.h>

#include <csf/strategy/negotiation.hpp>
#include <csf/strategy/representations.hpp>

#include <iostream>
#include <memory>
#include <random>

#include "test_support.hpp"

namespace {

using csf::model::Role;
using csf::strategy::Utilities;
using csf::testing::ComponentHarness;
using namespace csf::strategy::test;

struct Member {
  Member(csf::model::PlayerId number, double hysteresis)
      : id(number),
        fallback(plugin().registry(), "CompetenceFallback", {{"player", std::int64_t{number}}}),
        negotiation(plugin().registry(), "RoleNegotiation", {{"hysteresis", hysteresis}}) {}
  csf::model::PlayerId id;
  ComponentHarness fallback;
  ComponentHarness negotiation;
};

class Team {
 public:
  explicit Team(csf::LinkModel link, std::uint64_t seed = 7, double hysteresis = 0.1)
      : radio_(seed, link, {1, 2, 3, 4}) {
    for (csf::model::PlayerId id = 1; id <= 4; ++id) {
      members_.push_back(std::make_unique<Member>(id, hysteresis));
    }
  }

  /// One cycle with these utilities of the field players 2, 3, 4; returns their roles.
  std::vector<Role> step(const std::array<Utilities, 3>& u) {
    const csf::TimePoint now(cycle_ * 100ms);
    radio_.deliver(now);
    std::vector<Role> roles;
    for (auto& m : members_) {
      const auto inbox = radio_.inbox(m->id);
      csf::model::WorldModel world;
      world.localized = true;
      world.self.player = m->id;
      m->fallback.put(inbox);
      m->fallback.put(world);
      m->fallback.tick();
      csf::strategy::RoleUtilityEstimate estimate;
      estimate.stamp = now;
      estimate.player = m->id;
      estimate.goalkeeper = m->id == 1;
      estimate.valid = true;
      if (m->id > 1) estimate.utility = u[m->id - 2];
      m->negotiation.put(estimate);
      m->negotiation.put(inbox);
      m->negotiation.put(m->fallback.get<csf::strategy::Fallback>());
      m->negotiation.tick();
      const auto role = m->negotiation.get<csf::model::RoleState>().role;
      if (m->id == 1) {
        EXPECT_EQ(role, Role::goalkeeper);  // never changes
      } else {
        roles.push_back(role);
      }
      radio_.send(m->id, m->negotiation.get<csf::model::RoleOutbox>().messages, now);
    }
    radio_.send_global(now);
    ++cycle_;
    return roles;
  }
  std::int64_t cycle() const { return cycle_; }

 private:
  Radio radio_;
  std::vector<std::unique_ptr<Member>> members_;
  std::int64_t cycle_ = 0;
};

std::array<Utilities, 3> random_utilities(std::mt19937& rng) {
  std::uniform_real_distribution<double> d(0.1, 1.0);
  std::array<Utilities, 3> u;
  for (auto& x : u) x = utilities(d(rng), 0.9 * d(rng), 0.8 * d(rng));
  return u;
}

const csf::LinkModel kPerfect{.latency = 20ms, .jitter = 0ns, .loss = 0.0};

TEST(TeamNegotiation, WithPerfectCommunicationRolesAreUniqueWithinTwoCyclesOfAnyChange) {
  Team team(kPerfect);
  std::mt19937 rng(11);
  int worst = 0;  // the most cycles after a change until the roles were unique for good
  for (int change = 0; change < 40; ++change) {
    // The first change is the start (no roles yet); then every 1.5 s new utilities.
    const auto u = random_utilities(rng);
    std::vector<Role> roles;
    int unique_from = -1;
    for (int k = 0; k < 15; ++k) {
      roles = team.step(u);
      if (!unique_roles(roles)) {
        unique_from = -1;
      } else if (unique_from < 0) {
        unique_from = k;
      }
    }
    ASSERT_GE(unique_from, 0) << "change " << change;
    EXPECT_LE(unique_from, 2) << "change " << change;
    worst = std::max(worst, unique_from);
    // Settled: the roles are the team optimum given the current roles (hysteresis included).
    std::vector<csf::strategy::Candidate> c;
    for (std::size_t i = 0; i < 3; ++i) {
      c.push_back({static_cast<csf::model::PlayerId>(i + 2), roles[i], u[i]});
    }
    EXPECT_EQ(csf::strategy::best_assignment(c, 0.1), roles) << "change " << change;
  }
  std::cout << "[ measured ] perfect communication: unique at most " << worst
            << " cycles after a change\n";
}

TEST(TeamNegotiation, SwappedUtilitiesSwapTheRolesWithoutADuplicate) {
  Team team(kPerfect);
  const std::array<Utilities, 3> before{utilities(0.9, 0.3, 0.3), utilities(0.3, 0.8, 0.3),
                                        utilities(0.3, 0.3, 0.7)};
  for (int k = 0; k < 5; ++k) team.step(before);
  EXPECT_EQ(team.step(before), (std::vector<Role>{Role::active, Role::strategic, Role::support}));
  const std::array<Utilities, 3> after{before[1], before[0], before[2]};
  std::vector<Role> roles;
  for (int k = 0; k < 4; ++k) {
    roles = team.step(after);
    EXPECT_TRUE(unique_roles(roles)) << "cycle " << k;  // each waits for the other to let go
  }
  EXPECT_EQ(roles, (std::vector<Role>{Role::strategic, Role::active, Role::support}));
}

// Players 2 and 3 are nearly equally good at active and strategic; their utilities are noisy
// (σ = 0.04 per cycle, independently). Counts each player's role changes over 120 s.
struct Flips {
  int total = 0;
  double shortest_gap_s = 1e9;  // between two changes of one player
};

Flips run_near_tie(double hysteresis, csf::LinkModel link) {
  Team team(link, 3, hysteresis);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.04);
  std::array<std::vector<Role>, 3> history;
  std::array<std::int64_t, 3> last_change{-100000, -100000, -100000};
  Flips f;
  std::vector<Role> previous;
  for (int k = 0; k < 1200; ++k) {
    const std::array<Utilities, 3> u{
        utilities(0.70 + noise(rng), 0.63 + noise(rng), 0.4),
        utilities(0.70 + noise(rng), 0.63 + noise(rng), 0.4),
        utilities(0.3, 0.3, 0.7),
    };
    const auto roles = team.step(u);
    if (k > 10 && !previous.empty()) {  // after the start-up
      for (std::size_t i = 0; i < 3; ++i) {
        if (roles[i] == previous[i]) continue;
        ++f.total;
        f.shortest_gap_s =
            std::min(f.shortest_gap_s, 0.1 * static_cast<double>(k - last_change[i]));
        last_change[i] = k;
      }
    }
    previous = roles;
  }
  return f;
}

TEST(TeamNegotiation, NearEqualUtilitiesDoNotFlipTheRoleMoreThanOncePerSecond) {
  const Flips with = run_near_tie(0.1, kPerfect);
  EXPECT_GE(with.shortest_gap_s, 1.0) << with.total << " changes";
  const Flips lossy = run_near_tie(0.1, {.latency = 20ms, .jitter = 5ms, .loss = 0.2});
  EXPECT_GE(lossy.shortest_gap_s, 1.0) << lossy.total << " changes";
  // The same noise without hysteresis flips the roles many times a second: the test can fail.
  const Flips without = run_near_tie(0.0, kPerfect);
  EXPECT_LT(without.shortest_gap_s, 1.0);
  EXPECT_GT(without.total, 100);
  std::cout << "[ measured ] near tie, 120 s: " << with.total
            << " role changes with hysteresis 0.1 (" << lossy.total << " at 20 % loss), "
            << without.total << " without (shortest gap " << without.shortest_gap_s << " s)\n";
}

TEST(TeamNegotiation, WithTwentyPercentLossRolesAreUniqueAtLeast95PercentOfTheTime) {
  Team team({.latency = 20ms, .jitter = 5ms, .loss = 0.2}, 21);
  std::mt19937 rng(23);
  int unique = 0, cycles = 0;
  std::array<Utilities, 3> u = random_utilities(rng);
  for (int k = 0; k < 3000; ++k) {  // 300 s, new utilities every 2 s
    if (k % 20 == 0) u = random_utilities(rng);
    const auto roles = team.step(u);
    if (k < 10) continue;  // start-up
    ++cycles;
    unique += unique_roles(roles) ? 1 : 0;
  }
  const double share = static_cast<double>(unique) / cycles;
  EXPECT_GE(share, 0.95);
  std::cout << "[ measured ] 20 % loss: roles unique in " << 100.0 * share << " % of " << cycles
            << " cycles\n";
}

}  // namespace
