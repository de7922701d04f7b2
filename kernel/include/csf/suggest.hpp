#pragma once
// "Did you mean ...?" by edit distance, for unknown names in messages.
#include <string>
#include <string_view>
#include <vector>

#include "csf/export.hpp"

namespace csf {

CSF_API std::size_t edit_distance(std::string_view a, std::string_view b);
/// The closest candidate within a distance of max(1, |name|/3), or "" if none is close.
CSF_API std::string closest_match(std::string_view name, const std::vector<std::string>& candidates);
/// "; did you mean 'x'?" or "".
CSF_API std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace csf
