// Scheduling by requires/provides: order, and the three refusals with the components named.
#include <gtest/gtest.h>
#include <csf/schedule.hpp>

#include "kernel/test_components.hpp"

namespace {

using csf::ComponentKind;
using csf::ScheduleNode;
using kernel_test::Alpha;
using kernel_test::Beta;
using kernel_test::Gamma;

template <class T>
csf::RepresentationId id() {
  return csf::representation_id<T>();
}

std::string error_of(const std::vector<ScheduleNode>& nodes,
                     const std::vector<csf::RepresentationId>& external, csf::ErrorCode expected) {
  try {
    csf::build_schedule(nodes, external);
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), expected) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "schedule was not refused";
  return "";
}

TEST(Schedule, ProvidersRunBeforeTheirReaders) {
  // Declared in reverse order.
  const std::vector<ScheduleNode> nodes{
      {"gamma", ComponentKind::strategy, {id<Beta>()}, {id<Gamma>()}},
      {"beta", ComponentKind::filter, {id<Alpha>()}, {id<Beta>()}},
      {"alpha", ComponentKind::sensor, {}, {id<Alpha>()}},
  };
  EXPECT_EQ(csf::build_schedule(nodes), (std::vector<std::size_t>{2, 1, 0}));
}

TEST(Schedule, IndependentComponentsRunByKindThenDeclarationOrder) {
  const std::vector<ScheduleNode> nodes{
      {"skill", ComponentKind::skill, {}, {}},    {"strategy", ComponentKind::strategy, {}, {}},
      {"filter2", ComponentKind::filter, {}, {}}, {"sensor", ComponentKind::sensor, {}, {}},
      {"filter1", ComponentKind::filter, {}, {}},
  };
  EXPECT_EQ(csf::build_schedule(nodes), (std::vector<std::size_t>{3, 2, 4, 1, 0}));
}

TEST(Schedule, DependenciesOverrideKindOrder) {
  // A sensor that needs a strategy's output still runs after it.
  const std::vector<ScheduleNode> nodes{
      {"late_sensor", ComponentKind::sensor, {id<Alpha>()}, {}},
      {"strategy", ComponentKind::strategy, {}, {id<Alpha>()}},
  };
  EXPECT_EQ(csf::build_schedule(nodes), (std::vector<std::size_t>{1, 0}));
}

TEST(Schedule, ReadingBackWhatOneProvidesIsNoCycle) {
  const std::vector<ScheduleNode> nodes{
      {"tracker", ComponentKind::filter, {id<Alpha>()}, {id<Alpha>()}}};
  EXPECT_EQ(csf::build_schedule(nodes), (std::vector<std::size_t>{0}));
}

TEST(Schedule, RefusesAMissingProviderNamingTheReader) {
  const std::vector<ScheduleNode> nodes{
      {"beta", ComponentKind::filter, {id<Alpha>()}, {id<Beta>()}},
      {"gamma", ComponentKind::filter, {id<Beta>(), id<Gamma>()}, {}},
  };
  EXPECT_EQ(error_of(nodes, {}, csf::ErrorCode::schedule_missing_provider),
            "component 'beta' requires 'test.Alpha', which no component provides\n"
            "component 'gamma' requires 'test.Gamma', which no component provides");
  // A host input satisfies it.
  EXPECT_NO_THROW(csf::build_schedule(nodes, {id<Alpha>(), id<Gamma>()}));
}

TEST(Schedule, RefusesTwoProvidersOfOneRepresentation) {
  const std::vector<ScheduleNode> nodes{
      {"first", ComponentKind::sensor, {}, {id<Alpha>()}},
      {"second", ComponentKind::sensor, {}, {id<Alpha>()}},
  };
  EXPECT_EQ(error_of(nodes, {}, csf::ErrorCode::schedule_duplicate_provider),
            "'test.Alpha' is provided by both 'first' and 'second'");
  EXPECT_EQ(error_of({nodes[0]}, {id<Alpha>()}, csf::ErrorCode::schedule_duplicate_provider),
            "'test.Alpha' is provided by both the host (an input) and 'first'");
}

TEST(Schedule, RefusesACycleNamingItsComponentsAndRepresentations) {
  const std::vector<ScheduleNode> nodes{
      {"source", ComponentKind::sensor, {}, {}},
      {"a", ComponentKind::filter, {id<Gamma>()}, {id<Alpha>()}},
      {"b", ComponentKind::filter, {id<Alpha>()}, {id<Beta>()}},
      {"c", ComponentKind::filter, {id<Beta>()}, {id<Gamma>()}},
  };
  EXPECT_EQ(error_of(nodes, {}, csf::ErrorCode::schedule_cycle),
            "cycle: 'a' -> test.Alpha -> 'b' -> test.Beta -> 'c' -> test.Gamma -> 'a'");
}

}  // namespace
