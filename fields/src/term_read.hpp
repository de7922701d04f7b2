#pragma once
// Reading one [term.NAME] table of a field definition. Internal to csf_fields_potential.
#include "csf/fields/terms.hpp"
#include "csf/toml_reader.hpp"

namespace csf::fields::detail {

/// The term in `table` (named `name`), or nullopt with the problems reported to `reader`.
std::optional<Term> read_term(TomlReader& reader, const std::string& name,
                              const toml::table& table);

}  // namespace csf::fields::detail
