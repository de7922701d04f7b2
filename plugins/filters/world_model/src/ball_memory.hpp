#pragma once
// Where a ball that nobody sees any more most likely is. Four rushers round the ball hide it from
// every camera, or it lies beside the goalkeeper outside its field of view; forgetting it after
// a few seconds made every player search (SearchBall ran 21 % of the time in all roles, the paper
// reports 5–10 %) and the goalkeeper turn away from a ball half a metre in front of its goal.
//
// Negative information decides: the last estimate (local or global) is kept, without a speed of
// its own, while it could be hidden — outside the camera's field of view or range, or behind a
// player the robot tracks. An opponent next to the ball when it was last estimated carries it:
// the remembered ball moves with that opponent's track, at its velocity. A remembered spot in
// plain view without a sighting for `disprove_cycles` cycles in a row moves behind the opponent
// nearest to it (within `reanchor_distance`: the closest place it can be hidden), which then
// carries it; without such an opponent it is forgotten, and so is any memory older than
// `hold_s`. With hold_s = 0 the memory is off: estimates are used as they come, however stale.
#include <numbers>
#include <optional>
#include <vector>

#include <csf/model/geometry.hpp>
#include <csf/model/world_model.hpp>
#include <csf/time.hpp>

namespace csf::world_model {

struct BallMemoryConfig {
  double hold_s = 8.0;             // s, the longest a ball is remembered (0: no memory)
  double carry_distance = 0.6;     // m, an opponent this close to the ball carries it
  double carry_gate = 0.5;         // m, the carrier's track may jump this far per cycle
  double reanchor_distance = 1.0;  // m, a disproved spot moves behind an opponent this close
  double camera_fov = std::numbers::pi / 2;  // rad, full width of the camera's view
  double camera_range = 5.0;                 // m, balls farther away are not found
  double camera_mount = 0.0;                 // rad, the camera's heading in the robot frame
  double view_margin = 0.1;       // rad and m: this close to the view's edge counts as out
  double occluder_radius = 0.25;  // m, a player this close to the line of sight hides
  int disprove_cycles = 3;        // cycles in plain view without a sighting
  void validate() const;          // throws std::invalid_argument naming the field
};

class BallMemory {
 public:
  explicit BallMemory(const BallMemoryConfig& config);

  /// An estimate of the ball (by the own camera or the global model), last sighted at
  /// `observed`: remember it and which opponent, if any, is at it. An estimate sighted before the
  /// remembered one, or not after one that was disproved, is ignored.
  void refresh(const model::TrackedObject& ball, TimePoint observed,
               const std::vector<model::PlayerEstimate>& opponents);
  /// No fresh estimate this cycle: the remembered ball at `now`, or none when its sighting is
  /// more than hold_s old or it was disproved. `self` is the robot's pose; the teammates and
  /// opponents it tracks may hide the ball.
  std::optional<model::TrackedObject> recall(const model::Pose2D& self,
                                             const std::vector<model::PlayerEstimate>& teammates,
                                             const std::vector<model::PlayerEstimate>& opponents,
                                             TimePoint now);
  void forget();
  bool remembers() const { return ball_.has_value(); }
  bool enabled() const { return config_.hold_s > 0.0; }

 private:
  bool hidden(const model::Pose2D& self, const Eigen::Vector2d& ball,
              const std::vector<model::PlayerEstimate>& teammates,
              const std::vector<model::PlayerEstimate>& opponents) const;

  BallMemoryConfig config_;
  std::optional<model::TrackedObject> ball_;
  std::optional<Eigen::Vector2d> carrier_;            // the carrying opponent's last position
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero();  // ball minus carrier
  TimePoint estimated_{};                             // the remembered estimate's last sighting
  std::optional<TimePoint> disproved_;                // last sighting of one found wrong
  int in_plain_view_ = 0;                             // consecutive cycles
};

}  // namespace csf::world_model
