#pragma once
// Parsing one `.ebn` file into its syntax tree. Syntax errors (E001) are collected, with recovery
// at the next ';' or '}', so one run reports all of them.
#include "csf/dsl/ast.hpp"
#include "csf/dsl/diagnostics.hpp"

namespace csf::dsl {

/// Never throws on bad input; problems go to `diagnostics`. The tree holds what parsed.
ast::File parse(const SourceFilePtr& source, Diagnostics& diagnostics);

/// Number conversion shared with the checker: the SI factor and dimension of a unit as written
/// ("deg" -> pi/180, angle); false for an unknown unit.
bool unit_info(const std::string& unit, double& factor, ast::Dimension& dimension);

}  // namespace csf::dsl
