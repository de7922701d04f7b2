#pragma once
// Monte-Carlo localization (paper III-A: "In anticipation of further rule changes leading to a
// reduction of the number of field poles the monte-carlo-localization technique [Thrun et al.,
// Robust Monte Carlo localization for mobile robots] was adopted as a localization method which
// will still be applicable, even if the number of poles will be cut in half."). The paper gives
// no details; this is the textbook filter of Thrun, Burgard, Fox, Probabilistic Robotics (2005),
// "PR" below, and every figure is assumed unless said otherwise.
//
// A particle filter over the pose (x, y, θ) in the global frame:
//  - motion update from two consecutive odometry poses: their relative motion in the robot frame
//    (forward d_x, sideways d_y, turn d_θ) is applied to every particle with Gaussian noise whose
//    standard deviation grows with the translation and the rotation (PR 5.4's odometry model in
//    its "relative pose" form, which stays well defined for turns on the spot and reversing):
//      σ_trans = a_tt·|d| + a_tr·|d_θ| + σ_trans_min,  σ_rot = a_rr·|d_θ| + a_rt·|d| + σ_rot_min;
//  - measurement update with a subsample of the scan's beams (every k-th, the first one rotating
//    from scan to scan) through the scan's mount, each scored by the likelihood field
//    (likelihood_field.hpp); the log-likelihoods are summed per particle (product of beams);
//  - low-variance resampling (PR table 4.4) when the effective sample size 1/Σw² drops below
//    resample_threshold·count, or whenever random particles are due;
//  - Augmented MCL (PR table 8.3): short- and long-term averages w_fast, w_slow of the
//    measurement likelihood; at a resampling, each new particle is a random one (uniform over the
//    recovery region) with probability max(0, 1 − w_fast/(injection_ratio·w_slow)), at most
//    max_random_share (and that share of global_particles is added at random: a displaced robot
//    needs the density of a global start):
//    after the robot is displaced the likelihood collapses, w_fast falls below w_slow and fresh
//    hypotheses are injected. The averaged likelihood is the particle's *mean beam likelihood*,
//    not the product over beams (an assumed variant): the product over 30 beams spans dozens of
//    orders of magnitude, which makes the ratio an on/off switch, and a few beams on a robot in
//    front of the laser would collapse it; the mean drops by about the share of beams that no
//    longer fit the map;
//  - global initialisation uniform over a region (the field, or a region such as the own half at
//    kick-off) with global_particles particles, reduced to `particles` at the first resampling
//    (more particles are needed to find the pose than to track it, PR 8.3.2).
//
// The estimate is the weighted mean of the best cluster, not of the whole cloud: particles are
// binned (cluster_cell in x, y and cluster_angle in θ), the heaviest bin seeds a mean shift over
// the particles within cluster_radius / cluster_angle of the mean (3 iterations); its weighted
// mean and covariance are the pose and covariance. `localized` says that cluster holds at least
// localized_weight of the weight and is tight (position σ ≤ localized_sigma_xy, heading σ ≤
// localized_sigma_theta), and that the filter does not suspect itself lost (random particles
// due, see above); `quality` is the effective sample size over the particle count.
//
// Symmetry. The field is point-symmetric for a laser: the goals have the same shape (only their
// colour differs, which the laser cannot see), and so have the walls and the poles. A pose and
// its point mirror (−x, −y, θ + π) see identical scans. From a uniform start over the whole
// field the laser alone can therefore settle on the mirror. Removing poles from the world does not
// help a map that still has them all: the likelihood field scores only where echoes land, and
// every standing pole the robot sees from its true pose lies on a mapped pole seen from the
// mirror pose too (the missing poles are negative information this beam model ignores).
//
// The camera breaks the symmetry (an assumed design, not the paper's): with MclConfig::goals set,
// correct_goals(GoalPercept) multiplies each particle's weight, per sighted goal, by
//   p(β | x) = (1 − goal_outlier) · N(wrap(β − β̂(x)); 0, σ_β² + goal_sigma²) + goal_outlier / 2π,
// β̂(x) the bearing of that colour's goal centre from the particle. From the mirror pose the
// sighted goal's colour lies roughly behind the robot, so the mirror loses a factor of some
// hundreds per sighting; the uniform term bounds what one wrong blob can do (a sighting no
// particle explains leaves the weights nearly as they were). The weights are renormalised and
// the set resampled (low-variance, no injection) when the effective sample size falls below
// resample_threshold · count — but only once the set has been reduced to `particles` (a global
// start's set is first thinned by the laser, since a bearing constrains only a line of poses).
// The goal likelihood does not enter w_slow / w_fast: those compare the laser's fit over time,
// and a goal seen or not from cycle to cycle would make them jump.
//
// Reweighting alone is not enough (measured: the mirror still won 2–4 of 10 whole-field starts):
// the product over 30 beams is so peaked that the first resampling of a global start, or of a
// recovery's random particles, keeps copies of one or two lucky particles, and a goal factor of
// some hundreds cannot outweigh their laser lead; once no particle is left near the true pose,
// no reweighting brings it back. Hence a mirror test: the laser cannot tell x from its point
// mirror m(x) about the goals' midpoint (assumed: the map is point-symmetric about it, as every
// RoboCup field is), so the evidence for "the whole cloud is mirrored" is the goals' alone,
// log(Σ w·p(β | m(x)) / Σ w·p(β | x)) per percept, at most log(peak / floor) ≈ 6.2 for one
// sighting with the defaults. It is accumulated as a CUSUM, S = max(0, S + evidence); when S
// exceeds goal_flip_evidence every particle is replaced by its mirror (weights kept) and S
// restarts at 0. One wrong blob adds at most ≈ 6.2 < 10 and the next right one takes it back.
//
// Deterministic: one seeded std::mt19937_64 with this file's own uniform and Gaussian
// transformations (std distributions differ between standard libraries), particles processed
// in order.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "csf/model/geometry.hpp"
#include "csf/model/localization.hpp"
#include "csf/model/sensors.hpp"
#include "csf/perception/likelihood_field.hpp"

