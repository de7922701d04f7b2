#pragma once
// "Did you mean ...?" by edit distance, for unknown names in messages.
#include <string>
#include <string_view>
#include <vector>

namespace csf::detail {

std::size_t edit_distance(std::string_view a, std::string_view b);
/// The closest candidate within a distance of max(1, |name|/3), or "" if none is close.
std::string closest_match(std::string_view name, const std::vector<std::string>& candidates);
/// "; did you mean 'x'?" or "".
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace csf::detail
