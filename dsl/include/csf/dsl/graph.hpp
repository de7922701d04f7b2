#pragma once
// A compiled network as a Graphviz DOT graph (`csf graph`), drawn like Fig. 15 of the CS
// Freiburg paper: goals (ellipses) on top, competence modules (boxes) below, effect links with
// their strengths.
#include <string>

#include "csf/dsl/network.hpp"

namespace csf::dsl {

/// DOT text of `network`: goal nodes (name, condition, importance, relevance), module nodes
/// (name, preconditions), effect links module -> goal labelled with the expectation (dashed red
/// for an effect against the goal condition), successor links module -> module (solid grey)
/// and conflictor links (dashed), both labelled with the expectation. The same network always
/// gives the same text.
std::string to_dot(const Network& network);

}  // namespace csf::dsl
