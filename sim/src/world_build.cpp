// Building the Box2D world from the configuration: the field's walls and poles, the ball, the
// robots; and the placement checks (outside the field, overlapping a wall, a robot, the ball).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <csf/error.hpp>

#include <box2d/b2_distance.h>

#include "checks.hpp"
#include "world_impl.hpp"

namespace csf::sim {
namespace {

b2Vec2 vec(double x, double y) {
  return {static_cast<float>(x), static_cast<float>(y)};
}

b2Transform transform_of(const csf::model::Pose2D& pose) {
  return b2Transform(vec(pose.x, pose.y), b2Rot(static_cast<float>(pose.theta)));
}

// True if the two shapes interpenetrate. Box2D's own overlap test counts the polygons' skin
// (b2_polygonRadius, 1 cm), which would call a ball resting against a robot "overlapping"; this
// measures the true shapes: polygon cores and circle radii.
bool shapes_overlap(const b2Shape& a, const b2Transform& xa, const b2Shape& b,
                    const b2Transform& xb) {
  b2DistanceInput input;
  input.proxyA.Set(&a, 0);
  input.proxyB.Set(&b, 0);
  input.transformA = xa;
  input.transformB = xb;
  input.useRadii = false;
  b2SimplexCache cache;
  cache.count = 0;
  b2DistanceOutput output;
  b2Distance(&output, &cache, &input);
  const float ra = a.GetType() == b2Shape::e_circle ? a.m_radius : 0.0f;
  const float rb = b.GetType() == b2Shape::e_circle ? b.m_radius : 0.0f;
  if (ra + rb == 0.0f) return output.distance < 1e-6f;  // two polygons: cores touch
  return output.distance < ra + rb - 1e-4f;             // allow 0.1 mm of touching
}

b2PolygonShape body_box(const RobotConfig& rc) {
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(rc.length / 2), static_cast<float>(rc.width / 2));
  return box;
}

std::string label_of(int index, const RobotConfig& rc) {
  return rc.name.empty() ? fmt::format("robot {}", index)
                         : fmt::format("robot {} '{}'", index, rc.name);
}

}  // namespace

World::Impl::Impl(WorldConfig c) : config(std::move(c)) {
  validate_world(config);
  steps_per_cycle = std::llround(config.control_period_s / config.physics_step_s);
  world.SetAllowSleeping(true);
  world.SetContinuousPhysics(config.continuous_collision);
  world.SetContactListener(&materials);
  build_field();
  build_ball();
  std::vector<RobotConfig> initial = std::move(config.robots);
  config.robots.clear();
  for (RobotConfig& rc : initial) add_robot(std::move(rc));
}

void World::Impl::build_field() {
  b2BodyDef def;
  def.type = b2_staticBody;
  statics = world.CreateBody(&def);
  b2FixtureDef fixture;
  fixture.userData.pointer = kWallTag;
  for (const Rect& r : config.field.wall_blocks()) {
    b2PolygonShape box;
    const Eigen::Vector2d c = r.centre();
    box.SetAsBox(static_cast<float>((r.x_max - r.x_min) / 2),
                 static_cast<float>((r.y_max - r.y_min) / 2), vec(c.x(), c.y()), 0.0f);
    fixture.shape = &box;
    statics->CreateFixture(&fixture);
  }
  for (const Pole& p : config.field.poles()) {
    b2CircleShape circle;
    circle.m_p = vec(p.centre.x(), p.centre.y());
    circle.m_radius = static_cast<float>(p.radius);
    fixture.shape = &circle;
    statics->CreateFixture(&fixture);
  }
}

void World::Impl::build_ball() {
  const BallConfig& bc = config.ball;
  b2BodyDef def;
  def.type = b2_dynamicBody;
  // Seen from above, a disc's spin about the vertical axis is not the ball's rolling; fixed
  // rotation keeps wall friction from turning tangential speed into meaningless spin.
  def.fixedRotation = true;
  ball = world.CreateBody(&def);
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(bc.radius);
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.density = static_cast<float>(bc.mass / (std::numbers::pi * bc.radius * bc.radius));
  fixture.userData.pointer = kBallTag;
  ball->CreateFixture(&fixture);
  check_ball_spot(config.ball_position.x(), config.ball_position.y());
  ball->SetTransform(vec(config.ball_position.x(), config.ball_position.y()), 0.0f);
  ball->SetLinearVelocity(vec(config.ball_velocity.x(), config.ball_velocity.y()));
}

int World::Impl::add_robot(RobotConfig rc) {
  const int index = static_cast<int>(robots.size());
  SimRobot robot;
  robot.label = label_of(index, rc);
  validate_robot(rc, config.ball, robot.label + ": ");
  check_robot_pose(index, rc, rc.pose);

  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = vec(rc.pose.x, rc.pose.y);
  def.angle = static_cast<float>(rc.pose.theta);
  robot.body = world.CreateBody(&def);
  const b2PolygonShape box = body_box(rc);
  b2FixtureDef fixture;
  fixture.shape = &box;
  fixture.density = static_cast<float>(rc.mass / (rc.length * rc.width));
  fixture.userData.pointer = kRobotTag + static_cast<std::uintptr_t>(index);
  robot.body->CreateFixture(&fixture);
  robot.config = rc;
  robot.velocity_frame = def.angle;
  robots.push_back(std::move(robot));
  config.robots.push_back(std::move(rc));
  return index;
}

