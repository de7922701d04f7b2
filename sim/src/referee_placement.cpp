// Where the referee puts robots and ball (referee_placement.hpp): body geometry, placing
// through the World's own checks, kick-off spots, spots outside a penalty area, free spots for
// the ball.
#include "referee_placement.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include <csf/error.hpp>

namespace csf::sim::referee_detail {

// --- Geometry --------------------------------------------------------------------------------

// The body rectangle (flippers not counted) of a robot at `pose`.
Corners body_corners(const csf::model::Pose2D& pose, double length, double width) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double hl = length / 2, hw = width / 2;
  const std::array<std::array<double, 2>, 4> local = {{{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}}};
  Corners out;
  for (std::size_t i = 0; i < 4; ++i) {
    out[i] = {pose.x + c * local[i][0] - s * local[i][1],
              pose.y + s * local[i][0] + c * local[i][1]};
  }
  return out;
}

// Whether a convex quadrilateral and an axis-aligned rectangle share any point (separating axes:
// the rectangle's two axes and the quadrilateral's edge normals).
bool overlaps(const Corners& q, const Rect& r) {
  double qx_min = q[0].x(), qx_max = q[0].x(), qy_min = q[0].y(), qy_max = q[0].y();
  for (const auto& p : q) {
    qx_min = std::min(qx_min, p.x()), qx_max = std::max(qx_max, p.x());
    qy_min = std::min(qy_min, p.y()), qy_max = std::max(qy_max, p.y());
  }
  if (qx_max < r.x_min || qx_min > r.x_max || qy_max < r.y_min || qy_min > r.y_max) return false;
  const std::array<Eigen::Vector2d, 4> rc = {
      Eigen::Vector2d{r.x_min, r.y_min}, Eigen::Vector2d{r.x_max, r.y_min},
      Eigen::Vector2d{r.x_max, r.y_max}, Eigen::Vector2d{r.x_min, r.y_max}};
  for (std::size_t i = 0; i < 2; ++i) {
    const Eigen::Vector2d edge = q[i + 1] - q[i];
    const Eigen::Vector2d axis(-edge.y(), edge.x());
    double a_min = 1e300, a_max = -1e300, b_min = 1e300, b_max = -1e300;
    for (const auto& p : q)
      a_min = std::min(a_min, p.dot(axis)), a_max = std::max(a_max, p.dot(axis));
    for (const auto& p : rc)
      b_min = std::min(b_min, p.dot(axis)), b_max = std::max(b_max, p.dot(axis));
    if (a_max < b_min || b_max < a_min) return false;
  }
  return true;
}

// Distance from a point to a robot's body rectangle (0 inside).
double distance_to_body(const csf::model::Pose2D& pose, double length, double width,
                        const Eigen::Vector2d& p) {
  const Eigen::Vector2d local = pose.to_local(p);
  const double dx = std::max(std::abs(local.x()) - length / 2, 0.0);
  const double dy = std::max(std::abs(local.y()) - width / 2, 0.0);
  return std::hypot(dx, dy);
}

namespace {

// A circle around the robot's centre that holds its body and its lowered flippers, whatever its
// heading: spacing spots by this keeps robots apart without knowing how they will turn.
double reach(const RobotConfig& rc) {
  return std::hypot(rc.length / 2 + rc.flippers.length, rc.width / 2);
}

// --- Placing through the World's own checks ----------------------------------------------------

// The World checks every placement (outside the field, in a wall, a pole, a robot, the ball) and
// throws config_invalid; the referee asks it rather than repeating its geometry.
bool try_place_robot(World& world, int robot, const csf::model::Pose2D& pose) {
  try {
    world.place_robot(robot, pose);
    return true;
  } catch (const Error& e) {
    if (e.code() != ErrorCode::config_invalid) throw;
    return false;
  }
}

bool try_place_ball(World& world, const Eigen::Vector2d& p) {
  try {
    world.place_ball(p.x(), p.y());
    return true;
  } catch (const Error& e) {
    if (e.code() != ErrorCode::config_invalid) throw;
    return false;
  }
}

// Whether no robot's body is nearer than `clearance` to the ball's edge at p.
bool clear_of_robots(const World& world, const Eigen::Vector2d& p, double clearance) {
  const double r = world.config().ball.radius;
  for (int i = 0; i < world.robot_count(); ++i) {
    const RobotConfig& rc = world.robot_config(i);
    if (distance_to_body(world.robot(i).pose, rc.length, rc.width, p) < r + clearance) {
      return false;
    }
  }
  return true;
}

}  // namespace

// Puts the ball still on the first of `spots` clear of robots, else on the first where it fits.
// Returns the spot, or nothing if it fits nowhere (the ball then stays where it is).
std::optional<Eigen::Vector2d> place_ball_on_first_free(World& world,
                                                        const std::vector<Eigen::Vector2d>& spots,
                                                        double clearance) {
  for (const auto& p : spots) {
    if (clear_of_robots(world, p, clearance) && try_place_ball(world, p)) return p;
  }
  for (const auto& p : spots) {
    if (try_place_ball(world, p)) return p;
  }
  return std::nullopt;
}

