#pragma once
// The field of play as plain data: the middle-size league field CS Freiburg played on (2001
// rules, walls) and the 2002 variant (no walls, poles at a known spacing). Everything the world,
// the sensor models and the pictures need is derived from these few numbers, so there is one
// source of truth for the geometry.
//
// Global frame (as csf::model): origin at the centre spot, x towards the opponent goal (blue),
// y to the left, metres, radians. The own goal (yellow) is at −x.
#include <Eigen/Core>
#include <cstdint>
#include <string_view>
#include <vector>

namespace csf::sim {

enum class Boundary : std::uint8_t {
  walls,  // 2001: 50 cm walls all around, the ball rebounds
  poles,  // 2002: walls removed, the field is outlined by poles
};

enum class GoalColour : std::uint8_t { yellow, blue };

/// The end of the field a goal, a penalty area or a half belongs to, seen from the own team:
/// own = −x, opponent = +x.
enum class End : std::uint8_t { own, opponent };

/// An axis-aligned rectangle [x_min, x_max] × [y_min, y_max].
struct Rect {
  double x_min = 0.0, y_min = 0.0, x_max = 0.0, y_max = 0.0;

  bool contains(const Eigen::Vector2d& p, double margin = 0.0) const {
    return p.x() >= x_min - margin && p.x() <= x_max + margin && p.y() >= y_min - margin &&
           p.y() <= y_max + margin;
  }
  Eigen::Vector2d centre() const { return {(x_min + x_max) / 2, (y_min + y_max) / 2}; }
  double area() const { return (x_max - x_min) * (y_max - y_min); }
};

/// A round pole of the 2002 boundary.
struct Pole {
  Eigen::Vector2d centre;
  double radius = 0.0;
};

/// A straight line marking or wall face, from a to b.
struct Segment {
  Eigen::Vector2d a, b;
};

struct Goal {
  GoalColour colour = GoalColour::yellow;
  End end = End::own;
  Eigen::Vector2d centre;     // centre of the goal line, between the posts
  Eigen::Vector2d left_post;  // seen from the field, looking into the goal
  Eigen::Vector2d right_post;
  Rect inside;  // the space behind the goal line, inside the goal walls
};

struct Field {
  Boundary boundary = Boundary::walls;

  // Playing area, goal line to goal line (x) and side line to side line (y). The paper: "a field
  // of approximately 9×5 meters fully surrounded by 50 cm high walls" (section I).
  double length = 9.0;  // m
  double width = 5.0;   // m

  // Walls (2001). Height from the paper (section I); it matters to the laser, mounted above the
  // ball but below the wall top. The thickness is a simulation figure: thick enough that nothing
  // tunnels through in one physics step.
  double wall_height = 0.5;     // m
  double wall_thickness = 0.2;  // m

  // Goals: 2 m wide (middle-size rules of the time), about half a metre deep, their back and side
  // walls stay in the 2002 variant. The paper does not give these figures.
  double goal_width = 2.0;  // m, between the inner faces of the goal side walls
  double goal_depth = 0.5;  // m, from the goal line to the inner face of the back wall
  GoalColour opponent_goal_colour = GoalColour::blue;  // the goal at +x; the own goal has the other

  // Markings. The paper gives none of these; they are the middle-size figures of the period
  // (penalty area 1 m deep and 3 m wide in front of each goal, centre circle of 1 m radius),
  // assumed here and configurable.
  double penalty_area_depth = 1.0;    // m, from the goal line into the field
  double penalty_area_width = 3.0;    // m, across the field, centred on the goal
  double centre_circle_radius = 1.0;  // m

  // Poles (2002): "a 'virtual line' is recorded if the distance between two clusters matches the
  // known pole distance" (section III-A); the spacing is that known distance. The paper does not
  // give it: 0.4 m and 5 cm radius are assumed. Pole centres stand pole_offset outside the lines.
  double pole_spacing = 0.4;  // m, centre to centre along a line
  double pole_radius = 0.05;  // m
  double pole_offset = 0.05;  // m, outside the boundary line (poles touch the line)
  // Without walls, robots and ball may leave the field; a barrier this far outside the lines (the
  // hall) keeps the simulated world finite. Not part of the rules.
  double runoff = 1.0;  // m
  // Poles taken away from the 2002 boundary: indices into all_poles(). The paper adopted
  // Monte-Carlo localization "in anticipation of further rule changes leading to a reduction of
  // the number of field poles ... even if the number of poles will be cut in half" (III-A); a
  // world built with removed poles lets a robot whose map still has all of them be tested.
  // Only the standing poles (poles()) are built, seen by the laser and drawn.
  std::vector<int> removed_poles;

  /// The 2001 field with walls (the defaults above).
  static Field rules_2001() { return Field{}; }
  /// The 2002 field: same size, walls removed, outlined by poles.
  static Field rules_2002() {
    Field f;
    f.boundary = Boundary::poles;
    return f;
  }

  /// The field of a rules year by name, as plugins take it as a parameter: "2001" (walls) or
  /// "2002" (poles); anything else is csf::Error(parameter_range).
  static Field of_rules(std::string_view year);

  /// Throws csf::Error(config_invalid) naming the first bad figure, e.g.
  /// "field.goal_width = 6 must be less than field.width = 5".
  void validate() const;

  double half_length() const { return length / 2; }
  double half_width() const { return width / 2; }
  Rect playing_area() const;
  /// A rectangle around everything a ball or robot can reach: the playing area and both goals
  /// (2001), or the hall inside its barrier (2002). inside_bounds() is the exact region.
  Rect outer_bounds() const;
  /// Whether a point lies where a ball or robot centre can be: on the playing area or inside a
  /// goal (walls), or within the runoff (poles).
  bool inside_bounds(const Eigen::Vector2d& p) const;

  GoalColour goal_colour(End end) const;
  Goal goal(End end) const;
  Rect penalty_area(End end) const;
  Rect half(End end) const;

  /// The solid walls as rectangles: the boundary walls (2001 only), the goals' side and back
  /// walls (both variants) and the hall barrier (2002 only). Rectangles may overlap at corners.
  std::vector<Rect> wall_blocks() const;
  /// The standing boundary poles (2002 only; empty for walls): all_poles() without
  /// removed_poles, in the same order.
  std::vector<Pole> poles() const;
  /// Every boundary pole the rules place (2002 only; empty for walls), in a fixed order: the
  /// +y side line from +x to −x, the −y side line likewise, then the end lines from each corner
  /// towards the goal (+x+y, +x−y, −x+y, −x−y).
  std::vector<Pole> all_poles() const;
  /// Sets removed_poles to every odd index of all_poles(): half the poles stand.
  void remove_every_other_pole();
  /// The white lines: outer lines, centre line, penalty areas (the centre circle is
  /// centre_circle_radius around the origin).
  std::vector<Segment> line_markings() const;
};

/// The point nearest to `p` straight out of `area` grown by `margin`, through one of its four
/// sides, that lies at least `inset` inside the playing area (so never out through a goal line
/// or a wall); `p` itself when it is outside the grown area already or no side qualifies. Ties
/// go to the +x, −x, +y, −y side in that order. Used to get a robot out of a penalty area by
/// the shortest way (the rushers' 10-second rule, BumpShootDefense's staging point).
Eigen::Vector2d nearest_exit(const Field& field, const Rect& area, double margin, double inset,
                             const Eigen::Vector2d& p);

}  // namespace csf::sim
