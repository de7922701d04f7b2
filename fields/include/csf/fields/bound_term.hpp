#pragma once
// A field term bound to one situation. A preferred-pose search evaluates each term at about a
// thousand candidate positions in the same situation; what depends only on the situation (the
// optimal angle round the ball, the rearmost player, the active player's path, the reference
// points) is worked out once here, so each candidate pays only for what depends on it. The
// formulas of every term are in bound_term.cpp, documented in terms.hpp and docs/fields.md.
#include <Eigen/Core>
#include <optional>
#include <variant>
#include <vector>

#include "csf/fields/terms.hpp"

namespace csf::fields {

namespace bound {

struct Ring {  // BallDistance
  Eigen::Vector2d ball;
  double distance, width;
};
struct BallPoint {
  Eigen::Vector2d ball;
  Eigen::Vector2d optimum;  // unit vector of the phase-interpolated optimal direction
  double distance, width, angle_width;
};
struct Repel {  // RepelPlayers
  std::vector<Eigen::Vector2d> references;
  double distance;
};
struct Behind {
  std::optional<double> target_x;  // none: no reference, the term is 1 everywhere
  double ahead_width, behind_width;
};
struct OwnHalf {
  double softness;
};
struct Central {
  double centre_y, width;
};
struct ActivePath {
  struct Path {
    Eigen::Vector2d active, ball, beyond;
    Eigen::Vector2d low, high;  // their bounding box grown by `width`
  };
  std::optional<Path> path;  // none: no active teammate, the term is 1 everywhere
  double width;
};
struct BehindAside {                                                  // BehindAsideActive
  std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> points;  // none: the term is 0
  double width;
};
struct Point {  // PassOffer
  Eigen::Vector2d point;
  double width;
};
struct OutOfArea {  // OwnPenaltyArea
  double x_max, y_max, margin;
};

using Term = std::variant<Ring, BallPoint, Repel, Behind, OwnHalf, Central, ActivePath, BehindAside,
                          Point, OutOfArea>;

}  // namespace bound

/// Which coordinates of the candidate a bound term's value depends on: a grid search computes an
/// x-only term once per column and a y-only term once per row.
enum class Dependence { x, y, xy };

class BoundTerm {
 public:
  /// Keeps no reference to its arguments.
  BoundTerm(const TermShape& shape, const TermContext& context);
  /// The term's value at p, in [0, 1].
  double operator()(const Eigen::Vector2d& p) const;
  Dependence dependence() const;
  /// values[j·|xs| + i] += weight · term(xs[i], ys[j]) for every grid point, the term's kind
  /// dispatched once, an x-only term computed once per column, a y-only one once per row. The
  /// same values as the calls point by point. `values` must have |xs|·|ys| entries.
  void accumulate(const std::vector<double>& xs, const std::vector<double>& ys, double weight,
                  std::vector<double>& values) const;

 private:
  bound::Term term_;
};

}  // namespace csf::fields
