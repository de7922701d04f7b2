#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <utility>

#include "csf/error.hpp"
#include "csf/transport.hpp"

namespace csf {
namespace {

using Link = std::pair<Address, Address>;

std::string describe(Address a) {
  return fmt::format("{}:{}", unsigned{a.team}, unsigned{a.player});
}

std::string describe(const Link& link) {
  return fmt::format("link {} -> {}", describe(link.first), describe(link.second));
}

// `what` names the link in the error message ("default link" or "link 0:2 -> 0:3").
void validate(const LinkModel& model, const std::string& what) {
  // Written so that NaN fails too.
  if (!(model.loss >= 0.0 && model.loss <= 1.0)) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("{}: loss {} is outside [0, 1]", what, model.loss));
  }
  if (model.latency < Duration::zero()) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("{}: latency {} ms is negative", what, seconds(model.latency) * 1e3));
  }
  if (model.jitter < Duration::zero()) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("{}: jitter {} ms is negative", what, seconds(model.jitter) * 1e3));
  }
}

}  // namespace

struct InProcessBus::Impl {
  // Everything random about one directed link. The normal distribution is kept with its
  // generator because it caches its second variate; sharing one across links would couple them.
  struct Channel {
    std::mt19937_64 generator;
    std::normal_distribution<double> normal;
    LinkStatistics statistics;
  };

  struct InFlight {
    Link link;
    TimePoint arrival;
    model::TeamMessage message;
  };

  std::uint64_t seed;
  LinkModel default_link;
  std::map<Link, LinkModel> overrides;
  std::map<Link, Channel> channels;
  std::map<Address, MessageHandler> handlers;
  // Keyed by (arrival, publish order): ties are delivered in the order they were published, and
  // the map's node-based storage lets handlers publish while we deliver.
  std::map<std::pair<TimePoint, std::uint64_t>, InFlight> queue;
  std::uint64_t published = 0;

  const LinkModel& model(const Link& link) const {
    const auto it = overrides.find(link);
    return it == overrides.end() ? default_link : it->second;
  }

  Channel& channel(const Link& link) {
    auto it = channels.find(link);
    if (it == channels.end()) {
      std::seed_seq sequence{
          static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
          std::uint32_t{link.first.team},   std::uint32_t{link.first.player},
          std::uint32_t{link.second.team},  std::uint32_t{link.second.player}};
      it = channels.emplace(link, Channel{std::mt19937_64(sequence), {}, {}}).first;
    }
    return it->second;
  }
};

InProcessBus::InProcessBus(std::uint64_t seed, LinkModel default_link)
    : impl_(std::make_unique<Impl>()) {
  validate(default_link, "default link");
  impl_->seed = seed;
  impl_->default_link = default_link;
}

InProcessBus::~InProcessBus() = default;

void InProcessBus::set_link(Address from, Address to, LinkModel model) {
  const Link link{from, to};
  validate(model, describe(link));
  impl_->overrides[link] = model;
}

const LinkModel& InProcessBus::link(Address from, Address to) const {
  return impl_->model({from, to});
}

void InProcessBus::subscribe(Address self, MessageHandler handler) {
  impl_->handlers[self] = std::move(handler);
}

void InProcessBus::unsubscribe(Address self) {
  impl_->handlers.erase(self);
}

void InProcessBus::publish(const model::TeamMessage& message) {
  const Address from{message.header.team, message.header.sender};
  for (const auto& [to, handler] : impl_->handlers) {
    if (to.team != from.team || to == from) continue;
    const Link link{from, to};
    const LinkModel& model = impl_->model(link);
    Impl::Channel& channel = impl_->channel(link);
    ++channel.statistics.sent;
    if (std::bernoulli_distribution(model.loss)(channel.generator)) {
      ++channel.statistics.lost;
      continue;
    }
    const double delay_ns =
        static_cast<double>(model.latency.count()) +
        static_cast<double>(model.jitter.count()) * channel.normal(channel.generator);
    const Duration delay(std::llround(std::max(0.0, delay_ns)));
    impl_->queue.emplace(std::pair{message.header.sent + delay, impl_->published++},
                         Impl::InFlight{link, message.header.sent + delay, message});
  }
}

void InProcessBus::deliver(TimePoint now) {
  auto& queue = impl_->queue;
  // One message at a time: a handler may publish (adding to the queue, possibly before the next
  // due message) or (un)subscribe, so nothing may be held across the call.
  while (!queue.empty() && queue.begin()->first.first <= now) {
    Impl::InFlight item = std::move(queue.extract(queue.begin()).mapped());
    LinkStatistics& statistics = impl_->channels.at(item.link).statistics;
    const auto receiver = impl_->handlers.find(item.link.second);
    if (receiver == impl_->handlers.end()) {
      ++statistics.dropped;  // the receiver left while the message was on its way
      continue;
    }
    const double latency = seconds(item.arrival - item.message.header.sent);
    ++statistics.delivered;
    statistics.latency_sum_s += latency;
    statistics.latency_sq_sum_s2 += latency * latency;
    // A copy, because the handler may unsubscribe or resubscribe its own address.
    const MessageHandler handler = receiver->second;
    handler(item.message);
  }
}

LinkStatistics InProcessBus::statistics(Address from, Address to) const {
  const auto it = impl_->channels.find({from, to});
  return it == impl_->channels.end() ? LinkStatistics{} : it->second.statistics;
}

std::size_t InProcessBus::in_flight() const {
  return impl_->queue.size();
}

}  // namespace csf
