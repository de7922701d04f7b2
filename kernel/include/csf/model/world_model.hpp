#pragma once
// The world as one player believes it: its own pose, the ball and the other players. Filled by
// the local filters; entries the robot does not observe itself come from the global model.
#include <optional>
#include <vector>

#include "csf/model/tracked_object.hpp"

namespace csf::model {

enum class Source : std::uint8_t { local, global };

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
  std::optional<BallEstimate> ball;  // nullopt: ball position unknown
  std::vector<PlayerEstimate> teammates;
  std::vector<PlayerEstimate> opponents;
};

}  // namespace csf::model

CSF_REPRESENTATION(csf::model::WorldModel, "csf.model.WorldModel");
