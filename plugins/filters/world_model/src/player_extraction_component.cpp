// PlayerExtraction: players from the laser scan (paper III-A): "After a robot has localized
// itself, players are extracted from the scan by removing all points belonging to the field
// walls and clustering the remaining ones." The method is csf::perception::PlayerExtractor
// (docs/perception.md, "Player extraction"); this component feeds it the scan, the pose from
// self-localization and the static obstacles of the configured field, and provides the
// percepts in the robot frame.
//
// While the robot is not localized the points cannot be told from the walls: the component then
// writes empty percepts (stamp of the scan), so that readers see "no players" rather than last
// cycle's. A cycle without a new scan writes nothing (Context::updated<PlayerPercepts>() is
// false for the readers).
#include <csf/model/localization.hpp>
#include <csf/model/sensors.hpp>
#include <csf/perception/player_extraction.hpp>
#include <csf/plugin.hpp>

#include <memory>
#include <numbers>

#include "config_errors.hpp"
#include "field_obstacles.hpp"

namespace {

using csf::perception::PlayerExtractionConfig;
using csf::perception::PlayerExtractor;

class PlayerExtraction final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    using P = csf::ParameterSpec;
    const PlayerExtractionConfig d;  // the library's defaults (docs/perception.md)
    const csf::perception::GoalkeeperArea g;
    return csf::ComponentSpec("PlayerExtraction", csf::ComponentKind::filter)
        .summary("Players from the laser scan: static obstacles removed, clusters, centres")
        .parameter(P::enumeration("field", "2001", {"2001", "2002"},
                                  "static obstacles: 2001 walls or 2002 poles (csf::sim::Field)"))
        .parameter(P::real("static_tolerance", d.static_tolerance, "m",
                           "a point this close to a wall face or pole belongs to it")
                       .range(0.001, 1.0))
        .parameter(P::real("cluster_gap", d.cluster_gap, "m",
                           "consecutive points farther apart start a new cluster")
                       .range(0.01, 2.0))
        .parameter(P::integer("min_points", d.min_points, "clusters with fewer points are noise")
                       .range(1, 1000))
        .parameter(P::real("max_width", d.max_width, "m", "wider clusters are not a robot")
                       .range(0.05, 5.0))
        .parameter(P::real("centre_offset", d.centre_offset, "m",
                           "centre of gravity pushed back along the line of sight")
                       .range(0.0, 1.0))
        .parameter(P::boolean("goalkeeper", false,
                              "apply the opponent goalkeeper offset in the goalkeeper area"))
        .parameter(P::real("goalkeeper_x_min", 3.9, "m", "goalkeeper area, global").range(-20, 20))
        .parameter(P::real("goalkeeper_y_min", -1.0, "m", "goalkeeper area").range(-20, 20))
        .parameter(P::real("goalkeeper_x_max", 5.0, "m", "goalkeeper area").range(-20, 20))
        .parameter(P::real("goalkeeper_y_max", 1.0, "m", "goalkeeper area").range(-20, 20))
        .parameter(P::real("goalkeeper_goal_direction", g.goal_direction, "rad",
                           "direction from the field into the goal (0: goal at +x)")
                       .range(-std::numbers::pi, std::numbers::pi))
        .parameter(P::real("goalkeeper_into_goal", g.into_goal, "m",
                           "offset perpendicular to the goal line, into the goal")
                       .range(-1.0, 1.0))
        .parameter(P::real("goalkeeper_along_line", g.along_line, "m", "offset along the goal line")
                       .range(-1.0, 1.0))
        .requires_<csf::model::LaserScan>()
        .requires_<csf::model::SelfLocalization>()
        .provides<csf::model::PlayerPercepts>();
  }

  void configure(const csf::Parameters& p) override {
    PlayerExtractionConfig c;
    c.static_tolerance = p.real("static_tolerance");
    c.cluster_gap = p.real("cluster_gap");
    c.min_points = static_cast<int>(p.integer("min_points"));
    c.max_width = p.real("max_width");
    c.centre_offset = p.real("centre_offset");
    if (p.boolean("goalkeeper")) {
      csf::perception::GoalkeeperArea g;
      g.x_min = p.real("goalkeeper_x_min");
      g.y_min = p.real("goalkeeper_y_min");
      g.x_max = p.real("goalkeeper_x_max");
      g.y_max = p.real("goalkeeper_y_max");
      g.goal_direction = p.real("goalkeeper_goal_direction");
      g.into_goal = p.real("goalkeeper_into_goal");
      g.along_line = p.real("goalkeeper_along_line");
      c.goalkeeper = g;
    }
    csf::world_model::validate_as_parameters("PlayerExtraction", "player_extraction.",
                                             [&] { c.validate(); });
    const auto obstacles =
        csf::world_model::field_obstacles(csf::sim::Field::of_rules(p.string("field")));
    extractor_ = std::make_unique<PlayerExtractor>(obstacles.segments, obstacles.circles, c);
  }

  void tick(csf::Context& context) override {
    if (!context.updated<csf::model::LaserScan>()) return;  // no new scan: nothing new to say
    const auto& scan = context.read<csf::model::LaserScan>();
    const auto& self = context.read<csf::model::SelfLocalization>();
    auto& out = context.write<csf::model::PlayerPercepts>();
    if (!self.localized) {
      out = {};
      out.stamp = scan.stamp;
      return;
    }
    out = extractor_->extract(scan, self.pose);
  }

 private:
  std::unique_ptr<PlayerExtractor> extractor_;
};

}  // namespace

CSF_COMPONENT(PlayerExtraction);