void World::Impl::set_flipper_fixtures(SimRobot& robot, bool closed) {
  if (closed == (robot.flipper_left != nullptr)) return;
  if (!closed) {
    robot.body->DestroyFixture(robot.flipper_left);
    robot.body->DestroyFixture(robot.flipper_right);
    robot.flipper_left = robot.flipper_right = nullptr;
    return;
  }
  const RobotConfig& rc = robot.config;
  const FlipperConfig& f = rc.flippers;
  const double cx = rc.length / 2 + f.length / 2, cy = f.mouth_width / 2 + f.thickness / 2;
  b2FixtureDef fixture;
  // No density: lowering the flippers must not change the robot's mass (nor its motion).
  fixture.density = 0.0f;
  fixture.userData.pointer = robot.body->GetFixtureList()->GetUserData().pointer;
  b2PolygonShape bar;
  bar.SetAsBox(static_cast<float>(f.length / 2), static_cast<float>(f.thickness / 2), vec(cx, cy),
               0.0f);
  fixture.shape = &bar;
  robot.flipper_left = robot.body->CreateFixture(&fixture);
  bar.SetAsBox(static_cast<float>(f.length / 2), static_cast<float>(f.thickness / 2), vec(cx, -cy),
               0.0f);
  robot.flipper_right = robot.body->CreateFixture(&fixture);
}

void World::Impl::check_robot_pose(int index, const RobotConfig& rc,
                                   const csf::model::Pose2D& pose) const {
  const std::string who = label_of(index, rc);
  check(std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.theta), who + ": ",
        "pose.x", pose.x, "and pose.y, pose.theta must be finite");
  const Field& field = config.field;
  if (!field.inside_bounds({pose.x, pose.y})) {
    const Rect b = field.boundary == Boundary::poles ? field.outer_bounds() : field.playing_area();
    throw Error(ErrorCode::config_invalid,
                fmt::format("{}: pose ({}, {}) is outside the field (x in [{}, {}], y in [{}, {}] "
                            "m{})",
                            who, pose.x, pose.y, b.x_min, b.x_max, b.y_min, b.y_max,
                            field.boundary == Boundary::walls ? ", or inside a goal" : ""));
  }
  const b2PolygonShape box = body_box(rc);
  const b2Transform xf = transform_of(pose);
  for (const b2Fixture* f = statics->GetFixtureList(); f != nullptr; f = f->GetNext()) {
    if (shapes_overlap(box, xf, *f->GetShape(), statics->GetTransform())) {
      throw Error(
          ErrorCode::config_invalid,
          fmt::format("{}: pose ({}, {}, {}) puts its footprint into a {}", who, pose.x, pose.y,
                      pose.theta, f->GetShape()->GetType() == b2Shape::e_circle ? "pole" : "wall"));
    }
  }
  for (std::size_t j = 0; j < robots.size(); ++j) {
    if (static_cast<int>(j) == index) continue;
    const SimRobot& other = robots[j];
    for (const b2Fixture* f = other.body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      if (shapes_overlap(box, xf, *f->GetShape(), other.body->GetTransform())) {
        const b2Vec2 p = other.body->GetPosition();
        throw Error(ErrorCode::config_invalid,
                    fmt::format("{}: pose ({}, {}, {}) overlaps {} at ({}, {})", who, pose.x,
                                pose.y, pose.theta, other.label, p.x, p.y));
      }
    }
  }
  const b2Fixture* bf = ball->GetFixtureList();
  if (shapes_overlap(box, xf, *bf->GetShape(), ball->GetTransform())) {
    const b2Vec2 p = ball->GetPosition();
    throw Error(ErrorCode::config_invalid,
                fmt::format("{}: pose ({}, {}, {}) overlaps the ball at ({}, {})", who, pose.x,
                            pose.y, pose.theta, p.x, p.y));
  }
}

void World::Impl::check_ball_spot(double x, double y) const {
  check(std::isfinite(x) && std::isfinite(y), "", "ball position x", x, "and y must be finite");
  const Field& field = config.field;
  if (!field.inside_bounds({x, y})) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("ball position ({}, {}) is outside the field", x, y));
  }
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(config.ball.radius);
  const b2Transform xf(vec(x, y), b2Rot(0.0f));
  for (const b2Fixture* f = statics->GetFixtureList(); f != nullptr; f = f->GetNext()) {
    if (shapes_overlap(circle, xf, *f->GetShape(), statics->GetTransform())) {
      throw Error(ErrorCode::config_invalid,
                  fmt::format("ball position ({}, {}) is inside a wall or pole", x, y));
    }
  }
  for (const SimRobot& r : robots) {
    for (const b2Fixture* f = r.body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      if (shapes_overlap(circle, xf, *f->GetShape(), r.body->GetTransform())) {
        throw Error(ErrorCode::config_invalid,
                    fmt::format("ball position ({}, {}) is inside {}", x, y, r.label));
      }
    }
  }
}

}  // namespace csf::sim
