// Path sharing's receiving side: the latest fresh path per teammate, and garbage refused.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>

#include <csf/error.hpp>
#include <csf/strategy/path_book.hpp>

namespace {

using csf::model::PathAnnouncement;
using csf::model::Role;
using csf::model::TeamMessage;
using csf::strategy::PathBook;
using csf::strategy::PathSharingConfig;
using namespace std::chrono_literals;

TeamMessage path_message(std::uint8_t sender, std::uint64_t sequence, double x) {
  TeamMessage m;
  m.header.team = 0;
  m.header.sender = sender;
  m.header.sequence = sequence;
  m.path = PathAnnouncement{Role::strategic, {{x, 0.0}, {x + 1.0, 1.0}}, 0.8};
  return m;
}

TEST(PathBook, KeepsTheLatestPathOfEachTeammateByPlayerNumber) {
  PathBook book;
  const csf::TimePoint t0{};
  EXPECT_TRUE(book.receive(path_message(3, 1, 0.0), t0));
  EXPECT_TRUE(book.receive(path_message(2, 1, -1.0), t0));
  EXPECT_TRUE(book.receive(path_message(3, 2, 1.0), t0));
  const auto paths = book.fresh(t0 + 100ms).paths;
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(paths[0].player, 2);
  EXPECT_EQ(paths[1].player, 3);
  EXPECT_DOUBLE_EQ(paths[1].path.waypoints.front().x(), 1.0);
  EXPECT_EQ(paths[1].path.role, Role::strategic);
  EXPECT_DOUBLE_EQ(paths[1].path.speed, 0.8);
}

TEST(PathBook, AnOlderAnnouncementDeliveredLateDoesNotReplaceANewerOne) {
  PathBook book;
  book.receive(path_message(3, 5, 2.0), csf::TimePoint{});
  book.receive(path_message(3, 4, 1.0), csf::TimePoint{} + 10ms);
  EXPECT_DOUBLE_EQ(book.fresh(csf::TimePoint{} + 20ms).paths.at(0).path.waypoints[0].x(), 2.0);
}

TEST(PathBook, ForgetsAPathNotRepeatedWithinStaleAfter) {
  PathSharingConfig config;
  config.stale_after = 0.35;
  PathBook book(config);
  book.receive(path_message(3, 1, 0.0), csf::TimePoint{});
  EXPECT_EQ(book.fresh(csf::TimePoint{} + 300ms).paths.size(), 1u);
  EXPECT_TRUE(book.fresh(csf::TimePoint{} + 400ms).paths.empty());
}

TEST(PathBook, IgnoresMessagesWithoutAPathAndTheGlobalIntegrator) {
  PathBook book;
  TeamMessage no_path = path_message(3, 1, 0.0);
  no_path.path.reset();
  EXPECT_TRUE(book.receive(no_path, csf::TimePoint{}));
  EXPECT_TRUE(book.receive(path_message(csf::model::kGlobalIntegrator, 1, 0.0), csf::TimePoint{}));
  EXPECT_TRUE(book.fresh(csf::TimePoint{}).paths.empty());
  EXPECT_EQ(book.refused(), 0u);
}

TEST(PathBook, RefusesGarbageAndKeepsTheTeammatesLastGoodPath) {
  PathSharingConfig config;
  config.max_waypoints = 8;
  PathBook book(config);
  ASSERT_TRUE(book.receive(path_message(3, 1, 0.5), csf::TimePoint{}));

  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto with = [&](auto change) {
    TeamMessage m = path_message(3, 2, 0.0);
    change(*m.path);
    return m;
  };
  const TeamMessage bad[] = {
      with([&](PathAnnouncement& p) { p.waypoints[1].y() = nan; }),
      with([](PathAnnouncement& p) { p.waypoints[0].x() = 1e9; }),
      with([](PathAnnouncement& p) { p.waypoints.clear(); }),
      with([](PathAnnouncement& p) { p.waypoints.resize(9, Eigen::Vector2d::Zero()); }),
      with([](PathAnnouncement& p) { p.speed = -1.0; }),
      with([&](PathAnnouncement& p) { p.speed = nan; }),
      with([](PathAnnouncement& p) { p.speed = 40.0; }),
      with([](PathAnnouncement& p) { p.role = static_cast<Role>(200); }),
  };
  for (const auto& m : bad) {
    EXPECT_FALSE(book.receive(m, csf::TimePoint{}));
    EXPECT_FALSE(csf::strategy::path_problem(*m.path, config).empty());
  }
  EXPECT_EQ(book.refused(), std::size(bad));
  const auto paths = book.fresh(csf::TimePoint{}).paths;
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_DOUBLE_EQ(paths[0].path.waypoints[0].x(), 0.5);
}

TEST(PathSharingConfig, RejectsNonsense) {
  PathSharingConfig c;
  c.stale_after = 0.0;
  EXPECT_THROW(c.validate(), csf::Error);
  c = {};
  c.max_waypoints = 0;
  EXPECT_THROW(c.validate(), csf::Error);
  c = {};
  EXPECT_NO_THROW(c.validate());
}

}  // namespace
