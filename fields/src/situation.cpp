#include "csf/fields/situation.hpp"

namespace csf::fields {

Situation situation_of(const model::WorldModel& world, std::optional<std::size_t> active_teammate,
                       std::uint8_t goalkeeper_number) {
  Situation s;
  s.self = world.self.pose();
  for (const auto& t : world.teammates) {
    s.teammates.push_back(
        {t.track.pose(), goalkeeper_number != 0 && t.track.player == goalkeeper_number});
  }
  for (const auto& o : world.opponents) s.opponents.push_back({o.track.pose(), false});
  if (world.ball) s.ball = world.ball->track.position();
  if (active_teammate && *active_teammate < s.teammates.size()) s.active = active_teammate;
  return s;
}

}  // namespace csf::fields
