// The team-optimal role assignment and the take-a-role rule (csf/strategy/negotiation.hpp).
#include "csf/strategy/negotiation.hpp"

#include <algorithm>
#include <numeric>

namespace csf::strategy {

using model::Role;

std::vector<Role> best_assignment(std::span<const Candidate> candidates, double hysteresis) {
  const std::size_t n = candidates.size();
  std::vector<Role> slots{Role::active, Role::strategic, Role::support};
  while (slots.size() < n) slots.push_back(Role::support);
  // Candidates in player-id order, so that lexicographic slot orders favour lower ids on ties.
  std::vector<std::size_t> by_id(n);
  std::iota(by_id.begin(), by_id.end(), 0);
  std::stable_sort(by_id.begin(), by_id.end(), [&](std::size_t a, std::size_t b) {
    return candidates[a].player < candidates[b].player;
  });
  auto value = [&](const Candidate& c, Role r) {
    return c.utility[static_cast<std::size_t>(r)] + (c.current == r ? hysteresis : 0.0);
  };
  // Every ordering of the slots; the first n go to the candidates by id. Orders that differ
  // only in the unused tail give equal sums and the first one is kept.
  std::vector<std::size_t> order(slots.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<Role> best(n, Role::none);
  double best_sum = -1.0;
  do {
    double sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) sum += value(candidates[by_id[k]], slots[order[k]]);
    // A strict improvement beyond rounding noise, so that ties keep the earliest order.
    if (sum > best_sum + 1e-12) {
      best_sum = sum;
      for (std::size_t k = 0; k < n; ++k) best[by_id[k]] = slots[order[k]];
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

namespace {

// How many teammates hold `role`, all of them or only those that do not want to change, against
// how many may hold it: one, but support once for every field player beyond two.
struct Holders {
  std::size_t all = 0, staying = 0, places = 1;
};
Holders holders(Role role, std::size_t players, std::span<const Announcement> teammates) {
  Holders h;
  if (role == Role::support && players > 3) h.places = players - 2;
  for (const auto& a : teammates) {
    if (a.candidate.current != role) continue;
    ++h.all;
    if (!a.wants_change) ++h.staying;
  }
  return h;
}

}  // namespace

Decision decide(const Candidate& self, std::span<const Announcement> teammates, double hysteresis,
                std::optional<Role> committed) {
  std::vector<Candidate> all{self};
  for (const auto& a : teammates) all.push_back(a.candidate);
  Decision d;
  d.desired = best_assignment(all, hysteresis).front();
  d.role = self.current;
  if (d.desired == self.current) return d;
  const Holders h = holders(d.desired, all.size(), teammates);
  // Free: nobody to wait for. Held: only once this player has asked for it (last round, so the
  // holders could know) and every holder has asked to change as well.
  if (h.all < h.places || (committed == d.desired && h.staying < h.places)) {
    d.role = d.desired;
  } else {
    d.wants_change = true;
  }
  return d;
}

}  // namespace csf::strategy
