// Pictures of the simulated world: sizes and pixel mapping, and that rendered PNGs show each
// thing in its colour where to_pixel says it is (read back with csf::sim::pixel_at).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <sstream>
#include <string>

#include <csf/error.hpp>
#include <csf/sim/render.hpp>
#include <csf/sim/scenario.hpp>
#include <csf/sim/world.hpp>

namespace {

namespace fs = std::filesystem;
using csf::model::Pose2D;
using csf::sim::Colour;
using csf::sim::Field;
using csf::sim::RenderOptions;
using csf::sim::Scene;
using csf::sim::Snapshot;
using csf::sim::Team;
using csf::sim::WorldConfig;
namespace colours = csf::sim::colours;

// A fresh directory per test, removed afterwards.
class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("csf_render_") + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  fs::path file(const std::string& name) const { return dir_ / name; }

  fs::path dir_;
};

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The colour of the pixel containing world point p.
Colour colour_at(const fs::path& png, const Field& field, const Eigen::Vector2d& p,
                 const RenderOptions& options = {}) {
  const Eigen::Vector2d q = csf::sim::to_pixel(field, p, options);
  const auto c = csf::sim::pixel_at(png, static_cast<int>(std::floor(q.x())),
                                    static_cast<int>(std::floor(q.y())));
  EXPECT_TRUE(c.has_value()) << png << " at " << q.transpose();
  return c.value_or(Colour{-1, -1, -1, -1});
}

// Equal within PNG quantisation (8 bits a channel) and a little anti-aliasing.
::testing::AssertionResult same_colour(const Colour& got, const Colour& want,
                                       double tolerance = 2.5 / 255) {
  if (std::abs(got.r - want.r) <= tolerance && std::abs(got.g - want.g) <= tolerance &&
      std::abs(got.b - want.b) <= tolerance) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "got (" << got.r << ", " << got.g << ", " << got.b << "), want (" << want.r << ", "
         << want.g << ", " << want.b << ")";
}

csf::sim::RobotConfig robot(const char* name, Team team, double x, double y, double theta) {
  csf::sim::RobotConfig rc;
  rc.name = name;
  rc.team = team;
  rc.pose = {x, y, theta};
  return rc;
}

RenderOptions scale(double pixels_per_metre) {
  RenderOptions o;
  o.pixels_per_metre = pixels_per_metre;
  return o;
}
RenderOptions labelled(bool labels, const std::string& title = "") {
  RenderOptions o;
  o.labels = labels;
  o.title = title;
  return o;
}
RenderOptions titled(const std::string& title) {
  return labelled(true, title);
}

csf::sim::Layer layer(const char* name, Colour colour) {
  csf::sim::Layer l;
  l.name = name;
  l.colour = colour;
  return l;
}

Eigen::Vector2d local_point(const Pose2D& pose, double x, double y) {
  return (pose * Pose2D{x, y, 0.0}).position();
}

// Two robots and the ball on the 2001 field.
WorldConfig two_robot_config() {
  WorldConfig config;
  config.robots.push_back(robot("own-1", Team::own, -1.5, 1.0, 0.4));
  config.robots.push_back(robot("opp-1", Team::opponent, 1.5, -1.0, 2.5));
  config.ball_position = {0.6, 0.4};
  return config;
}

TEST_F(RenderTest, PictureSizeOfThe2001FieldAt80PixelsPerMetre) {
  // 9 × 5 m, goals 0.5 m deep, walls 0.2 m: 10.4 × 5.4 m, plus 0.3 m all round.
  const auto size = csf::sim::picture_size(Field::rules_2001());
  EXPECT_EQ(size.width, 880);
  EXPECT_EQ(size.height, 480);
  const auto half = csf::sim::picture_size(Field::rules_2001(), scale(40.0));
  EXPECT_EQ(half.width, 440);
  EXPECT_EQ(half.height, 240);
  // 2002: the hall barrier 1 m outside the lines, 0.2 m thick.
  const auto poles = csf::sim::picture_size(Field::rules_2002());
  EXPECT_EQ(poles.width, 960);
  EXPECT_EQ(poles.height, 640);
}

