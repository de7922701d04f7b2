#pragma once
// Player extraction from a laser scan (paper III-A/III-B): "After a robot has localized itself,
// players are extracted from the scan by removing all points belonging to the field walls and
// clustering the remaining ones. For each cluster the center of gravity is computed and
// considered as the center of a player." Then (III-B) "for each object detected ... the on-board
// perception system computes heading and velocity information based on the last few
// observations belonging to this object using differentiation" — ObjectDifferentiator.
//
// The static obstacles (wall faces, poles) come in as plain data in the global frame, so this
// library does not depend on the simulator; a caller builds them from its field description.
//
// PlayerExtractor::extract, per scan and robot pose:
//  1. every echo (0 < range <= max_range) becomes a global point, through the mount pose;
//  2. points within static_tolerance of a static segment or circle are dropped;
//  3. the rest are clustered in beam order: a new cluster starts where consecutive kept points
//     are more than cluster_gap apart;
//  4. clusters with fewer than min_points points or wider than max_width are dropped (width: the
//     largest distance between two points of the cluster);
//  5. the centre of gravity of the points is pushed back by centre_offset along the line of sight
//     from the laser: the laser sees only the near face of a robot, whose centre lies about half
//     a robot depth behind it. For a cluster whose centre of gravity lies in the goalkeeper area,
//     the goalkeeper offset replaces this (see GoalkeeperArea).
// Positions are reported in the robot frame (model::PlayerPercept), width as in step 4.
#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "csf/model/geometry.hpp"
#include "csf/model/sensors.hpp"
#include "csf/model/tracked_object.hpp"
#include "csf/time.hpp"

namespace csf::perception {

/// A wall face, global frame.
struct StaticSegment {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
};

/// A pole, global frame.
struct StaticCircle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

/// Where the opponent goalkeeper stands, and which way its goal is.
///
/// The paper's sentence (III-A): "At least for some players this error can be reduced, e.g., by
/// assuming that the opponent goalkeeper is usually oriented parallel to the goal line, adding a
/// constant offset to the center of gravity generally reduces the position error for the
/// opponent goalie" (footnote 4: the offset depends on the goalie's shape and is adjusted before a
/// game). Our reading: "parallel to the goal line" is the goalkeeper's *orientation* (it drives
/// along its line), so the laser sees the face it turns to the field and its centre is a constant
/// vector away from the centre of gravity of that face, fixed in the goal's frame — independent
/// of where the observer stands. The offset is therefore a constant 2-D vector in the goal frame:
/// `into_goal` perpendicular to the goal line towards the goal (the main part: half the goalie's
/// depth), `along_line` parallel to the goal line (to the left when looking into the goal; 0 for
/// a symmetric goalie). It is added instead of the line-of-sight centre_offset.
struct GoalkeeperArea {
  // Axis-aligned rectangle, global frame; a cluster whose centre of gravity lies inside (edges
  // included) is taken for the opponent goalkeeper.
  double x_min = 0.0, y_min = 0.0, x_max = 0.0, y_max = 0.0;
  double goal_direction =
      0.0;                  // rad, global direction from the field into the goal (0: goal at +x)
  double into_goal = 0.21;  // m (assumed: half of a 0.42 m wide goalie seen broadside)
  double along_line = 0.0;  // m

  bool contains(const Eigen::Vector2d& p) const {
    return p.x() >= x_min && p.x() <= x_max && p.y() >= y_min && p.y() <= y_max;
  }
  /// The goalkeeper offset in the global frame.
  Eigen::Vector2d offset() const;
};

struct PlayerExtractionConfig {
  // A point this close to a wall face or pole surface belongs to it (assumed 8 cm: several σ of
  // the 1 cm laser plus the error of the pose from self-localization). Robots closer than this
  // to a wall lose those points.
  double static_tolerance = 0.08;  // m
  // Consecutive kept points farther apart than this start a new cluster (assumed 15 cm: at 8 m a
  // 0.5° beam step is 7 cm on a face seen head-on; two robots are never this close).
  double cluster_gap = 0.15;  // m
  // Clusters with fewer points are noise (assumed 3).
  int min_points = 3;
  // Clusters wider than this are not a robot (assumed 0.8 m: more than the 0.63 m diagonal of a
  // 2000 cm² square footprint).
  double max_width = 0.8;  // m
  // The centre of gravity is pushed back this far along the line of sight (assumed 0.2 m: half a
  // robot depth; the simulated robots are 0.45 × 0.42 m).
  double centre_offset = 0.2;  // m
  // The opponent goalkeeper's area and offset; none: no goalkeeper rule.
  std::optional<GoalkeeperArea> goalkeeper;

