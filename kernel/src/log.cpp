#include "csf/log.hpp"

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "csf/error.hpp"

namespace csf::log {

spdlog::logger& get() {
  static std::shared_ptr<spdlog::logger> logger = [] {
    auto existing = spdlog::get("csf");
    if (existing) return existing;
    auto created = spdlog::stderr_color_mt("csf");
    created->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
    created->set_level(spdlog::level::warn);
    return created;
  }();
  return *logger;
}

spdlog::level::level_enum parse_level(std::string_view name) {
  static const std::pair<std::string_view, spdlog::level::level_enum> levels[] = {
      {"trace", spdlog::level::trace}, {"debug", spdlog::level::debug},
      {"info", spdlog::level::info},   {"warn", spdlog::level::warn},
      {"error", spdlog::level::err},   {"critical", spdlog::level::critical},
      {"off", spdlog::level::off}};
  for (const auto& [n, level] : levels) {
    if (n == name) return level;
  }
  throw Error(ErrorCode::config_invalid,
              fmt::format("unknown log level '{}'; use one of trace, debug, info, warn, error, "
                          "critical, off",
                          name));
}

void set_level(spdlog::level::level_enum level) {
  get().set_level(level);
}

}  // namespace csf::log
