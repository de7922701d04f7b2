// Monte-Carlo localization: odometry motion model, likelihood-field measurement update,
// low-variance resampling with Augmented-MCL injection, and the best-cluster estimate.
#include "csf/perception/mcl.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_map>
#include <utility>

#include <csf/error.hpp>

#include "checks.hpp"

namespace csf::perception {
namespace {

constexpr double kPi = std::numbers::pi;
using model::normalize_angle;
using model::Pose2D;

void check_region(const detail::Checks& c, const char* key, const MclRegion& r) {
  const bool finite = std::isfinite(r.x_min) && std::isfinite(r.x_max) && std::isfinite(r.y_min) &&
                      std::isfinite(r.y_max);
  c.require(finite && r.x_max > r.x_min, fmt::format("{}.x_max", key), r.x_max,
            fmt::format("finite and greater than {}.x_min = {}", key, r.x_min));
  c.require(r.y_max > r.y_min, fmt::format("{}.y_max", key), r.y_max,
            fmt::format("finite and greater than {}.y_min = {}", key, r.y_min));
}

// Weighted mean and covariance of the particles within the cluster window around `centre`.
struct Cluster {
  Pose2D mean;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double weight = 0.0;
};

bool in_window(const Pose2D& p, const Pose2D& centre, double radius, double angle) {
  const double dx = p.x - centre.x, dy = p.y - centre.y;
  return dx * dx + dy * dy <= radius * radius &&
         std::abs(normalize_angle(p.theta - centre.theta)) <= angle;
}

Cluster gather(const std::vector<Particle>& particles, const Pose2D& centre, double radius,
               double angle) {
  Cluster out;
  double sx = 0, sy = 0, st = 0;  // θ as offsets from the centre: no wrap inside the window
  for (const auto& p : particles) {
    if (!in_window(p.pose, centre, radius, angle)) continue;
    out.weight += p.weight;
    sx += p.weight * p.pose.x;
    sy += p.weight * p.pose.y;
    st += p.weight * normalize_angle(p.pose.theta - centre.theta);
  }
  if (out.weight <= 0.0) {
    out.mean = centre;
    return out;
  }
  out.mean = {sx / out.weight, sy / out.weight, normalize_angle(centre.theta + st / out.weight)};
  for (const auto& p : particles) {
    if (!in_window(p.pose, centre, radius, angle)) continue;
    const Eigen::Vector3d d(p.pose.x - out.mean.x, p.pose.y - out.mean.y,
                            normalize_angle(p.pose.theta - out.mean.theta));
    out.covariance += p.weight * d * d.transpose();
  }
  out.covariance /= out.weight;
  return out;
}

}  // namespace

void MclConfig::validate() const {
  const detail::Checks c("mcl");
  c.require(particles >= 10 && particles <= 1000000, "particles", particles, "in [10, 1000000]");
  c.require(global_particles >= particles && global_particles <= 10000000, "global_particles",
            global_particles, fmt::format("in [mcl.particles = {}, 10000000]", particles));
  c.require(beams >= 1 && beams <= 10000, "beams", beams, "in [1, 10000]");
  c.non_negative("alpha_trans_per_trans", alpha_trans_per_trans);
  c.non_negative("alpha_trans_per_rot", alpha_trans_per_rot);
  c.non_negative("alpha_rot_per_rot", alpha_rot_per_rot);
  c.non_negative("alpha_rot_per_trans", alpha_rot_per_trans);
  c.non_negative("min_trans_sigma", min_trans_sigma);
  c.non_negative("min_rot_sigma", min_rot_sigma);
  c.require(resample_threshold >= 0.0 && resample_threshold <= 1.0, "resample_threshold",
            resample_threshold, "in [0, 1]");
  c.require(alpha_slow >= 0.0 && alpha_slow < 1.0, "alpha_slow", alpha_slow, "in [0, 1)");
  c.require(alpha_fast > alpha_slow && alpha_fast <= 1.0, "alpha_fast", alpha_fast,
            fmt::format("in (mcl.alpha_slow = {}, 1]", alpha_slow));
  c.require(injection_ratio > 0.0 && injection_ratio <= 1.0, "injection_ratio", injection_ratio,
            "in (0, 1]");
  c.require(max_random_share >= 0.0 && max_random_share <= 1.0, "max_random_share",
            max_random_share, "in [0, 1]");
  c.require(beam_exponent > 0.0 && beam_exponent <= 1.0, "beam_exponent", beam_exponent,
            "in (0, 1]");
  c.non_negative("min_range", min_range);
  c.require(min_beams >= 1, "min_beams", min_beams, ">= 1");
  c.non_negative("occlusion_range", occlusion_range);
  check_region(c, "region", region);
  if (goals) {
    const bool finite = goals->yellow.allFinite() && goals->blue.allFinite();
    c.require(finite && goals->yellow != goals->blue, "goals.blue.x", goals->blue.x(),
              fmt::format("finite, and the goals apart (mcl.goals.yellow = ({}, {}), "
                          "mcl.goals.blue = ({}, {}))",
                          goals->yellow.x(), goals->yellow.y(), goals->blue.x(), goals->blue.y()));
  }
  c.positive("goal_sigma", goal_sigma);
  c.require(goal_outlier >= 0.0 && goal_outlier < 1.0, "goal_outlier", goal_outlier, "in [0, 1)");
  c.positive("goal_flip_evidence", goal_flip_evidence);
  if (recovery_region) check_region(c, "recovery_region", *recovery_region);
  c.positive("cluster_cell", cluster_cell);
  c.positive("cluster_radius", cluster_radius);
  c.require(std::isfinite(cluster_angle) && cluster_angle > 0.0 && cluster_angle <= kPi,
            "cluster_angle", cluster_angle, "in (0, π]");
  c.require(localized_weight > 0.0 && localized_weight <= 1.0, "localized_weight", localized_weight,
            "in (0, 1]");
  c.positive("localized_sigma_xy", localized_sigma_xy);
  c.positive("localized_sigma_theta", localized_sigma_theta);
}

MonteCarloLocalizer::MonteCarloLocalizer(std::shared_ptr<const LikelihoodField> map,
                                         MclConfig config, std::uint64_t seed)
    : map_(std::move(map)), config_(std::move(config)), engine_(seed) {
  config_.validate();
  if (!map_) throw Error(ErrorCode::config_invalid, "mcl: the likelihood field (map) is missing");
  reset_global();
}

double MonteCarloLocalizer::uniform() {
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double MonteCarloLocalizer::gaussian() {
  const double u1 = 1.0 - uniform(), u2 = uniform();  // u1 in (0, 1]
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

Pose2D MonteCarloLocalizer::random_pose(const MclRegion& r) {
  const double x = r.x_min + (r.x_max - r.x_min) * uniform();
  const double y = r.y_min + (r.y_max - r.y_min) * uniform();
  return {x, y, normalize_angle(-kPi + 2.0 * kPi * uniform())};
}

void MonteCarloLocalizer::reset_global() {
  reset_global(config_.region);
}

void MonteCarloLocalizer::reset_global(const MclRegion& region) {
  const detail::Checks c("mcl");
  check_region(c, "region", region);
  const auto n = static_cast<std::size_t>(config_.global_particles);
  particles_.assign(n, Particle{{}, 1.0 / static_cast<double>(n)});
  for (auto& p : particles_) p.pose = random_pose(region);
  w_slow_ = w_fast_ = 0.0;
  last_injected_ = 0;
  lost_ = false;
  mirror_evidence_ = 0.0;
  estimate_.reset();
}

void MonteCarloLocalizer::reset_at(const Pose2D& pose, double sigma_xy, double sigma_theta) {
  const detail::Checks c("mcl");
  c.non_negative("reset_at.sigma_xy", sigma_xy);
  c.non_negative("reset_at.sigma_theta", sigma_theta);
  const auto n = static_cast<std::size_t>(config_.particles);
  particles_.assign(n, Particle{{}, 1.0 / static_cast<double>(n)});
  for (auto& p : particles_) {
    const double x = pose.x + sigma_xy * gaussian();
    const double y = pose.y + sigma_xy * gaussian();
    p.pose = {x, y, normalize_angle(pose.theta + sigma_theta * gaussian())};
  }
  w_slow_ = w_fast_ = 0.0;
  last_injected_ = 0;
  lost_ = false;
  mirror_evidence_ = 0.0;
  estimate_.reset();
}

void MonteCarloLocalizer::set_particles(std::vector<Particle> particles) {
  double total = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double w = particles[i].weight;
    if (!(std::isfinite(w) && w >= 0.0)) {
      throw Error(
          ErrorCode::config_invalid,
          fmt::format("mcl: particle {} has weight {}; weights must be finite and >= 0", i, w));
    }
    total += w;
  }
  if (particles.empty() || !(total > 0.0)) {
    throw Error(ErrorCode::config_invalid,
                "mcl: a particle set needs a particle of positive weight");
  }
  for (auto& p : particles) p.weight /= total;
  particles_ = std::move(particles);
  w_slow_ = w_fast_ = 0.0;
  last_injected_ = 0;
  lost_ = false;
  mirror_evidence_ = 0.0;
  estimate_.reset();
}

void MonteCarloLocalizer::predict(const model::Odometry& odometry) {
  const Pose2D now = odometry.pose;
  estimate_.reset();
  if (!last_odometry_) {
    last_odometry_ = now;
    return;
  }
  const Pose2D& before = *last_odometry_;
  // The motion in the robot's frame at the previous reading.
  const Eigen::Vector2d d = before.to_local(now.position());
  const double turn = normalize_angle(now.theta - before.theta);
  last_odometry_ = now;
  const double dist = d.norm(), rot = std::abs(turn);
  const double sigma_t = config_.alpha_trans_per_trans * dist + config_.alpha_trans_per_rot * rot +
                         config_.min_trans_sigma;
  const double sigma_r =
      config_.alpha_rot_per_rot * rot + config_.alpha_rot_per_trans * dist + config_.min_rot_sigma;
  for (auto& p : particles_) {
    const Pose2D step{d.x() + sigma_t * gaussian(), d.y() + sigma_t * gaussian(),
                      turn + sigma_r * gaussian()};
    p.pose = p.pose * step;
    p.pose.theta = normalize_angle(p.pose.theta);
  }
}

void MonteCarloLocalizer::correct(const model::LaserScan& scan) {
  stamp_ = scan.stamp;
  // The beams to use: every k-th, starting at an offset that rotates from scan to scan so that
  // over a few scans every beam (and every thin pole) gets its turn. End points in the robot
  // frame, through the mount.
  const auto n = static_cast<int>(scan.ranges.size());
  if (n == 0) return;
  const int step = std::max(1, n / config_.beams);
  const int offset = static_cast<int>(scans_++ % static_cast<std::uint64_t>(step));
  // End points in the robot frame, those at least occlusion_range away first: only they enter
  // the average of Augmented MCL (MclConfig::occlusion_range).
  // Member buffers: this runs every cycle, no allocation once they have grown.
  std::vector<Eigen::Vector2d>& ends = ends_;
  std::vector<Eigen::Vector2d>& near_ends = near_ends_;
  ends.clear();
  near_ends.clear();
  for (int i = offset; i < n && static_cast<int>(ends.size() + near_ends.size()) < config_.beams;
       i += step) {
    const double r = scan.ranges[static_cast<std::size_t>(i)];
    if (!(std::isfinite(r) && r > 0.0 && r < scan.max_range)) continue;  // no echo
    if (r < config_.min_range) continue;  // most likely a robot touching this one
    const double a = scan.angle_min + scan.angle_increment * i;
    const Pose2D end = scan.mount * Pose2D{r * std::cos(a), r * std::sin(a), 0.0};
    (r < config_.occlusion_range ? near_ends : ends).emplace_back(end.x, end.y);
  }
  const std::size_t far = ends.size();
  ends.insert(ends.end(), near_ends.begin(), near_ends.end());
  // Too little of the field in view (robots all around): the scan would decide nothing but could
  // still trigger an injection; odometry carries the cloud until the view clears.
  if (ends.empty() || static_cast<int>(ends.size()) < config_.min_beams) return;

  // log p(z | x) per particle: the beams' log-likelihoods summed; and the prior-weighted average
  // of each particle's mean likelihood over its far beams, for Augmented MCL.
  const std::size_t count = particles_.size();
  log_likelihood_.resize(count);
  const LikelihoodField& field = *map_;
  const std::size_t beams = ends.size();
  double w_avg = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    const Pose2D& x = particles_[k].pose;
    const double c = std::cos(x.theta), s = std::sin(x.theta);
    double log_sum = 0.0, far_sum = 0.0;
    for (std::size_t b = 0; b < beams; ++b) {
      const auto& e = ends[b];
      const double d = field.distance(x.x + c * e.x() - s * e.y(), x.y + s * e.x() + c * e.y());
      log_sum += field.log_likelihood_of_distance(d);
      if (b < far) far_sum += field.tabled_likelihood_of_distance(d);
    }
    log_likelihood_[k] = log_sum;
    if (far > 0) w_avg += particles_[k].weight * far_sum / static_cast<double>(far);
  }

  // Posterior weights ∝ prior · likelihood (in logs, shifted by the maximum against underflow).
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < count; ++k) {
    log_likelihood_[k] =
        config_.beam_exponent * log_likelihood_[k] + std::log(particles_[k].weight);
    best = std::max(best, log_likelihood_[k]);
  }
  double total = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    particles_[k].weight = std::exp(log_likelihood_[k] - best);
    total += particles_[k].weight;
  }
  for (auto& p : particles_) p.weight /= total;

  if (far == 0) {
    // No far beam: nothing to judge the fit by, and no random particles (below).
  } else if (w_slow_ <= 0.0) {
    w_slow_ = w_fast_ = w_avg;
  } else {
    w_slow_ += config_.alpha_slow * (w_avg - w_slow_);
    w_fast_ += config_.alpha_fast * (w_avg - w_fast_);
  }
  double random_share = 0.0;
  if (config_.alpha_slow > 0.0 && w_slow_ > 0.0 && far > 0) {
    random_share = std::clamp(1.0 - w_fast_ / (config_.injection_ratio * w_slow_), 0.0,
                              config_.max_random_share);
  }
  last_injected_ = 0;
  lost_ = random_share > 0.0;
  // The estimate from the posterior, before resampling adds random particles (which carry no
  // measurement yet and would thin out the best cluster).
  estimate_ = compute_estimate();
  const bool shrink = count != static_cast<std::size_t>(config_.particles);
  const bool inject = random_share * config_.particles >= 1.0;
  if (shrink || inject ||
      effective_sample_size() < config_.resample_threshold * static_cast<double>(count)) {
    resample(random_share);
  }
}

