// The World's public face and its fixed physics step.
#include "csf/sim/world.hpp"

#include <fmt/format.h>

#include <cmath>
#include <utility>

#include <csf/error.hpp>

#include "csf/sim/drive.hpp"
#include "world_impl.hpp"

namespace csf::sim {

void World::Impl::ContactMaterials::PreSolve(b2Contact* contact, const b2Manifold*) {
  std::uintptr_t a = contact->GetFixtureA()->GetUserData().pointer;
  std::uintptr_t b = contact->GetFixtureB()->GetUserData().pointer;
  if (b == kBallTag) std::swap(a, b);
  const WorldConfig& c = impl_->config;
  if (a != kBallTag) {
    // Robots against robots and walls: bumpers, no rebound.
    contact->SetRestitution(0.0f);
    contact->SetFriction(static_cast<float>(c.robot_friction));
    return;
  }
  contact->SetRestitutionThreshold(static_cast<float>(c.restitution_threshold));
  if (b == kWallTag) {
    contact->SetRestitution(static_cast<float>(c.walls.restitution));
    contact->SetFriction(static_cast<float>(c.walls.friction));
    return;
  }
  SimRobot& robot = impl_->robots[static_cast<std::size_t>(b - kRobotTag)];
  contact->SetRestitution(static_cast<float>(robot.config.ball_contact.restitution));
  contact->SetFriction(static_cast<float>(robot.config.ball_contact.friction));
  // Velocities here are those before the contact is solved: the speed the ball arrives with.
  const b2Vec2 p = impl_->ball->GetPosition();
  const b2Vec2 relative =
      impl_->ball->GetLinearVelocity() - robot.body->GetLinearVelocityFromWorldPoint(p);
  if (relative.Length() > robot.config.flippers.capture_max_speed) {
    robot.ignore_ball_until_clear = true;  // it bounces off rather than being caught
  }
}

const SimRobot& World::Impl::robot_at(int index) const {
  if (index < 0 || index >= static_cast<int>(robots.size())) {
    throw Error(
        ErrorCode::config_invalid,
        fmt::format("robot {} does not exist (the world has {} robots)", index, robots.size()));
  }
  return robots[static_cast<std::size_t>(index)];
}

SimRobot& World::Impl::robot_at(int index) {
  return const_cast<SimRobot&>(std::as_const(*this).robot_at(index));
}

namespace {

b2Vec2 rotate(const b2Vec2& v, float angle) {
  const b2Rot r(angle);
  return b2Mul(r, v);
}

}  // namespace

void World::Impl::drive_robots() {
  const double dt = config.physics_step_s;
  for (SimRobot& r : robots) {
    // Box2D lets a body's angle grow without bound; a float angle of thousands of radians (a
    // match of turning) loses precision, so wrap it now and then.
    if (std::abs(r.body->GetAngle()) > 4.0f * b2_pi) {
      const float wrapped = std::remainder(r.body->GetAngle(), 2.0f * b2_pi);
      r.velocity_frame += wrapped - r.body->GetAngle();
      r.body->SetTransform(r.body->GetPosition(), wrapped);
    }
    // The controller ramps from the velocity the robot actually has, in its own frame (a blocked
    // robot does not build up a speed it then releases at once).
    const b2Vec2 local = b2MulT(b2Rot(r.velocity_frame), r.body->GetLinearVelocity());
    const csf::model::Velocity2D now{local.x, local.y, r.body->GetAngularVelocity()};
    const csf::model::Velocity2D next =
        drive_step(r.config.drive, r.config.limits, now, r.command, dt);
    // Box2D moves a body on a straight line during a step while it turns. Setting the velocity
    // along the heading at mid-step makes that line the chord of the arc the wheels drive, so
    // positions stay on the arc and the velocity stays (vx, vy) in the robot's own frame.
    r.velocity_frame = r.body->GetAngle() + static_cast<float>(next.omega * dt / 2);
    r.body->SetLinearVelocity(
        rotate(b2Vec2(static_cast<float>(next.vx), static_cast<float>(next.vy)), r.velocity_frame));
    r.body->SetAngularVelocity(static_cast<float>(next.omega));
  }
}

void World::Impl::step_once() {
  const double dt = config.physics_step_s;
  update_flippers();
  fire_kicks();
  capture_ball();
  drive_robots();
  // Half the deceleration before the step and half after: the position then advances with the
  // mean speed of the step, which makes the rolled distance match eq. 10 at every step.
  decelerate_ball(dt / 2);
  world.Step(static_cast<float>(dt), config.velocity_iterations, config.position_iterations);
  decelerate_ball(dt / 2);
  ++steps;
}

World::World(WorldConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

int World::add_robot(RobotConfig config) {
  return impl_->add_robot(std::move(config));
}
int World::robot_count() const {
  return static_cast<int>(impl_->robots.size());
}
const RobotConfig& World::robot_config(int robot) const {
  return impl_->robot_at(robot).config;
}
const WorldConfig& World::config() const {
  return impl_->config;
}

void World::set_command(int robot, const csf::model::MotionCommand& command) {
  SimRobot& r = impl_->robot_at(robot);
  for (auto [key, value] : {std::pair{"v", command.v}, std::pair{"vy", command.vy},
                            std::pair{"omega", command.omega}}) {
    if (!std::isfinite(value)) {
      throw Error(ErrorCode::config_invalid,
                  fmt::format("{}: command {} = {} must be finite", r.label, key, value));
    }
  }
  r.command = command;
  r.kick_armed = command.kick != csf::model::Kick::none;
}

void World::step(double seconds) {
  const double dt = impl_->config.physics_step_s;
  const double n = std::round(seconds / dt);
  if (!std::isfinite(seconds) || seconds < 0.0 || std::abs(n * dt - seconds) > 1e-9 * (1 + n)) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("step({} s) must be a non-negative whole number of physics steps of "
                            "{} s",
                            seconds, dt));
  }
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) impl_->step_once();
}