namespace csf::perception {

/// The centres of the goal lines in the global frame (the field's default: yellow at (−4.5, 0),
/// the own goal; blue at (4.5, 0)).
struct MclGoals {
  Eigen::Vector2d yellow{-4.5, 0.0};
  Eigen::Vector2d blue{4.5, 0.0};
};

/// An axis-aligned region of the global frame, [x_min, x_max] × [y_min, y_max].
struct MclRegion {
  double x_min = -4.5, y_min = -2.5, x_max = 4.5, y_max = 2.5;  // the 9 × 5 m field
};

struct MclConfig {
  // Particles while tracking (assumed 500: cheap at 30 beams, see the benchmark) and for a
  // global start (assumed 20000: about one per 0.1 m² × 40° over the own half. Measured: with
  // 5000 the first resampling often kept only a pose one or two pole spacings (0.4 m) off along
  // the side line, which fits the 2002 field's periodic poles almost as well, and the filter
  // stayed there; with 20000, 12 of 12 seeds settled within 2.5 s).
  int particles = 500;
  int global_particles = 20000;
  // Beams per measurement update, spread evenly over the scan (assumed 30: PR's advice to use a
  // subset, since neighbouring beams are not independent).
  int beams = 30;
  // Odometry noise (assumed: about 2.5 × the simulated odometry's 2 % / 5 % slip and its heading
  // drift, so the cloud covers the real error).
  double alpha_trans_per_trans = 0.05;  // m per m
  double alpha_trans_per_rot = 0.02;    // m per rad
  double alpha_rot_per_rot = 0.1;       // rad per rad
  double alpha_rot_per_trans = 0.03;    // rad per m
  // A floor per update, so a stationary cloud keeps its diversity (assumed 5 mm, 0.3°).
  double min_trans_sigma = 0.005;  // m
  double min_rot_sigma = 0.005;    // rad
  // Resample when the effective sample size falls below this share of the count (assumed 0.5,
  // the common choice).
  double resample_threshold = 0.5;
  // Augmented MCL averages (PR table 8.3 requires 0 ≤ α_slow ≪ α_fast; assumed 0.01 and 0.2 at
  // 10 Hz: time constants of 10 s and 0.5 s). alpha_slow = 0 disables the injection.
  double alpha_slow = 0.01;
  double alpha_fast = 0.2;
  // Random particles are due only when w_fast < injection_ratio · w_slow, then with probability
  // 1 − w_fast / (injection_ratio · w_slow) (PR's rule is injection_ratio = 1). Assumed 0.8: a
  // robot close in front of the laser takes some of the beams and lowers the average by about
  // that share, which should not count as being displaced. Measured on the kidnapping test
  // (6 seeds per value): 0.5 let 2 of 6 runs on the 2002 field settle for good on a pose one
  // pole spacing off, whose average is over half the true one; 0.8 recovered in all 6, and the
  // tests with three robots in view saw no false alarm.
  double injection_ratio = 0.8;
  // The injected share is at most this (assumed 0.25: keeps most of a cloud that is only
  // briefly confused, e.g. by a robot close in front of the laser).
  double max_random_share = 0.25;
  // Beams shorter than min_range are left out (assumed 0.4 m: the robot's half length and a
  // little; what is that close is a robot touching this one, or a wall it is pressed against),
  // and a scan with fewer than min_beams usable beams is skipped (assumed 5). Measured: a robot
  // nose to nose with an opponent sees its face at 0.2–0.3 m over most of the scan, the injected
  // random particles include poses with a wall that close, and the estimate jumped 7 m.
  // The scan's log-likelihood is multiplied by this before it weighs the particles (assumed 0.5:
  // "tempering", since the beams are not independent — neighbouring beams see the same surface,
  // and 30 beams carry the information of far fewer). With the full product one scan decides:
  // when a robot hides much of the view, an injected random pose with a wall where the robot's
  // face is wins by a factor of e^20 or more in one update and the tracked cloud is resampled
  // away. Measured in the whole-stack test over seeds 1–8: with 1, 3 of 8 runs lost a robot for
  // seconds (means 0.10–0.19 m); with 0.5, 1.0–1.4 cm in all 8.
  double beam_exponent = 0.5;
  double min_range = 0.4;  // m
  int min_beams = 5;
  // Robots close in front of the laser (an assumed design, measured in the whole-stack test,
  // tests/integration/perception_stack_test.cpp). Their faces take beams the map cannot explain,
  // which lowers the average likelihood though the robot was not displaced, and random poses
  // with walls where the faces are then fit better. So the average of Augmented MCL is taken over
  // the beams ending at least occlusion_range away only (assumed 1 m); with none of those, no
  // random particles are injected. The particles' weights use every beam. Measured over seeds
  // 1–8 (four robots steering by MCL among four opponents that end up pinned at the walls):
  // means 1.0–1.4 cm, max ≤ 6 cm. Averaging every beam (occlusion_range = 0): 3 of 8 runs lost a
  // robot for seconds, one taken 5.4 m away and "localized" there for 35 s. Averaging each
  // particle's best-fitting half of the beams instead held in the stack but hid real errors: a
  // pose 0.8 m off along the 2002 field's periodic poles fitted half the beams and was never
  // left.
  double occlusion_range = 1.0;  // m
  // Where the global start spreads the particles.
  MclRegion region;
  // Where random particles are injected; none: region.
  std::optional<MclRegion> recovery_region;
  // Where the goals are, for correct_goals(); none: goal sightings are ignored and the filter is
  // the laser-only one.
  std::optional<MclGoals> goals;
  // A floor on the bearing's standard deviation, added in variance to each sighting's own
  // (assumed 0.1 rad: a blob's centre is off by a part of the goal's width when a post or a
  // robot hides some of it, and the robot's heading moves during a camera frame).
  double goal_sigma = 0.1;  // rad
  // The share of sightings that are wrong (another colour, a reflection), as a uniform density
  // over the circle (assumed 0.05).
  double goal_outlier = 0.05;
  // The accumulated log-likelihood ratio "mirrored vs as is" at which the cloud is mirrored
  // (assumed 10: about two consistent sightings with the defaults, more than one wrong blob).
  double goal_flip_evidence = 10.0;
  // Clustering of the estimate (assumed: a robot's size, and 30°).
  double cluster_cell = 0.5;    // m
  double cluster_radius = 0.5;  // m
  double cluster_angle = 0.5;   // rad
  // When the estimate counts as localized (assumed).
  double localized_weight = 0.8;
  double localized_sigma_xy = 0.15;    // m
  double localized_sigma_theta = 0.1;  // rad

