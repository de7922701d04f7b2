#pragma once
// The canonical layout of `.ebn` files (`csf fmt`, shared/DSL.md): 2-space indentation, one
// statement per line, minimal parentheses, comments kept where they were. Idempotent:
// format(parse(format(x))) == format(x).
#include <optional>
#include <string>

#include "csf/dsl/ast.hpp"
#include "csf/dsl/diagnostics.hpp"

namespace csf::dsl {

/// The canonical text of a parsed file. The tree must be complete (no syntax errors): a tree
/// recovered from errors lacks what did not parse, and formatting it would delete that text.
/// Throws std::invalid_argument for an incomplete tree or one without its source.
std::string format(const ast::File& file);

/// Parses `text` (named `name` in messages) and formats it; nullopt if it has syntax errors,
/// which are added to `diagnostics`.
std::optional<std::string> format_text(const std::string& text, const std::string& name,
                                       Diagnostics& diagnostics);

}  // namespace csf::dsl
