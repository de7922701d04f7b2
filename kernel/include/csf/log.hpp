#pragma once
// Logging through spdlog (the compiled library, shared by the kernel and every plugin, so one
// configuration of level and sinks applies to all).
#include <spdlog/logger.h>

#include <string>
#include <string_view>

#include "csf/export.hpp"

namespace csf::log {

/// The "csf" logger (created on first use, writing to stderr).
CSF_API spdlog::logger& get();
/// Parses "trace", "debug", "info", "warn", "error", "critical", "off"; throws csf::Error
/// (config_invalid) listing the valid names otherwise.
CSF_API spdlog::level::level_enum parse_level(std::string_view name);
CSF_API void set_level(spdlog::level::level_enum level);

}  // namespace csf::log