  /// Keys are "mcl.<key>".
  void validate() const;
};

struct Particle {
  model::Pose2D pose;
  double weight = 0.0;  // normalised: the weights sum to 1
};

class MonteCarloLocalizer {
 public:
  /// Starts globally (reset_global()). Throws csf::Error(config_invalid) for a bad config or a
  /// null map.
  MonteCarloLocalizer(std::shared_ptr<const LikelihoodField> map, MclConfig config,
                      std::uint64_t seed);

  /// global_particles uniform over config.region (or `region`), headings uniform.
  void reset_global();
  void reset_global(const MclRegion& region);
  /// `particles` around a known pose, Gaussian with σ = (sigma_xy, sigma_xy, sigma_theta).
  void reset_at(const model::Pose2D& pose, double sigma_xy, double sigma_theta);

  /// Replaces the particle set (restoring a saved state, or a test's cloud); the weights are
  /// normalised. Throws config_invalid if it is empty, or a weight is negative or not finite, or
  /// all are 0.
  void set_particles(std::vector<Particle> particles);

  /// Motion update by the odometry's motion since the previous call (the first call only
  /// remembers the pose).
  void predict(const model::Odometry& odometry);
  /// Measurement update with the scan, then resampling and injection when due.
  void correct(const model::LaserScan& scan);
  /// Measurement update with the camera's goal sightings (see the symmetry note above), then
  /// low-variance resampling (no injection) when the effective sample size is low and the set
  /// is the tracking one. Does nothing without MclConfig::goals or without sightings. Call it
  /// before correct(scan) in a cycle: the scan's update then starts from these weights and the
  /// estimate covers both (after correct(scan) the set may hold injected particles, which the
  /// goals would weigh but the laser would not yet have).
  void correct_goals(const model::GoalPercept& goals);
  /// predict, correct, estimate: one cycle.
  model::SelfLocalization update(const model::Odometry& odometry, const model::LaserScan& scan);
  /// predict, correct_goals, correct, estimate: one cycle with the camera.
  model::SelfLocalization update(const model::Odometry& odometry, const model::LaserScan& scan,
                                 const model::GoalPercept& goals);