TEST_F(RenderTest, BadScaleIsAConfigError) {
  try {
    (void)csf::sim::picture_size(Field::rules_2001(), scale(0.0));
    FAIL() << "expected csf::Error";
  } catch (const csf::Error& e) {
    EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
    EXPECT_NE(std::string(e.what()).find("pixels_per_metre"), std::string::npos) << e.what();
  }
}

TEST_F(RenderTest, ToPixelPutsTheCentreSpotInTheMiddleAndYUp) {
  const Field field = Field::rules_2001();
  const auto size = csf::sim::picture_size(field);
  const Eigen::Vector2d centre = csf::sim::to_pixel(field, {0.0, 0.0});
  EXPECT_DOUBLE_EQ(centre.x(), size.width / 2.0);
  EXPECT_DOUBLE_EQ(centre.y(), size.height / 2.0);
  const Eigen::Vector2d up = csf::sim::to_pixel(field, {0.0, 1.0});
  EXPECT_DOUBLE_EQ(up.x(), centre.x());
  EXPECT_DOUBLE_EQ(up.y(), centre.y() - 80.0);  // +y is up: fewer pixels from the top
  const Eigen::Vector2d right = csf::sim::to_pixel(field, {1.0, 0.0});
  EXPECT_DOUBLE_EQ(right.x(), centre.x() + 80.0);
  EXPECT_DOUBLE_EQ(right.y(), centre.y());
  // The far corner of the opponent goal's back wall is inside the picture, the margin beyond.
  const Eigen::Vector2d corner = csf::sim::to_pixel(field, {5.2, 2.7});
  EXPECT_DOUBLE_EQ(corner.x(), size.width - 24.0);
  EXPECT_DOUBLE_EQ(corner.y(), 24.0);
}

TEST_F(RenderTest, SceneOfCopiesFieldBallAndRobotLooks) {
  WorldConfig config = two_robot_config();
  config.robots.push_back(robot("", Team::own, 0.0, -2.0, 0.0));
  config.robots.back().length = 0.5;
  config.robots.back().width = 0.4;
  const Scene scene = csf::sim::scene_of(config);
  EXPECT_EQ(scene.field.boundary, csf::sim::Boundary::walls);
  EXPECT_DOUBLE_EQ(scene.ball_radius, config.ball.radius);
  ASSERT_EQ(scene.robots.size(), 3u);
  EXPECT_EQ(scene.robots[0].name, "own-1");
  EXPECT_EQ(scene.robots[1].team, Team::opponent);
  EXPECT_EQ(scene.robots[2].name, "robot 2");
  EXPECT_DOUBLE_EQ(scene.robots[2].length, 0.5);
  EXPECT_DOUBLE_EQ(scene.robots[2].width, 0.4);
}

TEST_F(RenderTest, StatePngShowsEachThingInItsColour) {
  const WorldConfig config = two_robot_config();
  const csf::sim::World world(config);
  const Scene scene = csf::sim::scene_of(config);
  const Snapshot state = csf::sim::snapshot(world);
  const fs::path png = file("state.png");
  csf::sim::render_state_png(scene, state, {}, png, titled("two robots, t = 0 s"));

  const Field& field = scene.field;
  EXPECT_TRUE(same_colour(colour_at(png, field, {state.ball.x, state.ball.y}), colours::ball));
  // Behind the centre, clear of the heading tick and the outline.
  EXPECT_TRUE(
      same_colour(colour_at(png, field, local_point(state.robots[0], -0.12, 0.05)), colours::own));
  EXPECT_TRUE(same_colour(colour_at(png, field, local_point(state.robots[1], -0.12, 0.05)),
                          colours::opponent));
  EXPECT_TRUE(same_colour(colour_at(png, field, {2.5, 1.6}), colours::carpet));
  EXPECT_TRUE(same_colour(colour_at(png, field, {-3.0, -1.8}), colours::carpet));
  // The own goal (−x) is yellow, the opponent goal blue (the field's default colours).
  EXPECT_TRUE(same_colour(colour_at(png, field, {-4.75, 0.0}), colours::yellow_goal));
  EXPECT_TRUE(same_colour(colour_at(png, field, {4.75, 0.0}), colours::blue_goal));
  // A white line: the centre line, away from the centre circle and the robots.
  EXPECT_TRUE(same_colour(colour_at(png, field, {0.0, -2.0}), colours::line));
  // A boundary wall, and outside the walls.
  EXPECT_TRUE(same_colour(colour_at(png, field, {0.0, 2.6}), colours::wall));
  EXPECT_TRUE(same_colour(colour_at(png, field, {4.9, 2.3}), colours::background));
}

