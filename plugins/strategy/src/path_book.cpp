// PathBook (csf/strategy/path_book.hpp).
#include "csf/strategy/path_book.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <csf/error.hpp>

namespace csf::strategy {

void PathSharingConfig::validate() const {
  if (!(stale_after > 0.0)) throw Error(ErrorCode::parameter_range, "stale_after must be positive");
  if (max_waypoints < 1)
    throw Error(ErrorCode::parameter_range, "max_waypoints must be at least 1");
  if (!(max_speed > 0.0)) throw Error(ErrorCode::parameter_range, "max_speed must be positive");
  if (!(max_coordinate > 0.0)) {
    throw Error(ErrorCode::parameter_range, "max_coordinate must be positive");
  }
}

std::string path_problem(const model::PathAnnouncement& path, const PathSharingConfig& config) {
  if (path.waypoints.empty()) return "a path without waypoints";
  if (path.waypoints.size() > static_cast<std::size_t>(config.max_waypoints)) {
    return fmt::format("{} waypoints (at most {})", path.waypoints.size(), config.max_waypoints);
  }
  if (!std::isfinite(path.speed) || path.speed < 0.0 || path.speed > config.max_speed) {
    return fmt::format("speed {} m/s outside [0, {}]", path.speed, config.max_speed);
  }
  if (static_cast<std::size_t>(path.role) >= model::kRoleCount) return "an unknown role";
  for (const auto& p : path.waypoints) {
    if (!p.allFinite() || std::abs(p.x()) > config.max_coordinate ||
        std::abs(p.y()) > config.max_coordinate) {
      return fmt::format("waypoint ({}, {}) off the field", p.x(), p.y());
    }
  }
  return {};
}

bool PathBook::receive(const model::TeamMessage& message, TimePoint arrived) {
  if (!message.path || message.header.sender == model::kGlobalIntegrator) return true;
  if (!path_problem(*message.path, config_).empty()) {
    ++refused_;
    return false;
  }
  auto [it, first] = latest_.try_emplace(message.header.sender);
  Held& held = it->second;
  if (!first && message.header.sequence <= held.sequence) return true;  // reordered: older
  held.sequence = message.header.sequence;
  held.arrived = arrived;
  held.path.player = message.header.sender;
  held.path.sent = message.header.sent;
  held.path.path = *message.path;
  return true;
}

model::TeamPaths PathBook::fresh(TimePoint now) const {
  model::TeamPaths out;
  for (const auto& [player, held] : latest_) {
    const double age = std::chrono::duration<double>(now - held.arrived).count();
    if (age <= config_.stale_after) out.paths.push_back(held.path);
  }
  return out;
}

}  // namespace csf::strategy
