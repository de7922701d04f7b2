#pragma once
// The game situation a potential field is evaluated in, as one player sees it: its own pose, its
// teammates, the opponents, the ball, and which teammate is the active one. Global frame of
// csf::model (own goal at −x, opponent goal at +x, origin at the centre spot).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "csf/model/geometry.hpp"
#include "csf/model/world_model.hpp"

namespace csf::fields {

struct Player {
  model::Pose2D pose;
  // Goalkeepers are avoided like everybody else but do not count for "behind all players": the
  // own keeper stands on the goal line, and nobody can be behind it.
  bool goalkeeper = false;
};

struct Situation {
  model::Pose2D self;             // the player whose field this is, where it stands now
  std::vector<Player> teammates;  // own team without self
  std::vector<Player> opponents;
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();
  std::optional<std::size_t> active;  // index into teammates; none: self is active, or nobody

  const Player* active_player() const {
    return active && *active < teammates.size() ? &teammates[*active] : nullptr;
  }
};

/// The situation of a world model's owner. `active_teammate` is the index into
/// world.teammates of the active player, if it is not the owner; `goalkeeper_number` marks the
/// teammate with that shirt number as the keeper (0: none). Without a ball estimate the ball is
/// taken at the centre spot.
Situation situation_of(const model::WorldModel& world, std::optional<std::size_t> active_teammate,
                       std::uint8_t goalkeeper_number = 1);

}  // namespace csf::fields