TEST_F(RenderTest, GoalColoursFollowTheField) {
  WorldConfig config;
  config.field.opponent_goal_colour = csf::sim::GoalColour::yellow;
  const csf::sim::World world(config);
  const fs::path png = file("swapped.png");
  csf::sim::render_state_png(csf::sim::scene_of(config), csf::sim::snapshot(world), {}, png);
  EXPECT_TRUE(same_colour(colour_at(png, config.field, {-4.75, 0.0}), colours::blue_goal));
  EXPECT_TRUE(same_colour(colour_at(png, config.field, {4.75, 0.0}), colours::yellow_goal));
}

TEST_F(RenderTest, RobotsAreOrientedBoxesWithAHeadingTick) {
  WorldConfig config;
  config.robots.push_back(robot("up", Team::own, -2.0, 0.0, std::numbers::pi / 2));
  config.ball_position = {2.0, -1.5};
  const csf::sim::World world(config);
  const Snapshot state = csf::sim::snapshot(world);
  const fs::path png = file("heading.png");
  csf::sim::render_state_png(csf::sim::scene_of(config), state, {}, png, labelled(false));
  const Field& field = config.field;
  const Pose2D& pose = state.robots[0];
  // Facing +y: the box covers the robot's rear left, not the carpet 0.3 m to its right (+x).
  EXPECT_TRUE(same_colour(colour_at(png, field, local_point(pose, -0.17, 0.1)), colours::own));
  EXPECT_TRUE(same_colour(colour_at(png, field, local_point(pose, 0.0, -0.3)), colours::carpet));
  // The tick sticks out in front (dark), nothing sticks out behind (carpet).
  const Colour front = colour_at(png, field, local_point(pose, 0.225 + 0.07, 0.0));
  EXPECT_LT(front.r + front.g + front.b, 0.6) << front.r << " " << front.g << " " << front.b;
  EXPECT_TRUE(same_colour(colour_at(png, field, local_point(pose, -0.3, 0.0)), colours::carpet));
}

TEST_F(RenderTest, LabelsAndTitleAreDrawn) {
  const WorldConfig config = two_robot_config();
  const csf::sim::World world(config);
  const Scene scene = csf::sim::scene_of(config);
  const Snapshot state = csf::sim::snapshot(world);
  csf::sim::render_state_png(scene, state, {}, file("plain.png"), labelled(false));
  csf::sim::render_state_png(scene, state, {}, file("labels.png"), labelled(true));
  csf::sim::render_state_png(scene, state, {}, file("title.png"), labelled(false, "kick-off"));
  const std::string plain = read_all(file("plain.png"));
  EXPECT_NE(plain, read_all(file("labels.png")));
  EXPECT_NE(plain, read_all(file("title.png")));
  // A label is dark text above right of its robot: some pixel there is dark with labels only.
  const auto dark_pixels = [&](const fs::path& png) {
    const auto picture = csf::sim::read_png(png);
    EXPECT_TRUE(picture.has_value()) << png;
    if (!picture) return -1;
    const Eigen::Vector2d c = csf::sim::to_pixel(scene.field, state.robots[0].position());
    int dark = 0;
    for (int dx = 25; dx < 70; ++dx) {
      for (int dy = -35; dy < -15; ++dy) {
        const auto p = picture->at(static_cast<int>(c.x()) + dx, static_cast<int>(c.y()) + dy);
        if (p && p->r + p->g + p->b < 0.5) ++dark;
      }
    }
    return dark;
  };
  EXPECT_EQ(dark_pixels(file("plain.png")), 0);
  EXPECT_GT(dark_pixels(file("labels.png")), 10);
}

