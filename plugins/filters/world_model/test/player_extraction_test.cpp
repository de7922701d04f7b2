// PlayerExtraction through the test kit, on scans of the simulator's laser; and the plugin's
// descriptor.
#include <gtest/gtest.h>
#include <csf/error.hpp>
#include <csf/sim/field.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

#include <algorithm>

#include "test_support.hpp"

namespace {

using csf::model::LaserScan;
using csf::model::PlayerPercepts;
using csf::model::Pose2D;
using csf::testing::ComponentHarness;
using namespace csf::world_model::test;

TEST(WorldModelPlugin, DescriptorNamesThePluginAndItsFilters) {
  EXPECT_EQ(plugin().plugin().name, "csf_world_model");
  for (const char* name : {"PlayerExtraction", "LocalWorldModel", "ObservationReporter"}) {
    ASSERT_TRUE(plugin().has_component(name)) << name;
    EXPECT_EQ(plugin().spec(name).kind(), csf::ComponentKind::filter) << name;
  }
  const auto* stale = plugin().spec("LocalWorldModel").find_parameter("stale_after");
  ASSERT_NE(stale, nullptr);
  EXPECT_EQ(stale->unit, "s");
}

struct Scene {
  csf::sim::World world;
  csf::sim::SensorSuite sensors;
  Scene(const csf::sim::Field& field, const Pose2D& observer, const std::vector<Pose2D>& others)
      : world(config(field)), sensors((add(world, observer, others), world), {}, 11) {}

  static csf::sim::WorldConfig config(const csf::sim::Field& field) {
    csf::sim::WorldConfig c;
    c.field = field;
    c.ball_position = {-4.0, -2.2};  // out of the way
    return c;
  }
  static void add(csf::sim::World& w, const Pose2D& observer, const std::vector<Pose2D>& others) {
    csf::sim::RobotConfig rc;
    rc.name = "observer";
    rc.pose = observer;
    w.add_robot(rc);
    for (const auto& p : others) {
      rc.name = "other";
      rc.pose = p;
      w.add_robot(rc);
    }
  }
};

double nearest(const PlayerPercepts& percepts, const Pose2D& pose, const Eigen::Vector2d& q) {
  double best = 1e9;
  for (const auto& p : percepts.players)
    best = std::min(best,
                    ((pose * Pose2D{p.position.x(), p.position.y(), 0.0}).position() - q).norm());
  return best;
}

TEST(PlayerExtraction, TwoRobotsInViewGiveTwoPerceptsInTheRobotFrame) {
  const Pose2D observer{-1.0, 0.2, 0.1};
  const std::vector<Pose2D> others{{1.0, 1.2, 0.0}, {1.8, -0.8, 1.5}};
  Scene scene(csf::sim::Field::rules_2001(), observer, others);
  ComponentHarness h(plugin().registry(), "PlayerExtraction");
  h.put(scene.sensors.laser(0, h.clock().now()));
  h.put(localized_at(observer));
  h.tick();
  ASSERT_TRUE(h.provided<PlayerPercepts>());
  const auto& percepts = h.get<PlayerPercepts>();
  ASSERT_EQ(percepts.players.size(), 2u);
  // 5 cm: the library's measured 27–29 mm plus margin (docs/perception.md).
  for (const auto& p : others) EXPECT_LT(nearest(percepts, observer, p.position()), 0.05);
}

TEST(PlayerExtraction, PolesOfThe2002FieldAreStaticObstacles) {
  const Pose2D observer{3.0, -1.5, -0.5};  // looking at a corner of poles
  Scene scene(csf::sim::Field::rules_2002(), observer, {});
  ComponentHarness with_poles(plugin().registry(), "PlayerExtraction", {{"field", "2002"}});
  with_poles.put(scene.sensors.laser(0, with_poles.clock().now()));
  with_poles.put(localized_at(observer));
  with_poles.tick();
  EXPECT_TRUE(with_poles.get<PlayerPercepts>().players.empty());
  // With the 2001 obstacles (walls, no poles) the pole clusters would look like players.
  ComponentHarness walls(plugin().registry(), "PlayerExtraction", {{"field", "2001"}});
  walls.put(scene.sensors.laser(0, walls.clock().now()));
  walls.put(localized_at(observer));
  walls.tick();
  EXPECT_FALSE(walls.get<PlayerPercepts>().players.empty());
}

TEST(PlayerExtraction, NotLocalizedGivesEmptyPerceptsAndNoScanGivesNothing) {
  const Pose2D observer{-1.0, 0.2, 0.1};
  Scene scene(csf::sim::Field::rules_2001(), observer, {{1.0, 1.2, 0.0}});
  ComponentHarness h(plugin().registry(), "PlayerExtraction");
  const auto scan = scene.sensors.laser(0, h.clock().now());
  h.put(scan);
  h.put(localized_at(observer, false));
  h.tick();
  ASSERT_TRUE(h.provided<PlayerPercepts>());
  EXPECT_TRUE(h.get<PlayerPercepts>().players.empty());
  EXPECT_EQ(h.get<PlayerPercepts>().stamp, scan.stamp);
  h.put(localized_at(observer));  // localized, but no new scan this cycle
  h.tick();
  EXPECT_FALSE(h.provided<PlayerPercepts>());
}

TEST(PlayerExtraction, BadParametersAreRefusedNamingTheKey) {
  auto refused = [](const csf::testing::ParameterList& p, const std::string& key) {
    try {
      ComponentHarness h(plugin().registry(), "PlayerExtraction", p);
      ADD_FAILURE() << key;
    } catch (const csf::Error& e) {
      EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
    }
  };
  refused({{"field", "2003"}}, "field");
  refused({{"cluster_gap", 0.0}}, "cluster_gap");
  refused({{"min_points", std::int64_t{0}}}, "min_points");
  // Only validate() knows that the area must not be empty: its message is mapped to the key.
  refused({{"goalkeeper", true}, {"goalkeeper_x_max", 3.0}}, "goalkeeper_x_max");
}

}  // namespace
