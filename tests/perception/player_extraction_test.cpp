// Player extraction from laser scans (paper III-A) and differentiation of the extracted objects
// (III-B), against scans of the simulator's laser on the 2001 and 2002 fields.
#include "csf/perception/player_extraction.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <csf/error.hpp>
#include <csf/sim/field.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

namespace {

using csf::model::Pose2D;
using csf::perception::GoalkeeperArea;
using csf::perception::ObjectDifferentiator;
using csf::perception::ObjectDifferentiatorConfig;
using csf::perception::PlayerExtractionConfig;
using csf::perception::PlayerExtractor;
using csf::perception::StaticCircle;
using csf::perception::StaticSegment;
using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;
const csf::TimePoint kNow{std::chrono::milliseconds(1500)};

csf::sim::RobotConfig robot_at(const char* name, double x, double y, double theta) {
  csf::sim::RobotConfig rc;
  rc.name = name;
  rc.pose = {x, y, theta};
  return rc;
}

csf::sim::WorldConfig world_config(const csf::sim::Field& field) {
  csf::sim::WorldConfig c;
  c.field = field;
  c.ball_position = {-4.0, -2.2};  // out of the way unless a test moves it
  return c;
}

// The static obstacles as plain data, from the simulator's field: the four faces of every wall
// block and the poles.
std::vector<StaticSegment> segments_of(const csf::sim::Field& field) {
  std::vector<StaticSegment> out;
  for (const auto& r : field.wall_blocks()) {
    const Eigen::Vector2d a(r.x_min, r.y_min), b(r.x_max, r.y_min), c(r.x_max, r.y_max),
        d(r.x_min, r.y_max);
    out.push_back({a, b});
    out.push_back({b, c});
    out.push_back({c, d});
    out.push_back({d, a});
  }
  return out;
}
std::vector<StaticCircle> circles_of(const csf::sim::Field& field) {
  std::vector<StaticCircle> out;
  for (const auto& p : field.poles()) out.push_back({p.centre, p.radius});
  return out;
}
PlayerExtractor extractor_for(const csf::sim::Field& field, PlayerExtractionConfig config = {}) {
  return PlayerExtractor(segments_of(field), circles_of(field), std::move(config));
}

// The global positions of percepts of a robot at pose.
std::vector<Eigen::Vector2d> global(const csf::model::PlayerPercepts& percepts,
                                    const Pose2D& pose) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : percepts.players)
    out.push_back((pose * Pose2D{p.position.x(), p.position.y(), 0.0}).position());
  return out;
}

double nearest(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& q) {
  double best = 1e9;
  for (const auto& p : points) best = std::min(best, (p - q).norm());
  return best;
}

// Observer robot 0 at a known pose, three others in front of it, the default laser (1 cm noise).
// Tolerance 5 cm: the near face of a 0.45 × 0.42 m robot is 0.21–0.225 m from its centre, the
// offset assumes 0.2 m (≤ 2.5 cm), a face seen at an angle shows part of a second face, whose
// points pull the centre of gravity sideways and towards the observer (a few cm); the 1 cm range
// noise averages out over the ~20–60 points of a cluster.
TEST(PlayerExtraction, ThreeRobotsOn2001FieldGiveThreePerceptsAtTheirCentres) {
  const auto field = csf::sim::Field::rules_2001();
  csf::sim::World world(world_config(field));
  const Pose2D observer{-1.0, 0.2, 0.1};
  world.add_robot(robot_at("observer", observer.x, observer.y, observer.theta));
  const std::vector<Pose2D> others{{1.0, 1.2, 0.0}, {1.8, -0.8, kPi / 2}, {0.2, -1.4, 0.3}};
  for (const auto& p : others) world.add_robot(robot_at("other", p.x, p.y, p.theta));
  csf::sim::SensorSuite suite(world, {}, 7);
  const auto extractor = extractor_for(field);

  const auto scan = suite.laser(0, kNow);
  const auto percepts = extractor.extract(scan, observer);
  EXPECT_EQ(percepts.stamp, kNow);
  ASSERT_EQ(percepts.players.size(), 3u);
  const auto seen = global(percepts, observer);
  for (const auto& p : others) {
    const double err = nearest(seen, p.position());
    std::printf("  robot at (%.2f, %.2f): error %.1f mm\n", p.x, p.y, err * 1000);
    EXPECT_LT(err, 0.05);
  }
  for (const auto& p : percepts.players) {
    EXPECT_GT(p.width, 0.2);
    EXPECT_LT(p.width, 0.7);
  }
}

