#pragma once
// Shared by the csf_strategy component tests: the plugin loaded by path, a team's message
// exchange over csf::InProcessBus (seeded latency, jitter and loss), and small helpers.
#include <csf/model/team_message.hpp>
#include <csf/model/world_model.hpp>
#include <csf/testing/harness.hpp>
#include <csf/transport.hpp>

#include <array>
#include <chrono>
#include <map>
#include <vector>

namespace csf::strategy::test {

using namespace std::chrono_literals;

inline const testing::PluginUnderTest& plugin() {
  static const testing::PluginUnderTest loaded(CSF_STRATEGY_PLUGIN);
  return loaded;
}

inline constexpr std::size_t idx(model::Role r) {
  return static_cast<std::size_t>(r);
}

inline std::array<double, model::kRoleCount> utilities(double active, double strategic,
                                                       double support) {
  std::array<double, model::kRoleCount> u{};
  u[idx(model::Role::active)] = active;
  u[idx(model::Role::strategic)] = strategic;
  u[idx(model::Role::support)] = support;
  return u;
}

/// The team's radio: every player's address subscribed on one bus; what arrives for a player
/// waits in its inbox until the test takes it (as TeamHost does at the start of a cycle).
class Radio {
 public:
  Radio(std::uint64_t seed, LinkModel link, const std::vector<model::PlayerId>& players)
      : bus_(seed, link) {
    for (auto p : players) subscribe(p);
    subscribe(model::kGlobalIntegrator);
  }
  ~Radio() {
    for (auto& [p, e] : endpoints_) bus_.unsubscribe(e.address());
  }
  Radio(const Radio&) = delete;
  Radio& operator=(const Radio&) = delete;

  /// Delivers what is due by `now`; then inbox(p) holds what arrived since the last call.
  void deliver(TimePoint now) {
    for (auto& [p, box] : arrived_) box.clear();
    bus_.deliver(now);
  }
  model::TeamInbox inbox(model::PlayerId p) const { return {arrived_.at(p)}; }
  void send(model::PlayerId from, const std::vector<model::TeamMessage>& messages, TimePoint now) {
    if (!up) return;
    for (const auto& m : messages) endpoints_.at(from).send(m, now);
  }
  /// One global model from the integrator (its content does not matter to strategy).
  void send_global(TimePoint now) {
    model::TeamMessage m;
    m.global = model::GlobalModel{};
    send(model::kGlobalIntegrator, {m}, now);
  }
  bool up = true;  // false: nothing is sent at all (the network is down)

 private:
  void subscribe(model::PlayerId p) {
    const Address a{0, p};
    endpoints_.emplace(p, TeamEndpoint(bus_, a));
    arrived_[p];
    bus_.subscribe(a, [this, p](const model::TeamMessage& m) { arrived_[p].push_back(m); });
  }
  InProcessBus bus_;
  std::map<model::PlayerId, TeamEndpoint> endpoints_;
  std::map<model::PlayerId, std::vector<model::TeamMessage>> arrived_;
};

/// True when the field players' roles are all set and pairwise different.
inline bool unique_roles(const std::vector<model::Role>& roles) {
  for (std::size_t i = 0; i < roles.size(); ++i) {
    if (roles[i] == model::Role::none) return false;
    for (std::size_t j = i + 1; j < roles.size(); ++j) {
      if (roles[i] == roles[j]) return false;
    }
  }
  return true;
}

}  // namespace csf::strategy::test
