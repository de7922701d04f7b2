#pragma once
// Checks of a component declaration shared by the plugin loader and in-process registration.
#include <string>

#include "csf/plugin.hpp"

namespace csf::detail {

/// "" when the declaration is consistent, else what is wrong (without the file name): no name,
/// kind skill without deriving from csf::Skill (or the reverse), a default outside its range.
std::string check_declaration(const ComponentSpec& spec, bool is_skill);

}  // namespace csf::detail