TEST(PlayerExtraction, WallsAloneGiveNoPercepts) {
  const auto field = csf::sim::Field::rules_2001();
  const auto extractor = extractor_for(field);
  for (const Pose2D pose : {Pose2D{0.0, 0.0, 0.0}, Pose2D{-3.5, 1.8, -0.7}, Pose2D{3.9, 0.0, 0.0},
                            Pose2D{2.0, -2.0, kPi}, Pose2D{-4.0, 0.0, kPi}}) {
    csf::sim::World world(world_config(field));
    world.add_robot(robot_at("r", pose.x, pose.y, pose.theta));
    csf::sim::SensorSuite suite(world, {}, 3);
    EXPECT_TRUE(extractor.extract(suite.laser(0, kNow), pose).players.empty())
        << pose.x << ", " << pose.y;
  }
}

TEST(PlayerExtraction, PolesOf2002FieldGiveNoPercepts) {
  const auto field = csf::sim::Field::rules_2002();
  ASSERT_FALSE(field.poles().empty());
  csf::sim::World world(world_config(field));
  const Pose2D a{-2.0, 1.0, 0.0}, b{3.0, -1.5, -0.5};
  world.add_robot(robot_at("a", a.x, a.y, a.theta));
  world.add_robot(robot_at("b", b.x, b.y, b.theta));
  csf::sim::SensorSuite suite(world, {}, 5);
  const auto extractor = extractor_for(field);
  // a looks towards the +y side line's poles, b at a corner: no robot in view of either.
  const Pose2D a_view{a.x, a.y, kPi / 2};
  world.place_robot(0, a_view);
  EXPECT_TRUE(extractor.extract(suite.laser(0, kNow), a_view).players.empty());
  // b sees a (and poles): exactly one percept, at a.
  const Pose2D b_view{b.x, b.y, std::atan2(a_view.y - b.y, a_view.x - b.x)};
  world.place_robot(1, b_view);
  const auto percepts = extractor.extract(suite.laser(1, kNow), b_view);
  ASSERT_EQ(percepts.players.size(), 1u);
  EXPECT_LT(nearest(global(percepts, b_view), a_view.position()), 0.05);
  // And without removing the poles they would be percepts.
  PlayerExtractor no_poles(segments_of(field), {}, {});
  EXPECT_GT(no_poles.extract(suite.laser(0, kNow), a_view).players.size(), 0u);
}