// Neutral spots for a dropped ball, nearest to `from` first (ties: the listed order).
std::vector<Eigen::Vector2d> neutral_spots(const Field& field, const Eigen::Vector2d& from) {
  const double qx = field.length / 4, qy = field.width / 4;
  std::vector<Eigen::Vector2d> spots = {{0.0, 0.0}, {qx, qy}, {qx, -qy}, {-qx, qy}, {-qx, -qy}};
  std::stable_sort(spots.begin(), spots.end(), [&](const auto& a, const auto& b) {
    return (a - from).squaredNorm() < (b - from).squaredNorm();
  });
  return spots;
}

// Where a ball that left the field (2002) is put back: its position clamped into the field
// shrunk by `inset`, then along the line it crossed in 0.25 m steps, alternating sides.
std::vector<Eigen::Vector2d> put_back_spots(const Field& field, const Eigen::Vector2d& ball,
                                            double ball_radius, double inset) {
  const double x_lim = field.half_length() - inset, y_lim = field.half_width() - inset;
  const Eigen::Vector2d base(std::clamp(ball.x(), -x_lim, x_lim),
                             std::clamp(ball.y(), -y_lim, y_lim));
  const bool over_side_line = std::abs(ball.y()) > field.half_width() + ball_radius;
  const Eigen::Vector2d along =
      over_side_line ? Eigen::Vector2d(1.0, 0.0) : Eigen::Vector2d(0.0, 1.0);
  const double limit = over_side_line ? x_lim : y_lim;
  constexpr double kStep = 0.25;  // m
  std::vector<Eigen::Vector2d> spots = {base};
  for (int k = 1; k * kStep <= 2.0 * limit; ++k) {
    for (const double sign : {1.0, -1.0}) {
      const Eigen::Vector2d p = base + sign * k * kStep * along;
      if (std::abs(p.dot(along)) <= limit + 1e-12) spots.push_back(p);
    }
  }
  return spots;
}

// --- Kick-off spots ----------------------------------------------------------------------------

namespace {

// Field players' spots for the team defending −x, on the 9×5 m field (scaled with the field):
// the kicking team's first player stands behind the ball (its spot is computed from the robot);
// the non-kicking team's first player stands on the x axis outside the centre circle. The rest
// spread over the own half; every body stays in the own half, out of the centre circle and out
// of the penalty area (the 9×5 m field, robots of 0.45 × 0.42 m).
constexpr std::array<std::array<double, 2>, kMaxRobotsPerTeam - 1> kSpreadSpots = {{
    {-1.2, 1.5},
    {-1.2, -1.5},
    {-2.4, 0.8},
    {-2.4, -0.8},
    {-3.0, 0.0},
}};
constexpr double kFirstDefenderX = -1.6;      // m, on the 9×5 m field
constexpr double kReferenceHalfLength = 4.5;  // m
constexpr double kReferenceHalfWidth = 2.5;   // m
constexpr double kGap = 0.1;                  // m, between the kicker's plate and the ball
constexpr double kKeeperFromGoalLine = 0.15;  // m, between the goal line and the keeper's back

// The kick-off pose of every robot, in index order.
std::vector<csf::model::Pose2D> kick_off_poses(const World& world, Team kicking,
                                               const std::vector<int>& goalkeepers) {
  const Field& field = world.config().field;
  const double sx = field.half_length() / kReferenceHalfLength;
  const double sy = field.half_width() / kReferenceHalfWidth;
  std::vector<csf::model::Pose2D> poses(static_cast<std::size_t>(world.robot_count()));
  for (const Team team : {Team::own, Team::opponent}) {
    const double side = team == Team::own ? 1.0 : -1.0;  // own: −x, so x = side × (negative x)
    const double heading = team == Team::own ? 0.0 : std::numbers::pi;
    int members = 0, field_players = 0;
    for (int i = 0; i < world.robot_count(); ++i) {
      const RobotConfig& rc = world.robot_config(i);
      if (rc.team != team) continue;
      ++members;
      if (members > kMaxRobotsPerTeam) {
        throw Error(ErrorCode::config_invalid,
                    fmt::format("referee: the {} team has more than {} robots; kick-off spots "
                                "exist for at most {} per team",
                                team_name(team), kMaxRobotsPerTeam, kMaxRobotsPerTeam));
      }
      double x = 0.0, y = 0.0;
      if (std::find(goalkeepers.begin(), goalkeepers.end(), i) != goalkeepers.end()) {
        x = -field.half_length() + kKeeperFromGoalLine + rc.length / 2;
      } else {
        const int k = field_players++;
        if (k == 0 && team == kicking) {
          x = -(rc.length / 2 + world.config().ball.radius + kGap);
        } else if (k == 0) {
          x = -std::max(-kFirstDefenderX * sx, field.centre_circle_radius + reach(rc) + kGap);
        } else {
          const auto& s = kSpreadSpots[static_cast<std::size_t>(k - 1)];
          x = s[0] * sx;
          y = s[1] * sy;
        }
      }
      poses[static_cast<std::size_t>(i)] = {side * x, y, heading};
    }
  }
  return poses;
}

// Free spots to park a robot out of the way of every kick-off spot, scanned from the side lines
// inwards in a fixed order.
bool park_robot(World& world, int robot, const std::vector<csf::model::Pose2D>& targets) {
  const Field& field = world.config().field;
  const double own = reach(world.robot_config(robot));
  const double r = world.config().ball.radius;
  constexpr double kStep = 0.3;  // m
  const double x_lim = field.half_length() - own, y_lim = field.half_width() - own;
  for (int row = 0; y_lim - row * kStep >= -y_lim; ++row) {
    // Rows alternate between the two side lines: y_lim, -y_lim, y_lim - step, ...
    const double y = (row % 2 == 0 ? 1.0 : -1.0) * (y_lim - (row / 2) * kStep);
    for (double x = -x_lim; x <= x_lim; x += kStep) {
      const Eigen::Vector2d p(x, y);
      if (p.norm() < own + r + kGap) continue;
      bool apart = true;
      for (int j = 0; j < world.robot_count() && apart; ++j) {
        if (j == robot) continue;
        const auto& t = targets[static_cast<std::size_t>(j)];
        apart = (p - t.position()).norm() >= own + reach(world.robot_config(j)) + kGap;
      }
      const double heading = world.robot(robot).pose.theta;
      if (apart && try_place_robot(world, robot, {x, y, heading})) return true;
    }
  }
  return false;
}

}  // namespace

