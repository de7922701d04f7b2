#pragma once
// The world as one player believes it: its own pose, the ball and the other players. Filled by
// the local filters; entries the robot does not observe itself come from the global model.
#include <optional>
#include <vector>

#include "csf/model/tracked_object.hpp"

namespace csf::model {

enum class Source : std::uint8_t {
  local,       // the robot's own sensors
  global,      // the global model (the team's observations fused)
  remembered,  // nobody sees it now: where it was last estimated, or carried by an opponent
};

struct BallEstimate {
  TrackedObject track;
  Source source = Source::local;
};

struct PlayerEstimate {
  TrackedObject track;
  Source source = Source::local;
};

struct WorldModel {
  TimePoint stamp{};
  TrackedObject self;  // own pose and velocity (identity self)
  bool localized = false;
  std::optional<BallEstimate> ball;  // nullopt: ball position unknown (not even remembered)
  std::vector<PlayerEstimate> teammates;
  std::vector<PlayerEstimate> opponents;
};

}  // namespace csf::model

CSF_REPRESENTATION(csf::model::WorldModel, "csf.model.WorldModel");
