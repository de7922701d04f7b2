#include "csf/schedule.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>
#include <queue>
#include <set>

namespace csf {

namespace {

// Finds one cycle among the nodes not yet scheduled; returns it as "'A' -> rep -> 'B' -> ...".
std::string describe_cycle(
    const std::vector<ScheduleNode>& nodes,
    const std::vector<std::vector<std::pair<std::size_t, RepresentationId>>>& out,
    const std::vector<bool>& done) {
  enum class Mark { none, active, finished };
  std::vector<Mark> mark(nodes.size(), Mark::none);
  std::vector<std::pair<std::size_t, RepresentationId>> stack;  // (node, rep leading to next)
  std::string found;
  std::function<bool(std::size_t)> visit = [&](std::size_t n) -> bool {
    mark[n] = Mark::active;
    for (const auto& edge : out[n]) {
      const std::size_t next = edge.first;  // a named copy: C++20 lambdas cannot capture bindings
      if (done[next]) continue;
      stack.emplace_back(n, edge.second);
      if (mark[next] == Mark::active) {
        // The cycle is the part of the stack from `next` on.
        auto start = std::find_if(stack.begin(), stack.end(),
                                  [&](const auto& e) { return e.first == next; });
        for (auto it = start; it != stack.end(); ++it) {
          found +=
              fmt::format("'{}' -> {} -> ", nodes[it->first].name, representation_name(it->second));
        }
        found += fmt::format("'{}'", nodes[next].name);
        return true;
      }
      if (mark[next] == Mark::none && visit(next)) return true;
      stack.pop_back();
    }
    mark[n] = Mark::finished;
    return false;
  };
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (!done[n] && mark[n] == Mark::none && visit(n)) break;
  }
  return found;
}

}  // namespace

std::vector<std::size_t> build_schedule(const std::vector<ScheduleNode>& nodes,
                                        const std::vector<RepresentationId>& external) {
  // Providers, and the problems with them, all reported together.
  std::map<RepresentationId, std::size_t> provider;
  std::vector<std::string> duplicates;
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    for (RepresentationId rep : nodes[n].provided) {
      auto [it, inserted] = provider.emplace(rep, n);
      if (!inserted && it->second != n) {
        duplicates.push_back(fmt::format("'{}' is provided by both '{}' and '{}'",
                                         representation_name(rep), nodes[it->second].name,
                                         nodes[n].name));
      }
    }
  }
  const std::set<RepresentationId> host(external.begin(), external.end());
  for (RepresentationId rep : external) {
    if (auto it = provider.find(rep); it != provider.end()) {
      duplicates.push_back(fmt::format("'{}' is provided by both the host (an input) and '{}'",
                                       representation_name(rep), nodes[it->second].name));
    }
  }
  if (!duplicates.empty()) {
    std::string text;
    for (const auto& d : duplicates) text += (text.empty() ? "" : "\n") + d;
    throw Error(ErrorCode::schedule_duplicate_provider, text);
  }

  std::vector<std::string> missing;
  std::vector<std::vector<std::pair<std::size_t, RepresentationId>>> out(nodes.size());
  std::vector<std::size_t> indegree(nodes.size(), 0);
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    std::set<std::size_t> from_nodes;
    for (RepresentationId rep : nodes[n].required) {
      auto it = provider.find(rep);
      if (it == provider.end()) {
        if (!host.count(rep)) {
          missing.push_back(fmt::format("component '{}' requires '{}', which no component provides",
                                        nodes[n].name, representation_name(rep)));
        }
        continue;
      }
      if (it->second == n) continue;  // reading back what it provides is no dependency
      out[it->second].emplace_back(n, rep);
      if (from_nodes.insert(it->second).second) ++indegree[n];
    }
  }
  if (!missing.empty()) {
    std::string text;
    for (const auto& m : missing) text += (text.empty() ? "" : "\n") + m;
    throw Error(ErrorCode::schedule_missing_provider, text);
  }

  // Kahn's algorithm; among ready nodes the earliest kind, then the earliest declared, goes first.
  auto later = [&](std::size_t a, std::size_t b) {
    return std::pair(static_cast<int>(nodes[a].kind), a) >
           std::pair(static_cast<int>(nodes[b].kind), b);
  };
  std::priority_queue<std::size_t, std::vector<std::size_t>, decltype(later)> ready(later);
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (indegree[n] == 0) ready.push(n);
  }
  std::vector<std::size_t> order;
  std::vector<bool> done(nodes.size(), false);
  while (!ready.empty()) {
    const std::size_t n = ready.top();
    ready.pop();
    order.push_back(n);
    done[n] = true;
    std::set<std::size_t> released;
    for (const auto& [next, rep] : out[n]) {
      if (released.insert(next).second && --indegree[next] == 0) ready.push(next);
    }
  }
  if (order.size() != nodes.size()) {
    throw Error(ErrorCode::schedule_cycle, "cycle: " + describe_cycle(nodes, out, done));
  }
  return order;
}

}  // namespace csf