// Moves every robot to its kick-off pose and the ball to the centre spot. Robots may stand on
// each other's spots, so: place whatever fits, repeatedly; if something is left, park the robots
// left over away from all spots, and place again.
void place_kick_off(World& world, Team kicking, const std::vector<int>& goalkeepers) {
  const std::vector<csf::model::Pose2D> targets = kick_off_poses(world, kicking, goalkeepers);
  const auto n = static_cast<std::size_t>(world.robot_count());
  std::vector<bool> placed(n, false);
  bool ball_placed = false;
  auto place_what_fits = [&] {
    for (bool progress = true; progress;) {
      progress = false;
      if (!ball_placed && try_place_ball(world, {0.0, 0.0})) ball_placed = progress = true;
      for (std::size_t i = 0; i < n; ++i) {
        if (!placed[i] && try_place_robot(world, static_cast<int>(i), targets[i])) {
          placed[i] = progress = true;
        }
      }
    }
  };
  place_what_fits();
  if (ball_placed && std::all_of(placed.begin(), placed.end(), [](bool b) { return b; })) return;
  for (std::size_t i = 0; i < n; ++i) {
    if (!placed[i]) park_robot(world, static_cast<int>(i), targets);
  }
  place_what_fits();
  for (std::size_t i = 0; i < n; ++i) {
    if (!placed[i]) {
      // Let the World say why (it throws config_invalid naming the robot and what is in the way).
      world.place_robot(static_cast<int>(i), targets[i]);
    }
  }
  if (!ball_placed) world.place_ball(0.0, 0.0);
}

// Places the robot just outside the penalty area at `end`, towards the field, keeping its
// heading; tries further spots if that one is taken. Returns the pose, or nothing.
std::optional<csf::model::Pose2D> place_outside_area(World& world, int robot, End end) {
  const Field& field = world.config().field;
  const Rect area = field.penalty_area(end);
  const double own = reach(world.robot_config(robot));
  const double towards_centre = end == End::own ? 1.0 : -1.0;
  const double x0 = end == End::own ? area.x_max + own + kGap : area.x_min - own - kGap;
  const csf::model::Pose2D now = world.robot(robot).pose;
  const double y_lim = field.half_width() - own;
  const double y0 = std::clamp(now.y, -y_lim, y_lim);
  constexpr double kStep = 0.5;  // m
  for (int kx = 0; kx * kStep < field.half_length(); ++kx) {
    const double x = x0 + towards_centre * kx * kStep;
    for (int ky = 0; ky * kStep <= 2.0 * y_lim; ++ky) {
      for (const double sign : {1.0, -1.0}) {
        if (ky == 0 && sign < 0) continue;
        const double y = y0 + sign * ky * kStep;
        if (std::abs(y) > y_lim) continue;
        const csf::model::Pose2D pose{x, y, now.theta};
        if (try_place_robot(world, robot, pose)) return pose;
      }
    }
  }
  return std::nullopt;
}

}  // namespace csf::sim::referee_detail