  /// The best cluster's mean and covariance, stamped with the last scan's time: after correct()
  /// the posterior's, before resampling (injected particles are not yet weighed).
  model::SelfLocalization estimate() const;

  const std::vector<Particle>& particles() const { return particles_; }
  double effective_sample_size() const;
  double w_slow() const { return w_slow_; }
  double w_fast() const { return w_fast_; }
  /// Random particles injected at the last resampling, and resamplings so far.
  int last_injected() const { return last_injected_; }
  /// The goals' accumulated evidence that the cloud is mirrored (the CUSUM S, ≥ 0), and how
  /// often the cloud was mirrored because of it.
  double mirror_evidence() const { return mirror_evidence_; }
  std::int64_t mirror_flips() const { return mirror_flips_; }
  std::int64_t resamplings() const { return resamplings_; }
  const MclConfig& config() const { return config_; }
  const LikelihoodField& map() const { return *map_; }

 private:
  double uniform();   // [0, 1)
  double gaussian();  // N(0, 1)
  model::Pose2D random_pose(const MclRegion& region);
  void resample(double random_share);
  model::SelfLocalization compute_estimate() const;

  std::shared_ptr<const LikelihoodField> map_;
  MclConfig config_;
  std::mt19937_64 engine_;
  std::vector<Particle> particles_;
  std::vector<Particle> scratch_;
  std::vector<double> log_likelihood_;
  std::vector<Eigen::Vector2d> ends_, near_ends_;  // correct(): beam end points, far and near
  std::optional<model::Pose2D> last_odometry_;
  TimePoint stamp_{};
  std::optional<model::SelfLocalization> estimate_;  // of the last correct(), before resampling
  double w_slow_ = 0.0, w_fast_ = 0.0;
  int last_injected_ = 0;
  bool lost_ = false;  // the last correct() found w_fast below injection_ratio · w_slow
  std::int64_t resamplings_ = 0;
  double mirror_evidence_ = 0.0;
  std::int64_t mirror_flips_ = 0;
  std::vector<double> mirror_log_likelihood_;
  std::uint64_t scans_ = 0;
};

}  // namespace csf::perception
