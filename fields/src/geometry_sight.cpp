// Line of sight and objects between (see geometry_sight.hpp), on the primitives of geometry.cpp.
#include "csf/fields/geometry_sight.hpp"

#include <algorithm>

#include "csf/fields/geometry_checks.hpp"

namespace csf::fields {

LineOfSight line_of_sight(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                          std::span<const Disc> discs, std::span<const Segment> walls,
                          double inflate) {
  checks::finite(from, "line_of_sight: from");
  checks::finite(to, "line_of_sight: to");
  checks::discs(discs, "line_of_sight: discs");
  checks::finite(walls, "line_of_sight: walls");
  checks::non_negative(inflate, "line_of_sight: inflate");

  const Segment line{from, to};
  const double len = line.length();
  const Eigen::Vector2d u =
      len > 0.0 ? Eigen::Vector2d((to - from) / len) : Eigen::Vector2d::Zero();
  LineOfSight out;
  auto add = [&](Blocker::Kind kind, std::size_t index, std::optional<double> at) {
    if (at) out.blockers.push_back({kind, index, *at, from + *at * u});
  };
  for (std::size_t i = 0; i < discs.size(); ++i) {
    add(Blocker::Kind::disc, i,
        first_contact(line, Disc{discs[i].centre, discs[i].radius + inflate}));
  }
  for (std::size_t i = 0; i < walls.size(); ++i) {
    add(Blocker::Kind::wall, i, first_contact(line, walls[i]));
  }
  // Discs were added before walls, each in index order: a stable sort keeps that for ties.
  std::stable_sort(out.blockers.begin(), out.blockers.end(),
                   [](const Blocker& x, const Blocker& y) { return x.distance < y.distance; });
  out.free = out.blockers.empty();
  return out;
}

std::vector<ObjectBetween> objects_between(const Eigen::Vector2d& player,
                                           const Eigen::Vector2d& target,
                                           std::span<const Eigen::Vector2d> objects) {
  checks::finite(player, "objects_between: player");
  checks::finite(target, "objects_between: target");
  checks::finite(objects, "objects_between: objects");
  std::vector<ObjectBetween> out;
  const Eigen::Vector2d d = target - player;
  const double len = d.norm();
  if (len == 0.0) return out;
  const Eigen::Vector2d u = d / len;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Eigen::Vector2d o = objects[i] - player;
    const double along = o.dot(u);
    if (along < 0.0 || along > len) continue;
    // |o| sin(φ(o) − φ(u)) is the 2-D cross product u × o.
    out.push_back({i, along, u.x() * o.y() - u.y() * o.x()});
  }
  std::stable_sort(out.begin(), out.end(), [](const ObjectBetween& x, const ObjectBetween& y) {
    return x.along < y.along;
  });
  return out;
}

}  // namespace csf::fields