// is_static looks only at the obstacles its cell index lists for the point's cell. It must say
// what testing every obstacle says: on a fine lattice over both fields and beyond their edges
// (off the index), at points exactly the tolerance from a wall, and for a non-finite point.
TEST(PlayerExtraction, IsStaticAgreesWithTestingEveryObstacle) {
  for (const auto& field : {csf::sim::Field::rules_2001(), csf::sim::Field::rules_2002()}) {
    const auto segments = segments_of(field);
    const auto circles = circles_of(field);
    const PlayerExtractor extractor(segments, circles, {});
    const double tol = extractor.config().static_tolerance;
    const auto reference = [&](const Eigen::Vector2d& p) {
      for (const auto& s : segments) {
        const Eigen::Vector2d d = s.b - s.a;
        const double u = std::clamp((p - s.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        if ((p - (s.a + u * d)).norm() <= tol) return true;
      }
      for (const auto& c : circles) {
        if ((p - c.centre).norm() - c.radius <= tol) return true;
      }
      return false;
    };
    int static_points = 0, points = 0;
    for (double x = -6.5; x <= 6.5; x += 0.0137) {
      for (double y = -4.0; y <= 4.0; y += 0.0131) {
        const Eigen::Vector2d p(x, y);
        ASSERT_EQ(extractor.is_static(p), reference(p)) << x << ", " << y;
        static_points += reference(p) ? 1 : 0;
        ++points;
      }
    }
    EXPECT_GT(static_points, points / 50);  // the lattice does meet the walls
    const auto wall = field.wall_blocks().front();
    const Eigen::Vector2d corner(wall.x_min, wall.y_min);
    EXPECT_TRUE(extractor.is_static(corner - Eigen::Vector2d(tol - 1e-9, 0.0)));
    EXPECT_FALSE(extractor.is_static(corner - Eigen::Vector2d(tol + 1e-6, 0.0)));
    EXPECT_FALSE(extractor.is_static({std::nan(""), 0.0}));
    EXPECT_FALSE(extractor.is_static({1e300, -1e300}));
  }
}

TEST(PlayerExtraction, BallIsNeverAPercept) {
  const auto field = csf::sim::Field::rules_2001();
  csf::sim::World world(world_config(field));
  const Pose2D pose{0.0, 0.0, 0.0};
  world.add_robot(robot_at("a", pose.x, pose.y, pose.theta));
  world.place_ball(1.0, 0.0);
  csf::sim::SensorSuite suite(world, {}, 9);
  EXPECT_TRUE(extractor_for(field).extract(suite.laser(0, kNow), pose).players.empty());
}

// A synthetic scan: beam i at -90° + i/2°, given ranges.
csf::model::LaserScan scan_of(std::vector<float> ranges) {
  csf::model::LaserScan s;
  s.ranges = std::move(ranges);
  return s;
}

TEST(PlayerExtraction, MinPointsAndMaxWidthFilterClusters) {
  // No static obstacles. Beams 100..101: 2 points at 2 m; beams 200..279: a 40° arc at 2 m
  // (1.37 m wide); beams 300..319 at 3 m: a 0.52 m wide cluster.
  std::vector<float> r(361, 0.0f);
  for (int i = 100; i < 102; ++i) r[i] = 2.0f;
  for (int i = 200; i < 280; ++i) r[i] = 2.0f;
  for (int i = 300; i < 320; ++i) r[i] = 3.0f;
  const auto scan = scan_of(r);
  PlayerExtractionConfig config;
  const PlayerExtractor ex({}, {}, config);
  const auto p = ex.extract(scan, {});
  ASSERT_EQ(p.players.size(), 1u);
  EXPECT_NEAR(p.players[0].width, 2 * 3.0 * std::sin(19 * kPi / 720), 1e-6);
  config.min_points = 2;
  EXPECT_EQ(PlayerExtractor({}, {}, config).extract(scan, {}).players.size(), 2u);
  config.max_width = 2.0;
  EXPECT_EQ(PlayerExtractor({}, {}, config).extract(scan, {}).players.size(), 3u);
  config.max_width = 0.45;
  EXPECT_EQ(PlayerExtractor({}, {}, config).extract(scan, {}).players.size(), 1u);  // only the pair
}

TEST(PlayerExtraction, CentreIsPushedBackAlongTheLineOfSight) {
  std::vector<float> r(361, 0.0f);
  for (int i = 175; i <= 185; ++i) r[i] = static_cast<float>(2.0 / std::cos((i - 180) * kPi / 360));
  const PlayerExtractor ex({}, {}, {});
  const Pose2D pose{1.0, 1.0, kPi / 2};
  const auto p = ex.extract(scan_of(r), pose);
  ASSERT_EQ(p.players.size(), 1u);
  EXPECT_NEAR(p.players[0].position.x(), 2.2, 1e-6);  // robot frame: straight ahead
  EXPECT_NEAR(p.players[0].position.y(), 0.0, 1e-6);
  const auto g = ex.extract_global(scan_of(r), pose);
  EXPECT_NEAR(g[0].position.x(), 1.0, 1e-6);
  EXPECT_NEAR(g[0].position.y(), 3.2, 1e-6);
}

// The opponent goalkeeper of the simulated field, broadside to the field (heading along the goal
// line, as it drives), seen from a point where only its front face is visible but off its axis:
// the line-of-sight offset then errs sideways, the goalkeeper offset does not.
TEST(PlayerExtraction, GoalkeeperOffsetAppliesOnlyInTheGoalArea) {
  const auto field = csf::sim::Field::rules_2001();
  csf::sim::World world(world_config(field));
  const Pose2D observer{2.8, 0.45, -0.3};
  world.add_robot(robot_at("observer", observer.x, observer.y, observer.theta));
  const Pose2D goalie{4.25, 0.3, kPi / 2};
  world.add_robot(robot_at("goalie", goalie.x, goalie.y, goalie.theta));
  const Pose2D field_player{3.5, -1.6, 0.0};  // same orientation, outside the area
  world.add_robot(robot_at("player", field_player.x, field_player.y, field_player.theta));
  csf::sim::SensorSuite suite(world, {}, 11);
  const auto scan = suite.laser(0, kNow);

  PlayerExtractionConfig raw;  // plain centres of gravity
  raw.centre_offset = 0.0;
  PlayerExtractionConfig plain;  // line-of-sight offset only
  PlayerExtractionConfig keeper;
  keeper.goalkeeper = GoalkeeperArea{.x_min = 3.5,
                                     .y_min = -1.0,
                                     .x_max = 5.0,
                                     .y_max = 1.0,
                                     .goal_direction = 0.0,
                                     .into_goal = 0.21,
                                     .along_line = 0.0};
  const auto cog = extractor_for(field, raw).extract_global(scan, observer);
  const auto los = extractor_for(field, plain).extract_global(scan, observer);
  const auto gk = extractor_for(field, keeper).extract_global(scan, observer);
  ASSERT_EQ(cog.size(), 2u);
  ASSERT_EQ(los.size(), 2u);
  ASSERT_EQ(gk.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    if (keeper.goalkeeper->contains(cog[i].position)) {
      // In the area: exactly the constant offset, perpendicular to the goal line into the goal.
      EXPECT_NEAR((gk[i].position - cog[i].position - Eigen::Vector2d(0.21, 0.0)).norm(), 0.0,
                  1e-12);
      const double err_gk = (gk[i].position - goalie.position()).norm();
      const double err_los = (los[i].position - goalie.position()).norm();
      std::printf("  goalie: error %.1f mm with the goalkeeper offset, %.1f mm line of sight\n",
                  err_gk * 1000, err_los * 1000);
      EXPECT_LT(err_gk, 0.05);
      EXPECT_LT(err_gk, err_los);
    } else {
      EXPECT_EQ(gk[i].position, los[i].position);  // outside: line-of-sight offset
      EXPECT_LT((gk[i].position - field_player.position()).norm(), 0.05);
    }
  }
  // along_line shifts along the goal line (+y: left when looking into the +x goal).
  keeper.goalkeeper->along_line = 0.05;
  const auto shifted = extractor_for(field, keeper).extract_global(scan, observer);
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < 2; ++i) d += shifted[i].position - gk[i].position;
  EXPECT_NEAR((d - Eigen::Vector2d(0.0, 0.05)).norm(), 0.0, 1e-12);
  // The own goal's direction is π: the offset points to −x.
  EXPECT_NEAR((GoalkeeperArea{.goal_direction = kPi, .into_goal = 0.2}.offset() -
               Eigen::Vector2d(-0.2, 0.0))
                  .norm(),
              0.0, 1e-12);
}

TEST(PlayerExtraction, ConfigValidationNamesKeyAndRule) {
  const auto message = [](const PlayerExtractionConfig& c) {
    try {
      PlayerExtractor({}, {}, c);
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  PlayerExtractionConfig c;
  EXPECT_NO_THROW(c.validate());
  c.static_tolerance = -0.1;
  EXPECT_THAT(message(c), HasSubstr("player_extraction.static_tolerance = -0.1 must be a "
                                    "non-negative finite number"));
  c = {};
  c.cluster_gap = 0.0;
  EXPECT_THAT(message(c), HasSubstr("player_extraction.cluster_gap = 0 must be a positive"));
  c = {};
  c.min_points = 0;
  EXPECT_THAT(message(c), HasSubstr("player_extraction.min_points = 0 must be at least 1"));
  c = {};
  c.max_width = std::nan("");
  EXPECT_THAT(message(c), HasSubstr("player_extraction.max_width = nan must be a positive"));
  c = {};
  c.centre_offset = -1.0;
  EXPECT_THAT(message(c), HasSubstr("player_extraction.centre_offset = -1"));
  c = {};
  c.goalkeeper = GoalkeeperArea{.x_min = 1.0, .x_max = 0.5};
  EXPECT_THAT(message(c),
              HasSubstr("player_extraction.goalkeeper.x_max = 0.5 must be greater than x_min = 1"));
  EXPECT_THROW(PlayerExtractor({}, {{Eigen::Vector2d::Zero(), -1.0}}, {}), csf::Error);

  const auto diff_message = [](const ObjectDifferentiatorConfig& d) {
    try {
      ObjectDifferentiator o(d);
    } catch (const csf::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ObjectDifferentiatorConfig d;
  d.history = 1;
  EXPECT_THAT(diff_message(d),
              HasSubstr("player_extraction.differentiation.history = 1 must be at least 2"));
  d = {};
  d.gate_distance = 0.0;
  EXPECT_THAT(diff_message(d), HasSubstr("player_extraction.differentiation.gate_distance = 0"));
  d = {};
  d.heading_min_speed = -1.0;
  EXPECT_THAT(diff_message(d),
              HasSubstr("player_extraction.differentiation.heading_min_speed = -1"));
}

// A robot driving straight at 0.5 m/s, seen by a standing robot at 10 Hz; the extracted global
// positions go through the differentiator. The mover drives away from the observer, so the face
// the laser sees stays the same: a robot crossing the view turns another face to the laser and
// its centre of gravity jumps by centimetres, which a 0.4 s fit turns into several cm/s (measured
// when crossing at 2 m: 58 mm/s, 7°).
TEST(ObjectDifferentiation, RobotMovingStraightGivesSpeedAndHeading) {
  const auto field = csf::sim::Field::rules_2001();
  csf::sim::World world(world_config(field));
  const Pose2D observer{-3.5, -0.5, 0.3};
  world.add_robot(robot_at("observer", observer.x, observer.y, observer.theta));
  const double heading = 0.3;
  world.add_robot(robot_at("mover", -2.5, -0.2, heading));
  csf::sim::SensorSuite suite(world, {}, 13);
  const auto extractor = extractor_for(field);
  ObjectDifferentiator diff;

  world.set_command(1, {.v = 0.5});
  for (int i = 0; i < 5; ++i) world.step_cycle();  // 0.33 s to reach 0.5 m/s at 1.5 m/s²
  double worst_speed = 0.0, worst_heading = 0.0;
  std::uint32_t id = 0;
  for (int k = 0; k < 25; ++k) {
    world.step_cycle();
    const csf::TimePoint t{
        std::chrono::milliseconds(static_cast<long>(std::lround(world.time() * 1000)))};
    const auto percepts = extractor.extract(suite.laser(0, t), observer);
    ASSERT_EQ(percepts.players.size(), 1u) << k;
    const auto objects = diff.update(global(percepts, observer), t);
    ASSERT_EQ(objects.size(), 1u);
    if (k == 0) id = objects[0].id;
    EXPECT_EQ(objects[0].id, id);  // the same object throughout
    if (k < 4) continue;           // the history fills
    EXPECT_EQ(objects[0].observations, 5);
    ASSERT_TRUE(objects[0].heading.has_value());
    ASSERT_TRUE(objects[0].turn_rate.has_value());
    worst_speed = std::max(worst_speed, std::abs(objects[0].speed - 0.5));
    worst_heading = std::max(worst_heading,
                             std::abs(csf::model::normalize_angle(*objects[0].heading - heading)));
    const auto tracked = objects[0].to_tracked_object();
    EXPECT_EQ(tracked.state(3), objects[0].speed);
    EXPECT_EQ(tracked.stamp, t);
  }
  std::printf("  worst speed error %.1f mm/s, worst heading error %.2f deg\n", worst_speed * 1000,
              worst_heading * 180 / kPi);
  EXPECT_LT(worst_speed, 0.05);
  EXPECT_LT(worst_heading, 5 * kPi / 180);
}

TEST(ObjectDifferentiation, AssociatesNearestWithinGateAndStartsNewObjects) {
  ObjectDifferentiator diff;
  const auto at = [](int ms) { return csf::TimePoint{std::chrono::milliseconds(ms)}; };
  auto a = diff.update({{0.0, 0.0}, {2.0, 0.0}}, at(0));
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].speed, 0.0);
  EXPECT_FALSE(a[0].heading.has_value());
  // Listed in the other order, moved 5 cm in +y: same ids, 0.5 m/s at +90°.
  auto b = diff.update({{2.0, 0.05}, {0.0, 0.05}}, at(100));
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].id, a[1].id);
  EXPECT_EQ(b[1].id, a[0].id);
  EXPECT_NEAR(b[1].speed, 0.5, 1e-9);
  ASSERT_TRUE(b[1].heading.has_value());
  EXPECT_NEAR(*b[1].heading, kPi / 2, 1e-9);
  EXPECT_FALSE(b[1].turn_rate.has_value());  // the first heading
  // A stale frame changes nothing.
  EXPECT_TRUE(diff.update({{5.0, 5.0}}, at(100)).empty());
  EXPECT_EQ(diff.size(), 2u);
  // One jumps beyond the gate: a new object; the other turns to 0° heading.
  auto c = diff.update({{0.05, 0.05}, {3.0, 0.0}}, at(200));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].id, a[0].id);
  EXPECT_NE(c[1].id, a[0].id);
  EXPECT_NE(c[1].id, a[1].id);
  EXPECT_EQ(diff.size(), 2u);  // the unseen one is dropped
  ASSERT_TRUE(c[0].turn_rate.has_value());
  // Fit over (0,0), (0,0.05), (0.05,0.05) at 0, 0.1, 0.2 s: v = (0.25, 0.25) → 45°.
  EXPECT_NEAR(*c[0].heading, kPi / 4, 1e-9);
  EXPECT_NEAR(*c[0].turn_rate, (kPi / 4 - kPi / 2) / 0.1, 1e-6);
}

}  // namespace
