#pragma once
// How far a line keeps from the robots and the walls: the figure the dribbling and shooting
// lines of the paper's Fig. 14 are valued by ("the higher the further it is away from
// objects").
#include <span>

#include <csf/fields/geometry.hpp>

namespace csf::skills::ball_play {

/// The distance between two segments (0 if they touch or cross).
double segment_distance(const fields::Segment& a, const fields::Segment& b);

/// The smallest gap between the segment and the discs' rims and the walls; 0 if it touches or
/// enters one.
double clearance(const fields::Segment& line, std::span<const fields::Disc> discs,
                 std::span<const fields::Segment> walls);

}  // namespace csf::skills::ball_play