TEST_F(RenderTest, LayersAreDrawnOnTopInTheirColours) {
  const WorldConfig config = two_robot_config();
  const csf::sim::World world(config);
  const Scene scene = csf::sim::scene_of(config);
  const Snapshot state = csf::sim::snapshot(world);
  csf::sim::Layer percepts = layer("percepts", {0.2, 0.3, 1.0, 1.0});
  percepts.points = {{-2.5, -1.5}, {state.ball.x, state.ball.y}};
  percepts.point_radius_m = 0.06;
  csf::sim::Layer beams = layer("laser", {1.0, 1.0, 0.0, 1.0});
  beams.line_width_m = 0.03;
  beams.segments = {{{-1.0, -2.0}, {1.0, -2.0}}};  // crosses the centre line
  const fs::path png = file("layers.png");
  csf::sim::render_state_png(scene, state, {beams, percepts}, png);
  EXPECT_TRUE(same_colour(colour_at(png, scene.field, {-2.5, -1.5}), percepts.colour));
  // On top of the ball, and of the white line.
  EXPECT_TRUE(
      same_colour(colour_at(png, scene.field, {state.ball.x, state.ball.y}), percepts.colour));
  EXPECT_TRUE(same_colour(colour_at(png, scene.field, {0.0, -2.0}), beams.colour));
  EXPECT_TRUE(same_colour(colour_at(png, scene.field, {-0.5, -2.0}), beams.colour));

  // A translucent layer blends with what is under it.
  csf::sim::Layer faint = layer("faint", {1.0, 0.0, 0.0, 0.5});
  faint.points = {{2.5, 1.6}};
  csf::sim::render_state_png(scene, state, {faint}, file("faint.png"));
  const Colour want = {(1.0 + colours::carpet.r) / 2, colours::carpet.g / 2, colours::carpet.b / 2};
  EXPECT_TRUE(same_colour(colour_at(file("faint.png"), scene.field, {2.5, 1.6}), want, 3.0 / 255));
}

TEST_F(RenderTest, HeatmapCellsAreOpaqueInProportionToTheirValue) {
  WorldConfig config = two_robot_config();
  config.ball_position = {3.0, 2.0};
  const csf::sim::World world(config);
  const Scene scene = csf::sim::scene_of(config);
  csf::sim::Layer grid = layer("grid", {1.0, 1.0, 0.0, 1.0});
  // 4 × 2 cells of 0.5 m from (-1, -1): the peak cell (3, 1) covers [0.5, 1] × [-0.5, 0].
  grid.heatmap = csf::sim::Heatmap{.x_min = -1.0,
                                   .y_min = -1.0,
                                   .cell = 0.5,
                                   .columns = 4,
                                   .rows = 2,
                                   .values = {0, 0, 0, 0, 0, 0, 0.5, 1.0}};
  const fs::path png = file("heat.png");
  csf::sim::render_state_png(scene, csf::sim::snapshot(world), {grid}, png, labelled(false));
  EXPECT_TRUE(same_colour(colour_at(png, scene.field, {0.75, -0.25}), grid.colour));
  // Half the peak: half yellow over the carpet.
  const Colour half = {(1.0 + colours::carpet.r) / 2, (1.0 + colours::carpet.g) / 2,
                       colours::carpet.b / 2};
  EXPECT_TRUE(same_colour(colour_at(png, scene.field, {0.25, -0.25}), half, 3.0 / 255));
  // A zero cell and the world outside the grid show the carpet.
  EXPECT_TRUE(same_colour(colour_at(png, scene.field, {-0.75, -0.75}), colours::carpet));
  EXPECT_TRUE(same_colour(colour_at(png, scene.field, {1.25, -0.25}), colours::carpet));
  // gamma 0.5: the half cell shows at √0.5 of the colour.
  grid.heatmap->gamma = 0.5;
  csf::sim::render_state_png(scene, csf::sim::snapshot(world), {grid}, file("gamma.png"),
                             labelled(false));
  const double a = std::sqrt(0.5);
  const Colour lifted = {a + (1 - a) * colours::carpet.r, a + (1 - a) * colours::carpet.g,
                         (1 - a) * colours::carpet.b};
  EXPECT_TRUE(
      same_colour(colour_at(file("gamma.png"), scene.field, {0.25, -0.25}), lifted, 3.0 / 255));
  // The robots are drawn over the heat map.
  csf::sim::Layer everywhere = layer("everywhere", {1.0, 1.0, 0.0, 1.0});
  everywhere.heatmap = csf::sim::Heatmap{.x_min = -4.5,
                                         .y_min = -2.5,
                                         .cell = 0.1,
                                         .columns = 90,
                                         .rows = 50,
                                         .values = std::vector<double>(4500, 1.0)};
  csf::sim::render_state_png(scene, csf::sim::snapshot(world), {everywhere}, file("all.png"));
  EXPECT_FALSE(
      same_colour(colour_at(file("all.png"), scene.field, {-1.5, 1.0}), everywhere.colour));
  EXPECT_TRUE(same_colour(colour_at(file("all.png"), scene.field, {2.0, 0.0}), everywhere.colour));
}

