// Field geometry of the 2001 (walls) and 2002 (poles) variants, and how the world builds it.
#include <gtest/gtest.h>

#include <cmath>

#include <csf/error.hpp>
#include <csf/sim/field.hpp>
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

}  // namespace
