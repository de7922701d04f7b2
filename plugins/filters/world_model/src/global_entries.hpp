#pragma once
// The latest global model received from the global sensor integration (paper III-B), kept
// between its messages and read predicted to the current time. "The information in the global
// model is usually 100–200 ms old": its entries are moved on from their stamps to now with the
// same motion models the global integration uses (ball eqs. 10–11, players eqs. 2–4), so a
// rolling ball is not placed where it was. A model whose message was sent more than
// global_stale_after seconds ago is dropped.
#include <optional>
#include <vector>

#include <csf/model/team_message.hpp>
#include <csf/perception/ball_kalman.hpp>
#include <csf/perception/player_track.hpp>
#include <csf/time.hpp>

namespace csf::world_model {

struct GlobalEntriesConfig {
  perception::BallKalmanConfig ball_motion;
  perception::PlayerMotionConfig player_motion;
  double stale_after = 1.0;  // s
  bool predict = true;
};

class GlobalEntries {
 public:
  explicit GlobalEntries(const GlobalEntriesConfig& config) : config_(config) {}

  /// Takes the messages with a global model from the integrator; the newest by send time wins.
  /// Returns false if none of them was newer than the one held.
  bool receive(const model::TeamInbox& inbox);
  void expire(TimePoint t);
  /// When the global ball was last observed by anyone (its stamp if the model does not say).
  std::optional<TimePoint> ball_observed() const;

  bool has_model() const { return model_.has_value(); }
  std::optional<model::TrackedObject> ball(TimePoint t) const;
  std::vector<model::TrackedObject> players(TimePoint t) const;

 private:
  model::TrackedObject predicted_ball(const model::TrackedObject& b, TimePoint t) const;
  model::TrackedObject predicted_player(const model::TrackedObject& p, TimePoint t) const;

  GlobalEntriesConfig config_;
  std::optional<model::GlobalModel> model_;
  TimePoint sent_{};
};

}  // namespace csf::world_model
