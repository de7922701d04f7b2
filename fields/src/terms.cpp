// The term kinds, the phase, and a term's value at one position (the formulas are BoundTerm's,
// bound_term.cpp).
#include "csf/fields/terms.hpp"

#include <algorithm>

#include "csf/fields/bound_term.hpp"

namespace csf::fields {

const std::vector<std::string>& term_kinds() {
  static const std::vector<std::string> kinds{
      "ball_distance", "ball_point",  "repel_players",       "behind",     "own_half",
      "central",       "active_path", "behind_aside_active", "pass_offer", "own_penalty_area"};
  return kinds;
}

double Phase::at(double ball_x) const {
  if (offensive_x <= defensive_x) return ball_x >= offensive_x ? 1.0 : 0.0;
  return std::clamp((ball_x - defensive_x) / (offensive_x - defensive_x), 0.0, 1.0);
}

double term_value(const TermShape& shape, const TermContext& context, const Eigen::Vector2d& p) {
  return BoundTerm(shape, context)(p);
}

}  // namespace csf::fields