TEST_F(RenderTest, TheBallCanBeLeftOut) {
  const WorldConfig config = two_robot_config();
  const csf::sim::World world(config);
  const Scene scene = csf::sim::scene_of(config);
  RenderOptions no_ball = labelled(false);
  no_ball.ball = false;
  csf::sim::render_state_png(scene, csf::sim::snapshot(world), {}, file("no_ball.png"), no_ball);
  EXPECT_TRUE(
      same_colour(colour_at(file("no_ball.png"), scene.field, {0.6, 0.4}), colours::carpet));
}

TEST_F(RenderTest, MalformedHeatmapIsAClearErrorAndWritesNothing) {
  const WorldConfig config = two_robot_config();
  const csf::sim::World world(config);
  const Scene scene = csf::sim::scene_of(config);
  csf::sim::Layer grid = layer("grid", {1.0, 1.0, 0.0, 1.0});
  grid.heatmap = csf::sim::Heatmap{.cell = 0.5, .columns = 4, .rows = 2, .values = {1.0, 2.0}};
  for (const char* name : {"bad.png", "bad.svg"}) {
    const fs::path out = file(name);
    try {
      if (out.extension() == ".png") {
        csf::sim::render_state_png(scene, csf::sim::snapshot(world), {grid}, out);
      } else {
        csf::sim::render_state_svg(scene, csf::sim::snapshot(world), {grid}, out);
      }
      ADD_FAILURE() << "no error for " << name;
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::config_invalid);
      EXPECT_NE(std::string(e.what()).find("layer 'grid': heat map has 2 values for 4 × 2 cells"),
                std::string::npos)
          << e.what();
    }
    EXPECT_FALSE(fs::exists(out)) << name;
  }
  grid.heatmap->values = {0, 0, 0, 0, 0, 0, -1.0, 0};
  EXPECT_THROW(
      csf::sim::render_state_png(scene, csf::sim::snapshot(world), {grid}, file("neg.png")),
      csf::Error);
}

TEST_F(RenderTest, SvgIsWritten) {
  const WorldConfig config = two_robot_config();
  const csf::sim::World world(config);
  const Scene scene = csf::sim::scene_of(config);
  csf::sim::render_state_svg(scene, csf::sim::snapshot(world), {}, file("state.svg"),
                             titled("svg"));
  csf::sim::render_trace_svg(scene, {csf::sim::snapshot(world)}, file("trace.svg"));
  for (const char* name : {"state.svg", "trace.svg"}) {
    const std::string svg = read_all(file(name));
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << name;
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
    EXPECT_NE(svg.find("width=\"880"), std::string::npos) << name;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << name;
    // Cairo's process-wide surface counter is renumbered: the same picture, the same bytes.
    EXPECT_NE(svg.find("id=\"surface1\""), std::string::npos) << name;
  }
}

// A robot driving straight along y = 1 and the ball rolling along y = −1.
std::vector<Snapshot> straight_run(WorldConfig& config) {
  config.robots.push_back(robot("runner", Team::own, -3.0, 1.0, 0.0));
  config.robots.push_back(robot("still", Team::opponent, 2.5, 1.5, std::numbers::pi));
  config.ball_position = {-2.0, -1.0};
  config.ball_velocity = {1.2, 0.0};
  csf::sim::World world(config);
  std::vector<Snapshot> run{csf::sim::snapshot(world)};
  for (int cycle = 0; cycle < 40; ++cycle) {
    csf::model::MotionCommand command;
    command.v = 0.8;
    world.set_command(0, command);
    world.step_cycle();
    run.push_back(csf::sim::snapshot(world));
  }
  return run;
}