void World::step_cycle() {
  for (std::int64_t i = 0; i < impl_->steps_per_cycle; ++i) impl_->step_once();
}

void World::step_once() {
  impl_->step_once();
}

BallState World::ball() const {
  const b2Vec2 p = impl_->ball->GetPosition();
  const b2Vec2 v = impl_->ball->GetLinearVelocity();
  return {p.x, p.y, v.x, v.y, impl_->holder};
}

RobotState World::robot(int robot) const {
  const SimRobot& r = impl_->robot_at(robot);
  const b2Vec2 p = r.body->GetPosition();
  const b2Vec2 v = b2MulT(b2Rot(r.velocity_frame), r.body->GetLinearVelocity());
  RobotState s;
  s.pose = {p.x, p.y, csf::model::normalize_angle(r.body->GetAngle())};
  s.velocity = {v.x, v.y, r.body->GetAngularVelocity()};
  s.flippers =
      r.flipper_left != nullptr ? csf::model::Flippers::closed : csf::model::Flippers::open;
  s.holds_ball = impl_->holder == robot;
  s.time_to_kick_s =
      static_cast<double>(std::max<std::int64_t>(0, r.kick_ready_step - impl_->steps)) *
      impl_->config.physics_step_s;
  s.placements = r.placements;
  return s;
}

double World::time() const {
  return static_cast<double>(impl_->steps) * impl_->config.physics_step_s;
}
std::int64_t World::steps() const {
  return impl_->steps;
}

void World::place_ball(double x, double y, double vx, double vy) {
  if (!std::isfinite(vx) || !std::isfinite(vy)) {
    throw Error(ErrorCode::config_invalid,
                fmt::format("ball velocity ({}, {}) must be finite", vx, vy));
  }
  impl_->check_ball_spot(x, y);
  impl_->release_ball();
  impl_->ball->SetTransform(b2Vec2(static_cast<float>(x), static_cast<float>(y)), 0.0f);
  impl_->ball->SetLinearVelocity(b2Vec2(static_cast<float>(vx), static_cast<float>(vy)));
  impl_->ball->SetAwake(true);
}

void World::place_robot(int robot, const csf::model::Pose2D& pose) {
  SimRobot& r = impl_->robot_at(robot);
  impl_->check_robot_pose(robot, r.config, pose);
  if (impl_->holder == robot) impl_->release_ball();
  r.body->SetTransform(b2Vec2(static_cast<float>(pose.x), static_cast<float>(pose.y)),
                       static_cast<float>(pose.theta));
  r.body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  r.body->SetAngularVelocity(0.0f);
  r.velocity_frame = static_cast<float>(pose.theta);
  r.body->SetAwake(true);
  ++r.placements;
}

}  // namespace csf::sim
