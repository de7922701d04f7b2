#pragma once
// Team roles (paper section IV): the active player goes for the ball, the strategic one covers
// defence, the supporter backs the active player; the goalkeeper's role never changes.
#include <array>
#include <cstdint>
#include <string_view>

#include "csf/model/geometry.hpp"
#include "csf/time.hpp"

namespace csf::model {

enum class Role : std::uint8_t { none, active, strategic, support, goalkeeper };
inline constexpr std::size_t kRoleCount = 5;
constexpr std::string_view to_string(Role r) {
  constexpr std::array<std::string_view, kRoleCount> names{"none", "active", "strategic", "support",
                                                           "goalkeeper"};
  return names[static_cast<std::size_t>(r)];
}

struct RoleState {
  TimePoint since{};  // when the current role was taken
  Role role = Role::none;
  std::array<double, kRoleCount> utility{};         // this player's utility for each role
  std::array<Pose2D, kRoleCount> preferred_pose{};  // from the role's potential field
};

}  // namespace csf::model

CSF_REPRESENTATION(csf::model::RoleState, "csf.model.RoleState");
