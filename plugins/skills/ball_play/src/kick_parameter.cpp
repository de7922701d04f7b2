// The kick strength parameter (csf/skills/ball_play/kick_parameter.hpp).
#include "csf/skills/ball_play/kick_parameter.hpp"

namespace csf::skills::ball_play {

void declare_kick_parameter(ComponentSpec& spec, const std::string& name,
                            const std::string& default_strength, const std::string& description) {
  spec.parameter(
      ParameterSpec::enumeration(name, default_strength, {"normal", "strong"}, description));
}

model::Kick kick_of(const Parameters& parameters, const std::string& name) {
  return parameters.string(name) == "strong" ? model::Kick::strong : model::Kick::normal;
}

}  // namespace csf::skills::ball_play