TEST_F(RenderTest, TracePngShowsARobotsPathInItsTeamColour) {
  WorldConfig config;
  const std::vector<Snapshot> run = straight_run(config);
  const Scene scene = csf::sim::scene_of(config);
  const double end_x = run.back().robots[0].x;
  ASSERT_GT(end_x, -0.5);  // it got somewhere
  ASSERT_NEAR(run.back().robots[0].y, 1.0, 1e-3);
  const fs::path png = file("trace.png");
  csf::sim::render_trace_png(scene, run, png, titled("straight run"));
  // The first own robot's shade is the team colour itself.
  EXPECT_TRUE(same_colour(csf::sim::trace_colour(scene, 0), colours::own, 1e-12));
  for (double x = -2.6; x < end_x - 0.4; x += 0.25) {
    EXPECT_TRUE(same_colour(colour_at(png, scene.field, {x, 1.0}), colours::own)) << "x = " << x;
  }
  // Off the path: the faded carpet, not the team colour.
  EXPECT_FALSE(same_colour(colour_at(png, scene.field, {-1.5, 0.5}), colours::own, 0.1));
  // The start is a hollow circle: its rim is in the path's colour, its inside on the path too,
  // but beside the path inside the circle it is empty.
  EXPECT_TRUE(same_colour(colour_at(png, scene.field, {-3.0, 1.12}), colours::own));
  EXPECT_FALSE(same_colour(colour_at(png, scene.field, {-3.0, 1.06}), colours::own, 0.1));
  // The end is the robot's box.
  EXPECT_TRUE(same_colour(
      colour_at(png, scene.field, local_point(run.back().robots[0], -0.15, 0.12)), colours::own));
  // The robot that stood still is its box in the opponent colour.
  EXPECT_TRUE(
      same_colour(colour_at(png, scene.field, local_point(run.back().robots[1], -0.12, 0.05)),
                  colours::opponent));
  // The ball's path, with its dots, and the ball at the end.
  EXPECT_TRUE(same_colour(colour_at(png, scene.field, {-1.5, -1.0}), colours::ball));
  EXPECT_TRUE(same_colour(colour_at(png, scene.field, {run.back().ball.x, run.back().ball.y}),
                          colours::ball));
}

TEST_F(RenderTest, TraceUnderlaysAreDrawnUnderThePaths) {
  // A red bar across the robot's path along y = 1: red beside the path, the path over it.
  WorldConfig config;
  const std::vector<Snapshot> run = straight_run(config);
  const Scene scene = csf::sim::scene_of(config);
  csf::sim::Layer bar;
  bar.colour = {1.0, 0.0, 0.0, 1.0};
  bar.line_width_m = 0.08;
  bar.segments.push_back({{-2.0, 0.5}, {-2.0, 1.5}});
  const fs::path png = file("underlay.png");
  csf::sim::render_trace_png(scene, run, {bar}, png);
  EXPECT_TRUE(same_colour(colour_at(png, scene.field, {-2.0, 0.7}), bar.colour));
  EXPECT_TRUE(same_colour(colour_at(png, scene.field, {-2.0, 1.3}), bar.colour));
  EXPECT_TRUE(same_colour(colour_at(png, scene.field, {-2.0, 1.0}), colours::own));
  // Without the underlay the same picture as the plain trace.
  csf::sim::render_trace_png(scene, run, {}, file("a.png"));
  csf::sim::render_trace_png(scene, run, file("b.png"));
  EXPECT_EQ(read_all(file("a.png")), read_all(file("b.png")));
}