// Low-variance resampling (PR table 4.4): (1 − share) · particles drawn from the posterior, and
// share · global_particles random poses over the recovery region. The random ones are as dense
// as a global start (one cycle's worth), since a displaced robot may be anywhere; at the next
// resampling the set shrinks back to `particles`.
void MonteCarloLocalizer::resample(double random_share) {
  const auto draw = [this](double expected) {  // a count with the right expectation
    return static_cast<std::size_t>(std::floor(expected + uniform()));
  };
  const auto tracking = static_cast<std::size_t>(config_.particles);
  const std::size_t drawn =
      tracking - std::min(tracking, draw(random_share * static_cast<double>(tracking)));
  const std::size_t random = draw(random_share * config_.global_particles);
  const std::size_t m = drawn + random;
  scratch_.clear();
  scratch_.reserve(m);
  // The random particles together carry the random share of the prior weight (each drawn one
  // (1 − share)/drawn): the set stays a sample of the mixture PR's algorithm draws from, however
  // many random ones there are, so they do not dilute the average likelihood w_avg of the next
  // update (which would keep w_fast low and the injection going).
  const double share = drawn == 0 ? 1.0 : random == 0 ? 0.0 : random_share;
  const double w = drawn > 0 ? (1.0 - share) / static_cast<double>(drawn) : 0.0;
  const double w_random = random > 0 ? share / static_cast<double>(random) : 0.0;
  if (drawn > 0) {
    const double spacing = 1.0 / static_cast<double>(drawn);
    const double r = uniform() * spacing;
    double c = particles_[0].weight;
    std::size_t i = 0;
    for (std::size_t k = 0; k < drawn; ++k) {
      const double u = r + static_cast<double>(k) * spacing;
      while (u > c && i + 1 < particles_.size()) c += particles_[++i].weight;
      scratch_.push_back({particles_[i].pose, w});
    }
  }
  const MclRegion& region = config_.recovery_region ? *config_.recovery_region : config_.region;
  for (std::size_t k = 0; k < random; ++k) scratch_.push_back({random_pose(region), w_random});
  particles_.swap(scratch_);
  last_injected_ = static_cast<int>(random);
  ++resamplings_;
}

