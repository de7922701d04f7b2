#pragma once
// Prioritized path coordination (paper IV-C, after Leroy et al. and Bennewitz et al.): players
// share their current paths; each one predicts where every teammate will be over the next
// seconds, moving along its path at its speed. When it would come within min separation of a
// teammate of higher priority, the lower-priority player slows down — to the largest of a few
// speed scales that removes the conflict within the horizon — or waits. Priorities come from
// the role: the active player first, then the strategic one, then the supporter (paper: "the
// highest priority to the active and the lowest to the supporting player").
#include <Eigen/Core>
#include <csf/model/role.hpp>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "csf/planning/polyline.hpp"

namespace csf::planning {

/// What a player tells its teammates about where it is going.
struct SharedPath {
  std::uint32_t robot = 0;  // player number; the lower one wins between equal roles
  csf::model::Role role = csf::model::Role::none;
  Polyline waypoints;  // from the player's current position; one point: standing still
  double speed = 1.0;  // m/s it means to move along the path at
};

struct CoordinationConfig {
  double robot_radius = 0.31;   // m, of every player
  double safety_margin = 0.05;  // m; two players conflict closer than 2·radius + margin
  double horizon_s = 3.0;       // s, how far ahead conflicts are predicted
  double time_step_s = 0.05;    // s, prediction sampling (0.05 m at 1 m/s)
  // Speed scales tried in turn, largest first; the last one should be 0 (wait).
  std::vector<double> speed_scales{1.0, 0.75, 0.5, 0.25, 0.0};
};

/// Higher is more important: goalkeeper (it must never be held up in its area), active,
/// strategic, support, none.
int priority(csf::model::Role role);
/// Whether `a` goes before `b`: higher role priority, or the same and a lower robot number.
bool outranks(const SharedPath& a, const SharedPath& b);

/// Where the player is `t` seconds from now moving at speed · scale along its path (it stops at
/// the end).
Eigen::Vector2d position_at(const SharedPath& path, double scale, double t);

/// The first time within the horizon at which `own`, moving at scale `own_scale`, comes within
/// the separation of `other` (at its full speed); nothing if it never does.
std::optional<double> first_conflict(const SharedPath& own, double own_scale,
                                     const SharedPath& other, const CoordinationConfig& config);

struct CoordinationAdvice {
  double speed_scale = 1.0;               // for the path follower
  std::optional<double> conflict_in_s;    // the predicted conflict at full speed, if any
  std::optional<std::uint32_t> yield_to;  // the teammate it is with
};

/// The speed scale for `own`, considering only teammates that outrank it (they do not yield to
/// it). With no conflict at full speed: 1. Otherwise the first scale that is conflict-free
/// within the horizon; if none is, the one whose first conflict comes latest (ties: the larger
/// scale — slowing cannot help a conflict that is already there).
CoordinationAdvice coordinate(const SharedPath& own, std::span<const SharedPath> teammates,
                              const CoordinationConfig& config = {});

}  // namespace csf::planning
