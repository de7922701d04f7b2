#pragma once
// What the csf logger writes while a LogCapture lives, for tests that check a component's
// report (a reload refused, a file that does not parse) rather than only its outputs. Captures
// from `level` up (info by default, below the logger's usual warn) and restores the level after.
#include <spdlog/sinks/ostream_sink.h>

#include <algorithm>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>

#include <csf/log.hpp>

namespace csf::testing {

class LogCapture {
 public:
  explicit LogCapture(spdlog::level::level_enum level = spdlog::level::info)
      : sink_(std::make_shared<spdlog::sinks::ostream_sink_st>(stream_)),
        previous_(log::get().level()) {
    sink_->set_pattern("[%l] %v");
    log::get().sinks().push_back(sink_);
    log::get().set_level(level);
  }
  ~LogCapture() {
    auto& sinks = log::get().sinks();
    sinks.erase(std::remove(sinks.begin(), sinks.end(), sink_), sinks.end());
    log::get().set_level(previous_);
  }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;

  /// Everything captured so far, one "[level] message" line per record.
  std::string text() const { return stream_.str(); }
  /// How often `needle` occurs in the captured text.
  std::size_t count(std::string_view needle) const {
    const std::string all = text();
    std::size_t n = 0;
    for (auto at = all.find(needle); at != std::string::npos; at = all.find(needle, at + 1)) ++n;
    return n;
  }
  /// Forgets what was captured.
  void clear() { stream_.str({}); }

 private:
  std::ostringstream stream_;
  std::shared_ptr<spdlog::sinks::ostream_sink_st> sink_;
  spdlog::level::level_enum previous_;
};

}  // namespace csf::testing
