// Field geometry of the 2001 (walls) and 2002 (poles) variants, and how the world builds it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <csf/error.hpp>
#include <csf/sim/field.hpp>
#include <csf/sim/scenario.hpp>
#include <csf/sim/sensors.hpp>
#include <csf/sim/world.hpp>

namespace {

using csf::sim::Boundary;
using csf::sim::End;
using csf::sim::Field;
using csf::sim::GoalColour;

TEST(Field, The2001FieldIsNineByFiveWithColouredGoalsAndMarkings) {
  const Field f = Field::rules_2001();
  f.validate();
  EXPECT_EQ(f.boundary, Boundary::walls);
  EXPECT_DOUBLE_EQ(f.playing_area().area(), 45.0);
  EXPECT_DOUBLE_EQ(f.wall_height, 0.5);
  const auto blue = f.goal(End::opponent), yellow = f.goal(End::own);
  EXPECT_EQ(blue.colour, GoalColour::blue);  // x points at the opponent (blue) goal
  EXPECT_EQ(yellow.colour, GoalColour::yellow);
  EXPECT_DOUBLE_EQ(blue.centre.x(), 4.5);
  EXPECT_DOUBLE_EQ(blue.left_post.y(), 1.0);  // looking into the +x goal, left is +y
  EXPECT_DOUBLE_EQ(yellow.left_post.y(), -1.0);
  EXPECT_DOUBLE_EQ(blue.inside.x_max, 5.0);
  EXPECT_DOUBLE_EQ((blue.inside.y_max - blue.inside.y_min), 2.0);
  EXPECT_TRUE(f.penalty_area(End::own).contains({-4.0, 1.4}));
  EXPECT_FALSE(f.penalty_area(End::own).contains({-3.4, 0.0}));
  EXPECT_TRUE(f.inside_bounds({4.8, 0.0}));   // inside the goal
  EXPECT_FALSE(f.inside_bounds({4.8, 1.5}));  // behind the end wall
  EXPECT_EQ(f.line_markings().size(), 11u);   // 4 outer lines, centre line, 2 × 3 penalty lines
  EXPECT_TRUE(f.poles().empty());
  // Boundary walls: 2 sides, 2 × 2 end pieces, 2 × 3 goal walls.
  EXPECT_EQ(f.wall_blocks().size(), 12u);
}

TEST(Field, The2002FieldHasPolesAtTheKnownSpacingAndNoBoundaryWalls) {
  const Field f = Field::rules_2002();
  f.validate();
  const auto poles = f.poles();
  ASSERT_FALSE(poles.empty());
  EXPECT_EQ(f.wall_blocks().size(), 2u * 3u + 4u);  // goal walls and the hall barrier only
  int exact_gaps = 0, other_gaps = 0;
  for (std::size_t i = 0; i < poles.size(); ++i) {
    const auto& p = poles[i];
    EXPECT_FALSE(f.playing_area().contains(p.centre, -1e-9)) << "pole in the field";
    EXPECT_TRUE(f.outer_bounds().contains(p.centre));
    // Every pole has a neighbour at the known spacing, or at most one odd gap per side line.
    double nearest = 1e9;
    for (std::size_t j = 0; j < poles.size(); ++j) {
      if (i != j) nearest = std::min(nearest, (poles[j].centre - p.centre).norm());
    }
    (std::abs(nearest - f.pole_spacing) < 1e-9 ? exact_gaps : other_gaps)++;
    EXPECT_GE(nearest, f.pole_spacing / 2);
    // A pole never stands inside a goal wall.
    for (const auto& w : f.wall_blocks()) EXPECT_FALSE(w.contains(p.centre, p.radius)) << i;
  }
  EXPECT_GT(exact_gaps, 40);
  EXPECT_LE(other_gaps, 4);  // the two poles either side of the middle gap of each side line
  // Point-symmetric about the centre spot, like the field.
  for (const auto& p : poles) {
    int mirrors = 0;
    for (const auto& q : poles) mirrors += (q.centre + p.centre).norm() < 1e-9;
    EXPECT_EQ(mirrors, 1);
  }
}

TEST(Field, TheBallLeavesThe2002FieldBetweenPolesAndBouncesOffOne) {
  csf::sim::WorldConfig config;
  config.field = Field::rules_2002();
  const auto poles = config.field.poles();
  // The two side-line poles nearest x = 1 at +y.
  const csf::sim::Pole* a = nullptr;
  for (const auto& p : poles) {
    if (p.centre.y() > 0 && p.centre.x() > 0.5 && p.centre.x() < 0.5 + config.field.pole_spacing &&
        std::abs(p.centre.y() - 2.55) < 1e-9) {
      a = &p;
    }
  }
  ASSERT_NE(a, nullptr);
  {
    csf::sim::World world(config);  // aimed between two poles: out of the field
    world.place_ball(a->centre.x() + config.field.pole_spacing / 2, 1.5, 0.0, 2.0);
    double furthest = 0.0;
    for (int i = 0; i < 200; ++i) {
      world.step_once();
      furthest = std::max(furthest, world.ball().y);
    }
    EXPECT_GT(furthest, 2.5 + 0.11);                               // wholly out of the field
    EXPECT_LT(furthest, 2.5 + config.field.runoff - 0.11 + 0.01);  // the hall barrier holds
  }
  {
    csf::sim::World world(config);  // aimed at a pole: back into the field
    world.place_ball(a->centre.x(), 1.5, 0.0, 2.0);
    world.step(2.0);
    EXPECT_LT(world.ball().y, 2.5);
    EXPECT_LT(world.ball().vy, 0.0);
  }
}

TEST(Field, BadFiguresNameTheKeyAndTheValue) {
  const auto message = [](Field f) -> std::string {
    try {
      f.validate();
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
      return e.what();
    }
    return "no error";
  };
  Field f;
  f.goal_width = 6.0;
  EXPECT_EQ(message(f), "field.goal_width = 6 must be less than field.width = 5");
  f = Field{};
  f.length = -9.0;
  EXPECT_EQ(message(f), "field.length = -9 must be a positive number of metres");
  f = Field{};
  f.width = std::nan("");
  EXPECT_EQ(message(f), "field.width = nan must be a positive number of metres");
  f = Field::rules_2002();
  f.pole_spacing = 0.05;
  EXPECT_EQ(message(f), "field.pole_spacing = 0.05 must exceed the pole diameter 0.1");
  f = Field::rules_2002();
  f.runoff = 0.3;
  EXPECT_EQ(message(f),
            "field.runoff = 0.3 must exceed 0.7 so that goals and poles lie inside the hall");
}

// Removed poles (paper III-A: the rules might cut the number of poles "in half"): the standing
// ones are all_poles() without the removed indices, in order; the world and the laser see only
// those.
TEST(Field, RemovedPolesLeaveTheOthersStandingInTheirOrder) {
  Field f = Field::rules_2002();
  const auto all = f.all_poles();
  ASSERT_EQ(all.size(), 60u);  // 2 × 24 on the side lines, 4 × 3 on the end lines
  EXPECT_EQ(f.poles().size(), all.size());
  f.remove_every_other_pole();
  f.validate();
  ASSERT_EQ(f.removed_poles.size(), 30u);
  const auto standing = f.poles();
  ASSERT_EQ(standing.size(), 30u);
  for (std::size_t k = 0; k < standing.size(); ++k) {
    EXPECT_EQ(standing[k].centre, all[2 * k].centre) << k;  // the even indices stand
  }
  EXPECT_EQ(f.all_poles().size(), 60u);  // the full set is unchanged
  f.removed_poles = {0, 59};
  f.validate();
  ASSERT_EQ(f.poles().size(), 58u);
  EXPECT_EQ(f.poles().front().centre, all[1].centre);
  EXPECT_EQ(f.poles().back().centre, all[58].centre);
  EXPECT_TRUE(Field::rules_2001().all_poles().empty());
}

TEST(Field, TheLaserSeesThroughWhereAPoleWasRemoved) {
  csf::sim::WorldConfig config;
  config.field = Field::rules_2002();
  config.field.remove_every_other_pole();
  config.ball_position = {-4.0, -2.0};
  const auto all = config.field.all_poles();
  // Poles 2 (standing) and 3 (removed) on the +y side line; the robot 0.55 m inside the line
  // (0.5 m in front of the pole surface), facing it.
  ASSERT_DOUBLE_EQ(all[2].centre.y(), 2.55);
  ASSERT_DOUBLE_EQ(all[3].centre.y(), 2.55);
  csf::sim::World world(config);
  csf::sim::RobotConfig robot;
  robot.pose = {all[2].centre.x(), 2.0, std::numbers::pi / 2};
  world.add_robot(robot);
  csf::sim::SensorSuite suite(world, {}, 3);
  const csf::TimePoint now{};
  const auto centre_beam = [&] { return suite.laser(0, now).ranges[180]; };
  EXPECT_NEAR(centre_beam(), 0.5, 0.04);  // the standing pole
  world.place_robot(0, {all[3].centre.x(), 2.0, std::numbers::pi / 2});
  // The removed pole: the beam goes on to the hall barrier, runoff beyond the line.
  EXPECT_NEAR(centre_beam(), 0.5 + config.field.runoff, 0.04);
}

TEST(Field, BadRemovedPolesNameTheKeyAndTheValue) {
  const auto message = [](const Field& f) -> std::string {
    try {
      f.validate();
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
      return e.what();
    }
    return "no error";
  };
  Field f = Field::rules_2002();
  f.removed_poles = {3, 60};
  EXPECT_EQ(message(f), "field.removed_poles[1] = 60 must be an index below the 60 poles");
  f.removed_poles = {-1};
  EXPECT_EQ(message(f), "field.removed_poles[0] = -1 must be an index below the 60 poles");
  f.removed_poles = {4, 7, 4};
  EXPECT_EQ(message(f), "field.removed_poles[2] = 4 removes a pole already removed");
  Field walls = Field::rules_2001();
  walls.removed_poles = {0};
  EXPECT_EQ(message(walls), "field.removed_poles[0] = 0 names a pole, but this field has none");
}

TEST(Field, ScenarioFilesRemovePoles) {
  const auto parse = [](const std::string& text) {
    return csf::sim::parse_scenario_string(text, "poles.toml");
  };
  auto every = parse("[field]\nvariant = \"2002\"\nremove_every_other_pole = true\n");
  ASSERT_TRUE(every.ok()) << every.problems.front().message;
  EXPECT_EQ(every.scenario->world.field.removed_poles.size(), 30u);
  EXPECT_EQ(every.scenario->world.field.poles().size(), 30u);
  auto listed = parse("[field]\nvariant = \"2002\"\nremoved_poles = [0, 5, 17]\n");
  ASSERT_TRUE(listed.ok()) << listed.problems.front().message;
  EXPECT_EQ(listed.scenario->world.field.removed_poles, (std::vector<int>{0, 5, 17}));

  const auto first_problem = [&](const std::string& text) -> std::string {
    const auto parsed = parse(text);
    return parsed.ok() ? "no problem" : parsed.problems.front().message;
  };
  EXPECT_NE(first_problem("[field]\nvariant = \"2002\"\nremoved_poles = [1, 99]\n")
                .find("field.removed_poles[1] = 99 must be an index below the 60 poles"),
            std::string::npos);
  EXPECT_NE(first_problem("[field]\nvariant = \"2002\"\nremoved_poles = [1, -2]\n")
                .find("'field.removed_poles' must be an array of pole indices"),
            std::string::npos);
  EXPECT_NE(first_problem("[field]\nremove_every_other_pole = true\n").find("needs the pole field"),
            std::string::npos);
  EXPECT_NE(first_problem("[field]\nvariant = \"2002\"\nremove_every_other_pole = true\n"
                          "removed_poles = [1]\n")
                .find("exclude each other"),
            std::string::npos);
}

TEST(NearestExit, LeavesAPenaltyAreaByTheNearestSideButNeverThroughTheGoalLine) {
  const Field f = Field::rules_2001();
  const csf::sim::Rect own = f.penalty_area(End::own);  // x in [−4.5, −3.5], |y| ≤ 1.5
  // Deep by the goal line: the goal-line side is nearest but off the field; the front wins.
  const Eigen::Vector2d deep = csf::sim::nearest_exit(f, own, 0.3, 0.3, {-4.4, 0.0});
  EXPECT_NEAR(deep.x(), -3.2, 1e-12);
  EXPECT_NEAR(deep.y(), 0.0, 1e-12);
  // Near the +y side: out sideways.
  const Eigen::Vector2d side = csf::sim::nearest_exit(f, own, 0.3, 0.3, {-4.0, 1.4});
  EXPECT_NEAR(side.x(), -4.0, 1e-12);
  EXPECT_NEAR(side.y(), 1.8, 1e-12);
  // Outside the grown area already: unchanged.
  const Eigen::Vector2d out = csf::sim::nearest_exit(f, own, 0.3, 0.3, {-3.0, 0.2});
  EXPECT_EQ(out, Eigen::Vector2d(-3.0, 0.2));
  // An inset that leaves no side on the field: unchanged too.
  const Eigen::Vector2d none = csf::sim::nearest_exit(f, own, 0.3, 5.0, {-4.0, 0.0});
  EXPECT_EQ(none, Eigen::Vector2d(-4.0, 0.0));
}

}  // namespace

TEST(FieldOfRules, NamesTheYearsAndRefusesOthers) {
  EXPECT_EQ(csf::sim::Field::of_rules("2001").boundary, csf::sim::Boundary::walls);
  EXPECT_EQ(csf::sim::Field::of_rules("2002").boundary, csf::sim::Boundary::poles);
  try {
    (void)csf::sim::Field::of_rules("2003");
    FAIL() << "no error";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::parameter_range);
    EXPECT_STREQ(e.what(), "field = '2003' must be 2001 (walls) or 2002 (poles)");
  }
}
