#pragma once
// The kick strength as a parameter ("normal" | "strong"): the simulator's normal kick gives the
// ball 2 m/s (it rolls about 5 m), the strong one 4 m/s (about 20 m; csf::sim::KickerConfig).
#include <string>

#include <csf/component.hpp>
#include <csf/model/motion.hpp>
#include <csf/parameters.hpp>

namespace csf::skills::ball_play {

void declare_kick_parameter(ComponentSpec& spec, const std::string& name,
                            const std::string& default_strength, const std::string& description);
model::Kick kick_of(const Parameters& parameters, const std::string& name);

/// The ball's speed off the plate, relative to the robot (csf::sim::KickerConfig's defaults).
inline constexpr double kNormalKickSpeed = 2.0;  // m/s
inline constexpr double kStrongKickSpeed = 4.0;  // m/s
/// The speed of a kick of that strength (0 for none).
constexpr double kick_speed(model::Kick strength) {
  return strength == model::Kick::strong   ? kStrongKickSpeed
         : strength == model::Kick::normal ? kNormalKickSpeed
                                           : 0.0;
}

}  // namespace csf::skills::ball_play
