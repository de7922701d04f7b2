// Scan lines matched with the a-priori line model: gated association, Gauss-Newton on the
// point-to-line distances, covariance from the normal equations, degenerate (parallel) geometry
// handled in the observable subspace. See line_matching.hpp.
#include "csf/perception/line_matching.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include <csf/error.hpp>

#include "checks.hpp"

namespace csf::perception {
namespace {

const detail::Checks checks("line_matching");

double angle_between_lines(const Eigen::Vector2d& d1, const Eigen::Vector2d& d2) {
  return std::acos(std::min(1.0, std::abs(d1.dot(d2))));  // undirected: [0, π/2]
}

Eigen::Vector2d rotate(const Eigen::Vector2d& v, double c, double s) {
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// The weighted scan points (robot frame) of one line associated with a model line, kept as
// their weight, weighted mean and scatter about the mean: every sum the normal equations need
// of a residual linear in the point follows from these, so a Gauss-Newton round costs one step
// per line instead of one per point, and centring keeps the sums well conditioned.
struct LineMoments {
  int model = -1;
  double weight = 0.0;                                // Σ w
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();     // Σ w p / Σ w
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();  // Σ w (p − mean)(p − mean)ᵀ
  int points = 0;
};

// The moments of points that all have weight w, paired with model line `model`.
template <class Points>
LineMoments moments_of(int model, const Points& points, double w) {
  LineMoments m;
  m.model = model;
  for (const Eigen::Vector2d& p : points) {
    m.weight += w;
    m.mean += w * p;
    ++m.points;
  }
  m.mean /= m.weight;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d d = p - m.mean;
    m.scatter += w * d * d.transpose();
  }
  return m;
}

// The normal equations of the point-to-line residuals at a pose.
struct System {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();  // Σ w J Jᵀ
  Eigen::Vector3d g = Eigen::Vector3d::Zero();  // Σ w J r
  double sum_wr2 = 0.0, sum_w = 0.0;
  int count = 0;
};

}  // namespace

const char* to_string(MatchStatus status) {
  switch (status) {
    case MatchStatus::matched:
      return "matched";
    case MatchStatus::degenerate:
      return "degenerate";
    case MatchStatus::no_lines:
      return "no_lines";
    case MatchStatus::poor_fit:
      return "poor_fit";
  }
  return "unknown";
}

std::string MatchResult::describe() const {
  switch (status) {
    case MatchStatus::matched:
      return fmt::format("matched: {} lines, {} points, rms {:.4f} m", pairs.size(), points, rms);
    case MatchStatus::degenerate:
      return fmt::format(
          "degenerate: {} lines, all parallel to ({:.2f}, {:.2f}); the position along them is "
          "unobservable",
          pairs.size(), unobservable_direction.x(), unobservable_direction.y());
    case MatchStatus::no_lines:
      return "no_lines: no scan line matched a model line";
    case MatchStatus::poor_fit:
      return fmt::format("poor_fit: {} lines, rms {:.4f} m is above line_matching.max_rms",
                         pairs.size(), rms);
  }
  return "unknown";
}

void LineMatchingConfig::validate() const {
  checks.require(std::isfinite(gate_angle) && gate_angle > 0.0 && gate_angle <= 1.5707964,
                 "gate_angle", gate_angle, "in (0, π/2] rad");
  checks.positive("gate_distance", gate_distance);
  checks.non_negative("overlap_margin", overlap_margin);
  checks.require(iterations >= 1, "iterations", iterations, "at least 1");
  checks.positive("convergence", convergence);
  checks.require(
      std::isfinite(parallel_angle) && parallel_angle > 0.0 && parallel_angle < 1.5707963,
      "parallel_angle", parallel_angle, "in (0, π/2) rad");
  checks.positive("min_sigma", min_sigma);
  checks.positive("unobservable_variance", unobservable_variance);
  checks.positive("max_rms", max_rms);
}

LineMatcher::LineMatcher(std::vector<ModelLine> model, const LineMatchingConfig& config)
    : model_(std::move(model)), config_(config) {
  config_.validate();
  for (std::size_t i = 0; i < model_.size(); ++i) {
    const ModelLine& m = model_[i];
    const double len = m.length();
    checks.require(std::isfinite(len) && len > 0.0, fmt::format("model[{}].length", i), len,
                   "a positive finite number of metres");
    const Eigen::Vector2d u = (m.b - m.a) / len;
    const Eigen::Vector2d n(-u.y(), u.x());
    normals_.push_back({n, u, n.dot(m.a), len});
  }
}

std::vector<int> LineMatcher::associate(const std::vector<ExtractedLine>& lines,
                                        const model::Pose2D& pose) const {
  std::vector<int> out(lines.size(), -1);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const ScanLine& l = lines[i].line;
    if (l.length() <= 0.0) continue;
    const Eigen::Vector2d a = (pose * model::Pose2D{l.a.x(), l.a.y(), 0.0}).position();
    const Eigen::Vector2d b = (pose * model::Pose2D{l.b.x(), l.b.y(), 0.0}).position();
    const Eigen::Vector2d mid = (a + b) / 2, dir = (b - a).normalized();
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < normals_.size(); ++k) {
      const Normal& m = normals_[k];
      const double angle = angle_between_lines(dir, m.u);
      const double distance = std::abs(m.n.dot(mid) - m.c);
      if (angle > config_.gate_angle || distance > config_.gate_distance) continue;
      const double sa = m.u.dot(a - model_[k].a), sb = m.u.dot(b - model_[k].a);
      if (std::max(sa, sb) < -config_.overlap_margin ||
          std::min(sa, sb) > m.len + config_.overlap_margin) {
        continue;
      }
      const double cost = angle / config_.gate_angle + distance / config_.gate_distance;
      if (cost < best) best = cost, out[i] = static_cast<int>(k);
    }
  }
  return out;
}

