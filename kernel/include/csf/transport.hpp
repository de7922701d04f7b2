#pragma once
// Team messages: one interface to publish and subscribe, whatever carries them. The in-process
// bus (InProcessBus) models each link's latency, jitter and loss from a seed, for simulated
// matches; a networked transport implements the same interface on robots.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>

#include "csf/export.hpp"
#include "csf/model/team_message.hpp"
#include "csf/time.hpp"

namespace csf {

struct Address {
  model::TeamId team = 0;
  model::PlayerId player = 0;
  friend auto operator<=>(const Address&, const Address&) = default;
};

using MessageHandler = std::function<void(const model::TeamMessage&)>;

class CSF_API TeamTransport {
 public:
  virtual ~TeamTransport();
  /// Registers `self` as a receiver of its team's messages (its own excluded). One subscription
  /// per address; subscribing again replaces the handler.
  virtual void subscribe(Address self, MessageHandler handler) = 0;
  virtual void unsubscribe(Address self) = 0;
  /// Sends to every other subscriber of the sender's team. The header must be stamped (use
  /// TeamEndpoint, which does that).
  virtual void publish(const model::TeamMessage& message) = 0;
  /// Hands every message due by `now` to its handlers, in arrival order.
  virtual void deliver(TimePoint now) = 0;
};

/// A sender's handle: stamps team, sender, a per-sender sequence number and the send time.
class CSF_API TeamEndpoint {
 public:
  TeamEndpoint(TeamTransport& transport, Address self) : transport_(&transport), self_(self) {}
  /// Stamps and publishes; returns the stamped message.
  model::TeamMessage send(model::TeamMessage message, TimePoint now);
  Address address() const { return self_; }
  std::uint64_t sent() const { return sequence_; }

 private:
  TeamTransport* transport_;
  Address self_;
  std::uint64_t sequence_ = 0;
};

/// Channel model of one directed link.
struct LinkModel {
  Duration latency = std::chrono::milliseconds(10);  // mean one-way delay
  Duration jitter = std::chrono::milliseconds(2);    // standard deviation of the delay
  double loss = 0.0;                                 // probability a message is dropped, [0, 1]
};

/// Counts of one directed link. sent = lost + delivered + dropped + still in flight.
struct LinkStatistics {
  std::uint64_t sent = 0;
  std::uint64_t lost = 0;  // by the channel model
  std::uint64_t delivered = 0;
  std::uint64_t dropped = 0;   // arrived after the receiver unsubscribed
  double latency_sum_s = 0.0;  // model delay (arrival − send time) over delivered messages
  double latency_sq_sum_s2 = 0.0;
};

/// The in-process bus, for one thread: handlers run inside deliver(). The delay of a message is
/// latency + jitter·N(0,1), cut at zero; a message is lost with probability `loss`. Each link draws
/// from its own generator seeded from (seed, sender, receiver), so a link's fate does not depend on
/// the traffic of other links, and the same seed gives the same deliveries (with one standard
/// library: the distributions are implementation-defined, so libstdc++ and libc++ builds differ).
class CSF_API InProcessBus final : public TeamTransport {
 public:
  explicit InProcessBus(std::uint64_t seed, LinkModel default_link = {});
  ~InProcessBus() override;

  /// Overrides the model of one directed link.
  void set_link(Address from, Address to, LinkModel model);
  const LinkModel& link(Address from, Address to) const;

  void subscribe(Address self, MessageHandler handler) override;
  void unsubscribe(Address self) override;
  void publish(const model::TeamMessage& message) override;
  void deliver(TimePoint now) override;

  LinkStatistics statistics(Address from, Address to) const;
  std::size_t in_flight() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace csf
