#pragma once
// The fall-back trigger (paper IV-B): "A CS Freiburg player detects these situations by
// monitoring the time it last received a message from the global world model. If the last
// message is too old, it assumes a communication malfunction". Plain logic on the kernel clock.
#include <optional>

#include <csf/time.hpp>

namespace csf::strategy {

class CommunicationWatch {
 public:
  explicit CommunicationWatch(Duration timeout) : timeout_(timeout) {}

  /// One cycle at `now`; `global_arrived`: a global model was in this cycle's inbox. Returns
  /// whether communication counts as down: nothing for longer than the timeout since the last
  /// global model (or since the first cycle, if none came yet). One arrival ends the fall-back
  /// at once: the negotiation hears its teammates again within the same cycles.
  bool update(TimePoint now, bool global_arrived) {
    if (!start_) start_ = now;
    if (global_arrived) last_ = now;
    const TimePoint reference = last_ ? *last_ : *start_;
    down_ = now - reference > timeout_;
    return down_;
  }
  bool down() const { return down_; }
  std::optional<TimePoint> last_global() const { return last_; }

 private:
  Duration timeout_;
  std::optional<TimePoint> start_;
  std::optional<TimePoint> last_;
  bool down_ = false;
};

}  // namespace csf::strategy