MatchResult LineMatcher::match(const std::vector<ExtractedLine>& lines,
                               const model::Pose2D& predicted) const {
  MatchResult result;
  result.pose = predicted;
  result.covariance = config_.unobservable_variance * Eigen::Matrix3d::Identity();

  // The moments of the associated lines: of their points, or of their end points if they have
  // none.
  auto moments_of_lines = [&](const std::vector<int>& association) {
    std::vector<LineMoments> out;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const int k = association[i];
      if (k < 0) continue;
      const ExtractedLine& e = lines[i];
      if (!e.points.empty()) {
        out.push_back(moments_of(k, e.points, 1.0));
      } else {
        const double w = std::max(e.line.support, 1) / 2.0;
        out.push_back(moments_of(k, std::array{e.line.a, e.line.b}, w));
      }
    }
    return out;
  };
  // The point-to-line residual of a point p is e = a·p + b and its Jacobian J = (nx, ny, d·p),
  // with a = Rᵀn, d = Rᵀ(ny, −nx) (the derivative by θ), b = n·t − c: linear in p, so the sums
  // over a line's points are W·f(mean) plus the scatter's quadratic form.
  auto system_at = [&](const std::vector<LineMoments>& moments, const model::Pose2D& pose) {
    System s;
    const double c = std::cos(pose.theta), sn = std::sin(pose.theta);
    for (const LineMoments& l : moments) {
      const Normal& m = normals_[static_cast<std::size_t>(l.model)];
      const Eigen::Vector2d a = rotate(m.n, c, -sn);
      const Eigen::Vector2d d = rotate(Eigen::Vector2d(m.n.y(), -m.n.x()), c, -sn);
      const double b = m.n.dot(pose.position()) - m.c;
      const double e = a.dot(l.mean) + b;  // the residual at the mean
      const double j3 = d.dot(l.mean);
      const double caa = a.dot(l.scatter * a), cad = a.dot(l.scatter * d),
                   cdd = d.dot(l.scatter * d);
      const double w = l.weight;
      const Eigen::Vector2d n = m.n;
      s.h.topLeftCorner<2, 2>() += w * n * n.transpose();
      s.h.block<2, 1>(0, 2) += w * j3 * n;
      s.h.block<1, 2>(2, 0) += w * j3 * n.transpose();
      s.h(2, 2) += w * j3 * j3 + cdd;
      s.g.head<2>() += w * e * n;
      s.g(2) += w * e * j3 + cad;
      s.sum_wr2 += w * e * e + caa;
      s.sum_w += w;
      s.count += l.points;
    }
    return s;
  };
  // The direction along which the position is unobservable, if all associated model lines are
  // parallel; zero if they span two directions.
  auto unobservable_of = [&](const std::vector<int>& association) {
    Eigen::Vector2d first = Eigen::Vector2d::Zero();
    for (int k : association) {
      if (k < 0) continue;
      const Eigen::Vector2d u = normals_[static_cast<std::size_t>(k)].u;
      if (first.isZero()) {
        first = u;
      } else if (angle_between_lines(first, u) > config_.parallel_angle) {
        return Eigen::Vector2d(Eigen::Vector2d::Zero());
      }
    }
    return first;
  };
  // The observable subspace as a basis T (3 × m): all of (x, y, θ), or across the lines and θ.
  auto basis_of = [](const Eigen::Vector2d& along) {
    if (along.isZero()) return Eigen::MatrixXd(Eigen::Matrix3d::Identity());
    Eigen::MatrixXd t = Eigen::MatrixXd::Zero(3, 2);
    t(0, 0) = -along.y();
    t(1, 0) = along.x();
    t(2, 1) = 1.0;
    return t;
  };

  model::Pose2D pose = predicted;
  for (int round = 1; round <= config_.iterations; ++round) {
    const std::vector<int> association = associate(lines, pose);
    const std::vector<LineMoments> moments = moments_of_lines(association);
    if (moments.empty()) return result;  // no_lines, at the prediction
    const Eigen::MatrixXd t = basis_of(unobservable_of(association));
    const System s = system_at(moments, pose);
    const Eigen::MatrixXd h = t.transpose() * s.h * t;
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(h);
    const Eigen::Vector3d step = t * Eigen::VectorXd(-ldlt.solve(t.transpose() * s.g));
    if (ldlt.info() != Eigen::Success || !step.allFinite()) return result;
    pose = {pose.x + step(0), pose.y + step(1), model::normalize_angle(pose.theta + step(2))};
    result.iterations = round;
    if (step.head<2>().norm() < config_.convergence && std::abs(step(2)) < config_.convergence) {
      break;
    }
  }

  // The result at the final pose, with its own association.
  const std::vector<int> association = associate(lines, pose);
  const std::vector<LineMoments> moments = moments_of_lines(association);
  if (moments.empty()) return result;
  const Eigen::Vector2d along = unobservable_of(association);
  const Eigen::MatrixXd t = basis_of(along);
  const System s = system_at(moments, pose);
  const double unknowns = static_cast<double>(t.cols());
  const double variance = std::max(config_.min_sigma * config_.min_sigma,
                                   s.sum_wr2 / std::max(1.0, s.sum_w - unknowns));
  const Eigen::MatrixXd h = t.transpose() * s.h * t;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(h);
  const Eigen::MatrixXd h_inverse = ldlt.solve(Eigen::MatrixXd::Identity(h.rows(), h.cols()));
  if (ldlt.info() != Eigen::Success || !h_inverse.allFinite()) return result;

  result.pose = pose;
  result.covariance = t * (variance * h_inverse) * t.transpose();
  if (!along.isZero()) {
    Eigen::Vector3d a(along.x(), along.y(), 0.0);
    result.covariance += config_.unobservable_variance * a * a.transpose();
    result.unobservable_direction = along;
  }
  result.covariance = (result.covariance + result.covariance.transpose()) / 2;  // rounding
  for (std::size_t i = 0; i < association.size(); ++i) {
    if (association[i] >= 0) result.pairs.push_back({static_cast<int>(i), association[i]});
  }
  result.points = s.count;
  result.rms = std::sqrt(s.sum_wr2 / s.sum_w);
  result.status = result.rms > config_.max_rms ? MatchStatus::poor_fit
                  : along.isZero()             ? MatchStatus::matched
                                               : MatchStatus::degenerate;
  return result;
}

}  // namespace csf::perception