  /// Keys are "player_extraction.<key>" (goalkeeper: "player_extraction.goalkeeper.<key>").
  void validate() const;
};

class PlayerExtractor {
 public:
  /// Throws csf::Error(config_invalid) for a bad config or a circle with a negative or
  /// non-finite radius.
  PlayerExtractor(std::vector<StaticSegment> segments, std::vector<StaticCircle> circles,
                  PlayerExtractionConfig config = {});

  /// The players in the scan of a robot at robot_pose (global), in the robot frame.
  model::PlayerPercepts extract(const model::LaserScan& scan,
                                const model::Pose2D& robot_pose) const;
  /// The same, in the global frame (percept positions are then global).
  std::vector<model::PlayerPercept> extract_global(const model::LaserScan& scan,
                                                   const model::Pose2D& robot_pose) const;

  /// Whether a global point lies within static_tolerance of a static obstacle.
  bool is_static(const Eigen::Vector2d& p) const;
  const PlayerExtractionConfig& config() const { return config_; }

 private:
  // A uniform grid over the static obstacles, grown by static_tolerance: each cell lists the
  // obstacles that can come within the tolerance of a point in it, so is_static tests those
  // only (a scan has hundreds of points and a field dozens of walls). Points off the grid are
  // farther than the tolerance from everything.
  struct CellIndex {
    double x_min = 0.0, y_min = 0.0, cell = 1.0;
    int columns = 0, rows = 0;
    std::vector<std::uint32_t> first;      // per cell, into `obstacles`; one more at the end
    std::vector<std::uint32_t> obstacles;  // < segments_.size(): a segment, else a circle
  };
  void build_index();

  std::vector<StaticSegment> segments_;
  std::vector<StaticCircle> circles_;
  PlayerExtractionConfig config_;
  CellIndex index_;
};

struct ObjectDifferentiatorConfig {
  // Observations kept per object; the fit uses all of them (assumed 5: half a second at 10 Hz).
  int history = 5;
  // An observation is associated with the nearest object of the previous frame within this
  // distance (assumed 0.5 m: a robot at 2 m/s moves 0.2 m in a 100 ms cycle, plus extraction
  // error); the others start new objects. Objects not seen in a frame are dropped.
  double gate_distance = 0.5;  // m
  // Below this fitted speed the heading is unknown (assumed 0.1 m/s: the direction of a 1 cm
  // position jitter over a short fit is meaningless).
  double heading_min_speed = 0.1;  // m/s

  /// Keys are "player_extraction.differentiation.<key>".
  void validate() const;
};

/// One object with its differentiated motion.
struct DifferentiatedObject {
  std::uint32_t id = 0;  // unique for the differentiator's lifetime
  TimePoint stamp{};
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m, global: the latest observation
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s, global, least-squares slope
  double speed = 0.0;                                  // m/s, |velocity|
  std::optional<double> heading;                       // rad, atan2(velocity) if fast enough
  std::optional<double> turn_rate;                     // rad/s, from the last two headings
  int observations = 0;                                // in the fit (1: velocity 0)

  /// State (x, y, θ, v, ω); unknown heading or turn rate are 0. Covariance: identity.
  model::TrackedObject to_tracked_object() const;
};

/// Heading and velocities of each extracted object by differentiation over its last few
/// observations (paper III-B): velocity from a least-squares line through x(t) and y(t),
/// heading = atan2 of that velocity, turn rate = difference of consecutive headings over time.
class ObjectDifferentiator {
 public:
  explicit ObjectDifferentiator(const ObjectDifferentiatorConfig& config = {});

  /// One frame of global observations at time t, in time order (an earlier or equal t than the
  /// last frame is ignored and returns {}). Returns one estimate per observation, in order.
  std::vector<DifferentiatedObject> update(const std::vector<Eigen::Vector2d>& positions,
                                           TimePoint t);
  std::size_t size() const { return objects_.size(); }
  const ObjectDifferentiatorConfig& config() const { return config_; }

 private:
  struct Sample {
    double t;
    Eigen::Vector2d p;
  };
  struct Object {
    std::uint32_t id;
    std::deque<Sample> samples;
    std::optional<double> heading;
    double heading_t = 0.0;
  };
  DifferentiatedObject estimate(Object& o, TimePoint t) const;

  ObjectDifferentiatorConfig config_;
  std::vector<Object> objects_;
  std::uint32_t next_id_ = 1;
  std::optional<TimePoint> last_;
};

}  // namespace csf::perception
