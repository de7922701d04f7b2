// The clearance of a line (csf/skills/ball_play/clearance.hpp).
#include "csf/skills/ball_play/clearance.hpp"

#include <algorithm>
#include <limits>

namespace csf::skills::ball_play {

double segment_distance(const fields::Segment& a, const fields::Segment& b) {
  if (fields::first_contact(a, b)) return 0.0;
  // Apart, the nearest points include an end of one of them.
  return std::min({fields::distance_to_segment(a.a, b), fields::distance_to_segment(a.b, b),
                   fields::distance_to_segment(b.a, a), fields::distance_to_segment(b.b, a)});
}

double clearance(const fields::Segment& line, std::span<const fields::Disc> discs,
                 std::span<const fields::Segment> walls) {
  double gap = std::numeric_limits<double>::infinity();
  for (const fields::Disc& d : discs) {
    gap = std::min(gap, std::max(0.0, fields::distance_to_segment(d.centre, line) - d.radius));
  }
  for (const fields::Segment& w : walls) gap = std::min(gap, segment_distance(line, w));
  return gap;
}

}  // namespace csf::skills::ball_play
