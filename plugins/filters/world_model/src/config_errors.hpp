#pragma once
// Turns the csf::Error a perception config's validate() throws ("player_extraction.cluster_gap
// = -1 must be ...") into one that names the component's parameter, so a user sees the key they
// wrote. The parameter names here are the config keys without the prefix, '.' → '_'.
#include <string>
#include <string_view>

#include <csf/error.hpp>

namespace csf::world_model {

/// Runs validate (a callable); on csf::Error rethrows parameter_range "<component>: parameter
/// '<name>' ...: <original message>" where <name> is the key after `prefix` with '.' → '_'.
template <class Validate>
void validate_as_parameters(const std::string& component, std::string_view prefix,
                            Validate&& validate) {
  try {
    validate();
  } catch (const Error& e) {
    std::string message = e.what();
    std::string name = "?";
    if (message.rfind(prefix, 0) == 0) {
      const auto end = message.find(' ');
      name = message.substr(prefix.size(), end == std::string::npos ? end : end - prefix.size());
      for (char& c : name) c = c == '.' ? '_' : c;
    }
    throw Error(ErrorCode::parameter_range,
                component + ": parameter '" + name + "' is invalid: " + message);
  }
}

}  // namespace csf::world_model
