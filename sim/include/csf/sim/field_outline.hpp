#pragma once
// The a-priori line model of the field for self-localization by line matching (paper III-A: "a
// hand-crafted a priori line model of the RoboCup environment"), derived from csf::sim::Field so
// that the model and the simulated world never disagree.
//
// visible_wall_faces: the faces of the wall blocks (Field::wall_blocks(): boundary walls and goal
// walls on the 2001 field; goal walls and the hall barrier on the 2002 field) that can be seen
// from where a robot centre can be (Field::inside_bounds: the playing area and the inside of the
// goals with walls, the whole hall with poles). Blocks overlap at corners; a face, or the part of
// it, that lies against or inside another block, or faces away from the reachable space, is left
// out. Each face is split where another block's edge or the edge of the reachable space crosses it,
// its pieces are kept if the point just in front of the piece (1 µm along the outward normal) is
// reachable and inside no block and no earlier block shares that piece of face, and pieces that
// continue each other on one line are joined (the end wall beside a goal and the end of the goal
// side wall in front of it are one face). The 2001 field gives 12 faces: the two side walls'
// inner faces (y = ±width/2, goal line to goal line), per end the two end walls beside the goal
// (x = ±length/2, from the goal side wall to the side wall), the goal's two side walls and its back
// wall, inside the goal. The 2002 field gives each goal's walls from inside and outside (8 faces
// per goal) and the hall barrier's 4 inner faces (the simulated laser sees them).
//
// pole_outline: the four boundary lines of the 2002 field as the poles mark them, through the
// pole centres, each from corner pole centre to corner pole centre. The pole centres stand
// Field::pole_offset outside the field's lines, so the side lines lie at y = ±(width/2 +
// pole_offset) from x = −(length/2 + pole_offset) to +(length/2 + pole_offset), and the end lines
// at x = ±(length/2 + pole_offset) over the same span in y. The end lines run corner to corner
// across the goal mouth even though the poles stop short of the goal side walls: that is the line
// the virtual lines between poles lie on. Empty for a walled field.
#include <vector>

#include "csf/sim/field.hpp"

namespace csf::sim {

/// Every face of the wall blocks visible from the reachable space, in a fixed order (blocks in
/// wall_blocks() order; per block the faces at y_min, x_max, y_max, x_min; joined pieces stay
/// where their first piece was). Each segment is
/// oriented so that the visible (free) side lies to its left, walking from a to b.
std::vector<Segment> visible_wall_faces(const Field& field);

/// The regions a robot centre can be in, as rectangles whose union is Field::inside_bounds: the
/// playing area and the inside of each goal (walls), the hall inside its barrier (poles). A laser
/// beam ends in them or on a surface bounding them.
std::vector<Rect> reachable_regions(const Field& field);

/// The four boundary lines through the pole centres (2002; empty for walls): side line at +y,
/// end line at +x, side line at −y, end line at −x. Oriented counter-clockwise (field inside on
/// the left).
std::vector<Segment> pole_outline(const Field& field);

}  // namespace csf::sim
