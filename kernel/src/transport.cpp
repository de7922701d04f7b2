#include "csf/transport.hpp"

namespace csf {

TeamTransport::~TeamTransport() = default;

model::TeamMessage TeamEndpoint::send(model::TeamMessage message, TimePoint now) {
  message.header.team = self_.team;
  message.header.sender = self_.player;
  message.header.sequence = ++sequence_;
  message.header.sent = now;
  transport_->publish(message);
  return message;
}

}  // namespace csf