TEST_F(RenderTest, TeamMatesGetDistinctShades) {
  WorldConfig config;
  for (int i = 0; i < 4; ++i) {
    config.robots.push_back(robot("", Team::own, -3.0 + i, 0.5, 0.0));
    config.robots.push_back(robot("", Team::opponent, -3.0 + i, -0.5, 0.0));
  }
  const Scene scene = csf::sim::scene_of(config);
  EXPECT_TRUE(same_colour(csf::sim::trace_colour(scene, 1), colours::opponent, 1e-12));
  for (int a = 0; a < 8; ++a) {
    for (int b = a + 1; b < 8; ++b) {
      EXPECT_FALSE(
          same_colour(csf::sim::trace_colour(scene, a), csf::sim::trace_colour(scene, b), 0.08))
          << a << " vs " << b;
    }
  }
}

TEST_F(RenderTest, BallDotsMarkEverySecond) {
  WorldConfig config;
  config.ball_position = {-3.0, -1.5};
  config.ball_velocity = {0.0, 0.0};
  // A hand-made run: the ball steps 0.1 m every 0.1 s along y = −1.5, so dots at whole seconds
  // land every 1 m — at x = −3, −2, −1 and 0.
  std::vector<Snapshot> run;
  for (int i = 0; i <= 30; ++i) {
    Snapshot s;
    s.t = 0.1 * i;
    s.ball.x = -3.0 + 0.1 * i;
    s.ball.y = -1.5;
    run.push_back(s);
  }
  const Scene scene = csf::sim::scene_of(config);
  const fs::path png = file("dots.png");
  csf::sim::render_trace_png(scene, run, png);
  // A dot is wider than the path: 3 cm across it there is ball colour only at a dot.
  for (double x : {-3.0, -2.0, -1.0}) {
    EXPECT_TRUE(same_colour(colour_at(png, scene.field, {x, -1.5 + 0.03}), colours::ball))
        << "x = " << x;
  }
  EXPECT_FALSE(same_colour(colour_at(png, scene.field, {-2.5, -1.5 + 0.03}), colours::ball, 0.1));
}

TEST_F(RenderTest, TracePathsBreakWhereThingsWerePutSomewhere) {
  // The ball rolls along y = 1 for a second, then is placed at y = −1 (as a referee would) and
  // rolls on: no line joins the two pieces.
  WorldConfig config;
  std::vector<Snapshot> run;
  for (int i = 0; i <= 20; ++i) {
    Snapshot s;
    s.t = 0.1 * i;
    s.ball.x = -2.0 + 0.1 * i;
    s.ball.y = i <= 10 ? 1.0 : -1.0;
    run.push_back(s);
  }
  const Scene scene = csf::sim::scene_of(config);
  const fs::path png = file("jump.png");
  csf::sim::render_trace_png(scene, run, png);
  EXPECT_TRUE(same_colour(colour_at(png, scene.field, {-1.5, 1.0}), colours::ball));
  EXPECT_TRUE(same_colour(colour_at(png, scene.field, {-0.5, -1.0}), colours::ball));
  // Between them, where a line from (−1, 1) to (−0.9, −1) would run, there is no ball colour.
  const auto picture = csf::sim::read_png(png);
  ASSERT_TRUE(picture.has_value());
  int orange = 0;
  const Eigen::Vector2d from = csf::sim::to_pixel(scene.field, {-1.2, 0.5});
  const Eigen::Vector2d to = csf::sim::to_pixel(scene.field, {-0.7, -0.5});
  for (int x = static_cast<int>(from.x()); x <= static_cast<int>(to.x()); ++x) {
    for (int y = static_cast<int>(from.y()); y <= static_cast<int>(to.y()); ++y) {
      if (same_colour(picture->at(x, y).value(), colours::ball, 0.15)) ++orange;
    }
  }
  EXPECT_EQ(orange, 0);
}

