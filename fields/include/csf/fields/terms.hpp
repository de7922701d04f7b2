#pragma once
// The library of field terms. A role's field is a weighted sum of terms (field_definition.hpp);
// each term maps a candidate position to a value in [0, 1], 1 where the position is most
// desirable. Formulas, units and defaults of every term: docs/fields.md.
#include <Eigen/Core>
#include <string>
#include <variant>
#include <vector>

#include "csf/fields/situation.hpp"
#include "csf/parameters.hpp"

namespace csf::fields {

/// The playing area of a field definition: goal line to goal line (length) and side line to side
/// line (width), centred on the origin; poses are searched `margin` inside it.
struct Area {
  double length = 9.0, width = 5.0;  // m
  double margin = 0.3;               // m, robot half-size plus a little
  double penalty_area_depth = 1.0;   // m, from the own goal line into the field
  double penalty_area_width = 3.0;   // m, across the field

  Eigen::Vector2d own_goal() const { return {-length / 2, 0.0}; }
  Eigen::Vector2d opponent_goal() const { return {length / 2, 0.0}; }
};

/// Which players a term looks at. Self is never among them.
struct PlayerSet {
  bool teammates = true, opponents = true;
  bool ball = false;  // "behind" only: the ball is a reference too
};

// Ring around the ball: exp(−(d − distance)² / (2 width²)).
struct BallDistance {
  double distance = 1.0, width = 0.5;
};
// The point at `distance` from the ball in the direction of the phase-interpolated optimal angle
// (defensive: from the ball towards the own goal; offensive: from the opponent goal through the
// ball and beyond): ring(d) · exp(−Δφ² / (2 angle_width²)).
struct BallPoint {
  double distance = 0.6, width = 0.3;  // m
  double angle_width = 0.6;            // rad
};
// At least `distance` from every player of `of`: min over players of smoothstep(d / distance).
struct RepelPlayers {
  PlayerSet of;
  double distance = 1.0;
};
// Behind the rearmost reference (x* = its x − margin; goalkeepers left out): a Gaussian in x
// around x*, `ahead_width` wide in front of it and `behind_width` behind it.
struct Behind {
  PlayerSet of{true, true, true};
  double margin = 1.0, ahead_width = 0.4, behind_width = 1.5;
};
// Own half: 1 / (1 + exp(x / softness)), one half on the centre line.
struct OwnHalf {
  double softness = 0.5;
};
// Central: exp(−(y − follow_ball·y_ball)² / (2 width²)).
struct Central {
  double width = 1.0, follow_ball = 0.0;
};
// Out of the active player's way: smoothstep(distance to its path / width); the path runs from
// the active player to the ball and `beyond_ball` metres on towards the opponent goal.
struct ActivePath {
  double width = 0.8, beyond_ball = 1.5;
};
// Behind and aside the active player: the better of the two points active + (−back, ±aside),
// each exp(−|p − point|² / (2 width²)).
struct BehindAsideActive {
  double back = 1.0, aside = 1.2, width = 0.6;
};
// Presenting for a pass near the opponent goal: the point `from_goal` before the opponent goal
// line, `aside` off the centre line on the far side from the ball; exp(−|p − point|² / (2 w²)).
struct PassOffer {
  double from_goal = 1.8, aside = 1.2, width = 0.8;
};
// Out of the own penalty area (field players may not stay there): smoothstep(distance outside
// the area / margin), 0 inside.
struct OwnPenaltyArea {
  double margin = 0.4;
};

using TermShape = std::variant<BallDistance, BallPoint, RepelPlayers, Behind, OwnHalf, Central,
                               ActivePath, BehindAsideActive, PassOffer, OwnPenaltyArea>;

/// The names of the term kinds in definition files, in TermShape's order.
const std::vector<std::string>& term_kinds();

/// When a term counts: its weight is scaled by 1, by (1 − t) in defence, by t in offence, where
/// t ∈ [0, 1] is the phase interpolated from the ball's x (Phase).
enum class Gate { always, defence, offence };

struct Term {
  std::string name;  // the table name in the definition file
  double weight = 1.0;
  Gate gate = Gate::always;
  TermShape shape;
  SourceLocation where;  // the term's table, for messages
};

/// Ball x at which play counts as fully defensive (t = 0) and fully offensive (t = 1); linear in
/// between.
struct Phase {
  double defensive_x = -1.5, offensive_x = 1.5;  // m
  double at(double ball_x) const;
};

/// What every term needs besides the candidate position, computed once per situation.
struct TermContext {
  const Situation* situation = nullptr;
  Area area;
  double offence = 0.0;  // t of Phase, for the ball's position
};

/// The term's value at p, in [0, 1]. For many positions in one situation, bind the term once
/// (BoundTerm, bound_term.hpp).
double term_value(const TermShape& shape, const TermContext& context, const Eigen::Vector2d& p);

/// 3s² − 2s³ for s clamped to [0, 1]. Inline: the terms call it for every candidate position.
inline double smoothstep(double s) {
  s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
  return s * s * (3.0 - 2.0 * s);
}

}  // namespace csf::fields