double MonteCarloLocalizer::effective_sample_size() const {
  double sum = 0.0;
  for (const auto& p : particles_) sum += p.weight * p.weight;
  return sum > 0.0 ? 1.0 / sum : 0.0;
}

model::SelfLocalization MonteCarloLocalizer::update(const model::Odometry& odometry,
                                                    const model::LaserScan& scan) {
  predict(odometry);
  correct(scan);
  return estimate();
}

model::SelfLocalization MonteCarloLocalizer::estimate() const {
  return estimate_ ? *estimate_ : compute_estimate();
}

model::SelfLocalization MonteCarloLocalizer::compute_estimate() const {
  // The heaviest bins seed the clusters: a cluster that straddles bin edges is spread over
  // several bins, so the few heaviest are tried and the heaviest resulting cluster is taken.
  const double cell = config_.cluster_cell, angle = config_.cluster_angle;
  const auto key = [&](const Pose2D& p) {
    const auto ix = static_cast<std::int64_t>(std::floor(p.x / cell));
    const auto iy = static_cast<std::int64_t>(std::floor(p.y / cell));
    const auto it = static_cast<std::int64_t>(std::floor((p.theta + kPi) / angle));
    return ((ix + (1 << 20)) << 40) ^ ((iy + (1 << 20)) << 16) ^ it;
  };
  struct Bin {
    double weight = 0.0;
    std::size_t first = 0;  // the bin's first particle: its seed, and a deterministic order
  };
  std::unordered_map<std::int64_t, Bin> bins;
  bins.reserve(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    auto [it, fresh] = bins.try_emplace(key(particles_[i].pose), Bin{0.0, i});
    it->second.weight += particles_[i].weight;
  }
  std::vector<Bin> order;
  order.reserve(bins.size());
  for (const auto& [k, b] : bins) order.push_back(b);
  const std::size_t tries = std::min<std::size_t>(5, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(tries), order.end(),
                    [](const Bin& a, const Bin& b) {
                      return a.weight != b.weight ? a.weight > b.weight : a.first < b.first;
                    });
  model::SelfLocalization out;
  out.stamp = stamp_;
  if (tries == 0) return out;
  Cluster cluster;
  cluster.weight = -1.0;
  for (std::size_t t = 0; t < tries; ++t) {
    // Mean shift from the seed particle over the cluster window.
    Cluster c = gather(particles_, particles_[order[t].first].pose, config_.cluster_radius, angle);
    for (int i = 0; i < 3; ++i) c = gather(particles_, c.mean, config_.cluster_radius, angle);
    if (c.weight > cluster.weight + 1e-12) cluster = c;
  }
  out.pose = cluster.mean;
  // A floor keeps the covariance positive definite when the cluster is one repeated particle.
  out.covariance = cluster.covariance + Eigen::Matrix3d::Identity() * 1e-8;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> xy(out.covariance.topLeftCorner<2, 2>());
  const double sigma_xy = std::sqrt(std::max(0.0, xy.eigenvalues()(1)));
  const double sigma_theta = std::sqrt(out.covariance(2, 2));
  out.localized = !lost_ && cluster.weight >= config_.localized_weight &&
                  sigma_xy <= config_.localized_sigma_xy &&
                  sigma_theta <= config_.localized_sigma_theta;
  out.quality = effective_sample_size() / static_cast<double>(particles_.size());
  return out;
}

}  // namespace csf::perception
