// The test kit, used on the tree's own test plugins as a plugin author would.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <csf/model/geometry.hpp>
#include <csf/model/motion.hpp>
#include <csf/testing/harness.hpp>

namespace {

using csf::testing::ComponentHarness;
using csf::testing::PluginUnderTest;
using testing::HasSubstr;

std::string plugin_file(const std::string& name) {
  return std::string(CSF_TEST_PLUGIN_DIR) + "/" + name + "/lib" + name + ".so";
}

TEST(TestKit, LoadsAPluginAndChecksItsDescriptor) {
  PluginUnderTest plugin(plugin_file("good_plugin"));
  EXPECT_EQ(plugin.plugin().name, "good_plugin");
  EXPECT_TRUE(plugin.has_component("Creep"));
  EXPECT_FALSE(plugin.has_component("Crawl"));
  EXPECT_EQ(plugin.spec("PoseSource").kind(), csf::ComponentKind::sensor);
  EXPECT_THROW(plugin.spec("Crawl"), csf::Error);
}

TEST(TestKit, RefusedPluginsThrowTheLoadersMessage) {
  try {
    PluginUnderTest plugin(plugin_file("bad_abi"));
    FAIL();
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::plugin_abi_mismatch);
  }
}

TEST(TestKit, RunsAComponentOnAFakeClockAndShowsWhatItProvided) {
  PluginUnderTest plugin(plugin_file("good_plugin"));
  ComponentHarness h(plugin.registry(), "PoseSource", {{"step", 0.5}});
  EXPECT_FALSE(h.provided<csf::model::Pose2D>());
  h.tick();
  EXPECT_TRUE(h.provided<csf::model::Pose2D>());
  EXPECT_DOUBLE_EQ(h.get<csf::model::Pose2D>().x, 0.5);
  h.tick(3);
  EXPECT_DOUBLE_EQ(h.get<csf::model::Pose2D>().x, 2.0);
  EXPECT_EQ(h.cycle(), 4u);
  EXPECT_DOUBLE_EQ(csf::seconds(h.clock().now()), 0.4);
  EXPECT_DOUBLE_EQ(h.parameters().real("step"), 0.5);
}

TEST(TestKit, PuttingAnInputDoesNotCountAsProvidedByTheComponent) {
  PluginUnderTest plugin(plugin_file("good_plugin"));
  ComponentHarness h(plugin.registry(), "Creep", {{"mode", "fast"}});
  h.put(csf::model::Pose2D{1, 2, 0});
  h.tick();
  EXPECT_TRUE(h.provided<csf::model::MotionCommand>());
  EXPECT_FALSE(h.provided<csf::model::Pose2D>());
  EXPECT_DOUBLE_EQ(h.get<csf::model::MotionCommand>().v, 1.0);
}

TEST(TestKit, PuttingARepresentationTheComponentDoesNotDeclareFails) {
  PluginUnderTest plugin(plugin_file("good_plugin"));
  ComponentHarness h(plugin.registry(), "PoseSource");
  try {
    h.put(csf::model::MotionCommand{});
    FAIL();
  } catch (const csf::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "component 'PoseSource' neither requires nor provides 'csf.model.MotionCommand'");
  }
}

TEST(TestKit, ParametersAreValidatedAsInAMatch) {
  PluginUnderTest plugin(plugin_file("good_plugin"));
  try {
    ComponentHarness h(plugin.registry(), "Creep", {{"mode", "warp"}});
    FAIL();
  } catch (const csf::Error& e) {
    EXPECT_THAT(
        e.what(),
        HasSubstr(
            "Creep: parameter 'mode' = \"warp\" is not allowed; allowed: one of {slow, fast}"));
  }
}

TEST(TestKit, ExceptionsFromTheComponentReachTheTest) {
  PluginUnderTest plugin(plugin_file("throwing_plugin"));
  ComponentHarness h(plugin.registry(), "Faulty");
  EXPECT_THROW(h.tick(), std::runtime_error);
}

}  // namespace