TEST_F(RenderTest, WritingWhereNoDirectoryExistsIsAnIoError) {
  const WorldConfig config = two_robot_config();
  const csf::sim::World world(config);
  const Scene scene = csf::sim::scene_of(config);
  const Snapshot state = csf::sim::snapshot(world);
  const fs::path missing = file("no/such/dir");
  const auto expect_io = [](const fs::path& target, const auto& render) {
    try {
      render(target);
      ADD_FAILURE() << "expected csf::Error for " << target;
    } catch (const csf::Error& e) {
      EXPECT_EQ(e.code(), csf::ErrorCode::io);
      const std::string what = e.what();
      EXPECT_NE(what.find(target.string()), std::string::npos) << what;
      EXPECT_NE(what.find("cannot write picture"), std::string::npos) << what;
    }
    EXPECT_FALSE(fs::exists(target));
  };
  expect_io(missing / "state.png",
            [&](const fs::path& f) { csf::sim::render_state_png(scene, state, {}, f); });
  expect_io(missing / "state.svg",
            [&](const fs::path& f) { csf::sim::render_state_svg(scene, state, {}, f); });
  expect_io(missing / "trace.png",
            [&](const fs::path& f) { csf::sim::render_trace_png(scene, {state}, f); });
  expect_io(missing / "trace.svg",
            [&](const fs::path& f) { csf::sim::render_trace_svg(scene, {state}, f); });
}

TEST_F(RenderTest, SameInputsGiveTheSameBytes) {
  WorldConfig config;
  const std::vector<Snapshot> run = straight_run(config);
  const Scene scene = csf::sim::scene_of(config);
  const RenderOptions options = titled("determinism");
  csf::sim::render_state_png(scene, run.back(), {}, file("a.png"), options);
  csf::sim::render_state_png(scene, run.back(), {}, file("b.png"), options);
  csf::sim::render_trace_png(scene, run, file("ta.png"), options);
  csf::sim::render_trace_png(scene, run, file("tb.png"), options);
  csf::sim::render_state_svg(scene, run.back(), {}, file("a.svg"), options);
  csf::sim::render_state_svg(scene, run.back(), {}, file("b.svg"), options);
  const std::string a = read_all(file("a.png"));
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, read_all(file("b.png")));
  EXPECT_EQ(read_all(file("ta.png")), read_all(file("tb.png")));
  EXPECT_EQ(read_all(file("a.svg")), read_all(file("b.svg")));
  EXPECT_NE(a, read_all(file("ta.png")));
}

TEST_F(RenderTest, The2002FieldHasPolesAndNoBoundaryWalls) {
  WorldConfig config;
  config.field = Field::rules_2002();
  config.robots.push_back(robot("own-1", Team::own, -1.0, 0.0, 0.0));
  const csf::sim::World world(config);
  const Scene scene = csf::sim::scene_of(config);
  const fs::path png = file("poles.png");
  csf::sim::render_state_png(scene, csf::sim::snapshot(world), {}, png);
  const auto poles = config.field.poles();
  ASSERT_FALSE(poles.empty());
  for (std::size_t i = 0; i < poles.size(); i += 7) {
    EXPECT_TRUE(same_colour(colour_at(png, config.field, poles[i].centre), colours::pole))
        << "pole " << i << " at " << poles[i].centre.transpose();
  }
  // Where the 2001 side wall stood there is carpet (the runoff), as behind the end lines.
  EXPECT_TRUE(same_colour(colour_at(png, config.field, {0.0, 2.8}), colours::carpet));
  EXPECT_TRUE(same_colour(colour_at(png, config.field, {5.0, 2.0}), colours::carpet));
  // The goals stay, in their colours.
  EXPECT_TRUE(same_colour(colour_at(png, config.field, {-4.75, 0.0}), colours::yellow_goal));
  EXPECT_TRUE(same_colour(colour_at(png, config.field, {4.75, 0.0}), colours::blue_goal));
}

TEST_F(RenderTest, PixelAtReportsMissingFilesAndPixels) {
  EXPECT_FALSE(csf::sim::pixel_at(file("missing.png"), 0, 0).has_value());
  const csf::sim::World world(WorldConfig{});
  csf::sim::render_state_png(csf::sim::scene_of(WorldConfig{}), csf::sim::snapshot(world), {},
                             file("empty.png"));
  EXPECT_TRUE(csf::sim::pixel_at(file("empty.png"), 0, 0).has_value());
  EXPECT_TRUE(csf::sim::pixel_at(file("empty.png"), 879, 479).has_value());
  EXPECT_FALSE(csf::sim::pixel_at(file("empty.png"), 880, 0).has_value());
  EXPECT_FALSE(csf::sim::pixel_at(file("empty.png"), 0, -1).has_value());
}

}  // namespace
