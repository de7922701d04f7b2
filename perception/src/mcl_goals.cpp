// Monte-Carlo localization: the camera's goal sightings, which tell the field's two ends apart
// (the laser sees a pose and its point mirror alike; see mcl.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "csf/perception/mcl.hpp"

namespace csf::perception {
namespace {

// log(Σ exp(v_k)) of a non-empty range, shifted by its maximum.
double log_sum_exp(const std::vector<double>& v) {
  const double best = *std::max_element(v.begin(), v.end());
  if (!std::isfinite(best)) return best;
  double sum = 0.0;
  for (const double x : v) sum += std::exp(x - best);
  return best + std::log(sum);
}

}  // namespace

void MonteCarloLocalizer::correct_goals(const model::GoalPercept& percept) {
  if (!config_.goals || percept.goals.empty()) return;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const MclGoals& goals = *config_.goals;
  struct Term {
    Eigen::Vector2d centre;
    double bearing, inv_var, log_peak;  // log of (1 − outlier) · N(0; 0, σ²)
  };
  const double floor = config_.goal_outlier / kTwoPi;
  const double log_floor = floor > 0.0 ? std::log(floor) : 0.0;
  std::vector<Term> terms;
  terms.reserve(percept.goals.size());
  for (const auto& g : percept.goals) {
    // A sighting with a bearing or variance that is not a number says nothing: skipped.
    if (!std::isfinite(g.bearing) || !std::isfinite(g.bearing_variance) ||
        g.bearing_variance < 0.0) {
      continue;
    }
    const double var = g.bearing_variance + config_.goal_sigma * config_.goal_sigma;
    const Eigen::Vector2d& centre =
        g.colour == model::GoalColour::yellow ? goals.yellow : goals.blue;
    terms.push_back({centre, g.bearing, 1.0 / var,
                     std::log((1.0 - config_.goal_outlier) / std::sqrt(kTwoPi * var))});
  }
  if (terms.empty()) return;

  // log p(β | x) of one pose: the product over the sightings of the Gaussian–uniform mixture, in
  // logs (with goal_outlier = 0 the Gaussian alone may underflow).
  const auto log_likelihood = [&](const model::Pose2D& x) {
    double sum = 0.0;
    for (const auto& t : terms) {
      const double expected = std::atan2(t.centre.y() - x.y, t.centre.x() - x.x) - x.theta;
      const double d = model::normalize_angle(t.bearing - expected);
      const double log_gauss = t.log_peak - 0.5 * d * d * t.inv_var;
      sum += floor > 0.0 ? std::max(log_gauss, log_floor) +
                               std::log1p(std::exp(-std::abs(log_gauss - log_floor)))
                         : log_gauss;
    }
    return sum;
  };
  // The point mirror about the goals' midpoint, which the laser cannot tell from x.
  const Eigen::Vector2d twice_centre = goals.yellow + goals.blue;
  const auto mirrored = [&](const model::Pose2D& x) {
    return model::Pose2D{twice_centre.x() - x.x, twice_centre.y() - x.y,
                         model::normalize_angle(x.theta + std::numbers::pi)};
  };

  // Prior-weighted (log) likelihoods of the cloud as is and mirrored.
  const std::size_t count = particles_.size();
  log_likelihood_.resize(count);
  mirror_log_likelihood_.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double log_prior = std::log(particles_[k].weight);
    log_likelihood_[k] = log_prior + log_likelihood(particles_[k].pose);
    mirror_log_likelihood_[k] = log_prior + log_likelihood(mirrored(particles_[k].pose));
  }
  const double as_is = log_sum_exp(log_likelihood_);
  const double flipped = log_sum_exp(mirror_log_likelihood_);
  if (!std::isfinite(as_is) && !std::isfinite(flipped)) return;  // nothing to compare or weigh

  // CUSUM of the evidence that the whole cloud is mirrored; past the threshold it is.
  const double evidence = std::isfinite(as_is) ? flipped - as_is : config_.goal_flip_evidence;
  mirror_evidence_ = std::max(0.0, mirror_evidence_ + evidence);
  if (mirror_evidence_ > config_.goal_flip_evidence) {
    for (auto& p : particles_) p.pose = mirrored(p.pose);
    log_likelihood_.swap(mirror_log_likelihood_);
    mirror_evidence_ = 0.0;
    ++mirror_flips_;
  }

  // Posterior ∝ prior · likelihood, shifted by the maximum.
  const double best = *std::max_element(log_likelihood_.begin(), log_likelihood_.end());
  double total = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    particles_[k].weight = std::exp(log_likelihood_[k] - best);
    total += particles_[k].weight;
  }
  for (auto& p : particles_) p.weight /= total;
  estimate_.reset();

  // The scan's resampling rule without the injection (the goals do not feed w_slow / w_fast) and
  // only on the tracking set: a global start's set is thinned by the laser first.
  if (count == static_cast<std::size_t>(config_.particles) &&
      effective_sample_size() < config_.resample_threshold * static_cast<double>(count)) {
    resample(0.0);
  }
}

model::SelfLocalization MonteCarloLocalizer::update(const model::Odometry& odometry,
                                                    const model::LaserScan& scan,
                                                    const model::GoalPercept& goals) {
  predict(odometry);
  correct_goals(goals);
  correct(scan);
  return estimate();
}

}  // namespace csf::perception
