// csf_localization through the test kit, as a user's plugin test would: the components'
// declarations, parameter errors, and both filters localizing a simulated robot that drives.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <csf/error.hpp>
#include <csf/model/localization.hpp>
#include <csf/model/sensors.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>
#include <csf/testing/harness.hpp>

namespace {

using csf::model::Pose2D;
using csf::testing::ComponentHarness;
using csf::testing::PluginUnderTest;

const PluginUnderTest& plugin() {
  static const PluginUnderTest p(CSF_LOCALIZATION_PLUGIN);
  return p;
}

// A robot driving a gentle curve on `field`, its sensors read every cycle and fed to the
// component; returns the mean position error after the first second, and the last output.
struct Drive {
  double mean_error = 0.0;
  double mean_heading_error = 0.0;
  csf::model::SelfLocalization last;
  int outputs = 0;
};

Drive drive(ComponentHarness& h, const csf::sim::Field& field, const Pose2D& start, int cycles,
            bool scan_every_cycle = true) {
  csf::sim::WorldConfig config;
  config.field = field;
  csf::sim::RobotConfig r;
  r.name = "own-1";
  r.pose = start;
  config.robots.push_back(r);
  csf::sim::RobotConfig other;
  other.name = "opp-1";
  other.team = csf::sim::Team::opponent;
  other.pose = {1.5, 0.5, 0.0};
  config.robots.push_back(other);
  csf::sim::World world(config);
  csf::sim::SensorSuite sensors(world, {}, 3);
  Drive d;
  int samples = 0;
  for (int k = 0; k < cycles; ++k) {
    world.set_command(0, {.v = 0.5, .omega = 0.25});
    world.step_cycle();
    const auto now = h.clock().now();
    h.put(sensors.odometry(0, now));
    if (scan_every_cycle || k % 2 == 0) h.put(sensors.laser(0, now));
    if (h.spec().find_parameter("goal_sigma") != nullptr) h.put(sensors.goals(0, now));
    h.tick();
    if (!h.provided<csf::model::SelfLocalization>()) continue;
    ++d.outputs;
    d.last = h.get<csf::model::SelfLocalization>();
    if (k < 10) continue;
    const auto truth = world.robot(0).pose;
    d.mean_error += (d.last.pose.position() - truth.position()).norm();
    d.mean_heading_error += std::abs(csf::model::normalize_angle(d.last.pose.theta - truth.theta));
    ++samples;
  }
  d.mean_error /= samples;
  d.mean_heading_error /= samples;
  return d;
}

TEST(LocalizationPlugin, DeclaresBothComponents) {
  for (const char* name : {"LineLocalization", "MonteCarloLocalization"}) {
    ASSERT_TRUE(plugin().has_component(name)) << name;
    const auto& spec = plugin().spec(name);
    EXPECT_EQ(spec.kind(), csf::ComponentKind::filter);
    ASSERT_EQ(spec.provided().size(), 1u);
    EXPECT_EQ(spec.provided()[0], csf::RepresentationRef::of<csf::model::SelfLocalization>());
    // Odometry and scan; MCL also the goal sightings that break the field's symmetry.
    EXPECT_EQ(spec.required().size(), std::string(name) == "LineLocalization" ? 2u : 3u);
    EXPECT_NE(spec.find_parameter("field"), nullptr);
    EXPECT_NE(spec.find_parameter("start_x"), nullptr);
  }
}

TEST(LocalizationPlugin, LineLocalizationOnTheWalledField) {
  const Pose2D start{-2.0, -1.0, 0.3};
  ComponentHarness h(plugin().registry(), "LineLocalization",
                     {{"start_x", start.x}, {"start_y", start.y}, {"start_theta", start.theta}});
  const auto d = drive(h, csf::sim::Field::rules_2001(), start, 80);
  EXPECT_EQ(d.outputs, 80);
  EXPECT_TRUE(d.last.localized);
  EXPECT_LT(d.mean_error, 0.03);
  EXPECT_LT(d.mean_heading_error, 1.5 * std::numbers::pi / 180);
}

TEST(LocalizationPlugin, LineLocalizationOnThePoleField) {
  const Pose2D start{-2.0, -1.0, 0.3};
  ComponentHarness h(plugin().registry(), "LineLocalization",
                     {{"field", "2002"},
                      {"start_x", start.x},
                      {"start_y", start.y},
                      {"start_theta", start.theta}});
  const auto d = drive(h, csf::sim::Field::rules_2002(), start, 80);
  EXPECT_TRUE(d.last.localized);
  EXPECT_LT(d.mean_error, 0.06);
}

TEST(LocalizationPlugin, MonteCarloLocalizationFindsTheRobotInTheOwnHalf) {
  const Pose2D start{-2.0, -1.0, 0.3};
  ComponentHarness h(plugin().registry(), "MonteCarloLocalization",
                     {{"start", "own_half"}, {"seed", std::int64_t{5}}});
  const auto d = drive(h, csf::sim::Field::rules_2001(), start, 60);
  EXPECT_TRUE(d.last.localized);
  // Includes the global start's first second of search.
  EXPECT_LT(d.mean_error, 0.3);
}

TEST(LocalizationPlugin, MonteCarloLocalizationFromTheWholeFieldFindsTheTrueEndByTheGoals) {
  // Facing the blue goal from the opponent half: without the goals' colours the mirrored pose
  // in the own half fits the laser as well.
  const Pose2D start{2.0, 0.8, 0.2};
  ComponentHarness h(plugin().registry(), "MonteCarloLocalization",
                     {{"start", "field"}, {"seed", std::int64_t{3}}});
  const auto d = drive(h, csf::sim::Field::rules_2001(), start, 80);
  EXPECT_TRUE(d.last.localized);
  EXPECT_GT(d.last.pose.x, 0.0);  // the true half, not the mirror's
}

TEST(LocalizationPlugin, NoNewScanNoUpdate) {
  const Pose2D start{-2.0, -1.0, 0.3};
  ComponentHarness h(plugin().registry(), "LineLocalization",
                     {{"start_x", start.x}, {"start_y", start.y}, {"start_theta", start.theta}});
  const auto d = drive(h, csf::sim::Field::rules_2001(), start, 20, /*scan_every_cycle=*/false);
  EXPECT_EQ(d.outputs, 10);
}

TEST(LocalizationPlugin, BadParametersNameTheKey) {
  try {
    ComponentHarness h(plugin().registry(), "LineLocalization", {{"line_min_length", -1.0}});
    FAIL() << "no error";
  } catch (const csf::Error& e) {
    EXPECT_NE(std::string(e.what()).find("line_min_length"), std::string::npos) << e.what();
  }
  try {
    ComponentHarness h(plugin().registry(), "MonteCarloLocalization", {{"field", "2003"}});
    FAIL() << "no error";
  } catch (const csf::Error& e) {
    EXPECT_NE(std::string(e.what()).find("field"), std::string::npos) << e.what();
  }
  // Within the declared range but refused by the library's own check.
  try {
    ComponentHarness h(plugin().registry(), "MonteCarloLocalization",
                       {{"z_hit", 0.0}, {"z_rand", 0.0}});
    FAIL() << "no error";
  } catch (const csf::Error& e) {
    EXPECT_NE(std::string(e.what()).find("MonteCarloLocalization"), std::string::npos) << e.what();
  }
}

}  // namespace
