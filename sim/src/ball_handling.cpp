// The ball between the robots' flippers: holding (a pin joint while the flippers are closed and
// the ball is in the mouth), kicking, and the rolling deceleration of eq. 10.
#include <algorithm>
#include <cmath>

#include "world_impl.hpp"

namespace csf::sim {
namespace {

// Where a held ball sits, in the robot frame: centred, touching the plate (its 1 cm Box2D skin
// included, so that the released ball does not start inside the robot's contact margin).
b2Vec2 hold_point(const RobotConfig& rc, double ball_radius) {
  return {static_cast<float>(rc.length / 2 + ball_radius + b2_polygonRadius), 0.0f};
}

// A ball pulled further than this from the hold point was torn away (by an opponent, a wall).
constexpr float kTearDistance = 0.05f;  // m

}  // namespace

bool World::Impl::in_mouth(const SimRobot& robot) const {
  const b2Vec2 local = robot.body->GetLocalPoint(ball->GetPosition());
  const RobotConfig& rc = robot.config;
  const double front = rc.length / 2;
  return local.x >= front && local.x <= front + rc.flippers.capture_depth &&
         std::abs(local.y) <= rc.flippers.mouth_width / 2;
}

void World::Impl::release_ball() {
  if (hold == nullptr) return;
  world.DestroyJoint(hold);
  hold = nullptr;
  holder = -1;
  // Box2D only re-pairs fixtures whose proxies move; the ball may rest in the mouth, so ask for
  // the ball-robot contact to be found again.
  ball->GetFixtureList()->Refilter();
}

void World::Impl::update_flippers() {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    SimRobot& r = robots[i];
    const bool closed = r.command.flippers == csf::model::Flippers::closed;
    if (!closed && holder == static_cast<int>(i)) release_ball();
    set_flipper_fixtures(r, closed);
  }
}

void World::Impl::fire_kicks() {
  for (SimRobot& r : robots) {
    if (!r.kick_armed) continue;
    r.kick_armed = false;
    if (steps < r.kick_ready_step) continue;  // the plate is not re-strained yet: no kick
    r.kick_ready_step = steps + std::llround(r.config.kicker.reload_s / config.physics_step_s);
    if (!in_mouth(r)) continue;  // the plate fires into the air
    const double speed = r.command.kick == csf::model::Kick::strong ? r.config.kicker.strong_speed
                                                                    : r.config.kicker.normal_speed;
    release_ball();
    const b2Vec2 base = r.body->GetLinearVelocityFromWorldPoint(ball->GetPosition());
    const b2Vec2 heading = r.body->GetWorldVector(b2Vec2(1.0f, 0.0f));
    ball->SetLinearVelocity(base + static_cast<float>(speed) * heading);
    ball->SetAwake(true);
    r.ignore_ball_until_clear = true;  // a closed mouth must not catch its own kick
  }
}

void World::Impl::capture_ball() {
  if (hold != nullptr) {
    const SimRobot& r = robots[static_cast<std::size_t>(holder)];
    const b2Vec2 target = r.body->GetWorldPoint(hold_point(r.config, config.ball.radius));
    if (b2Distance(target, ball->GetPosition()) > kTearDistance) release_ball();
  }
  for (SimRobot& r : robots) {
    if (r.ignore_ball_until_clear && !in_mouth(r)) r.ignore_ball_until_clear = false;
  }
  if (hold != nullptr) return;
  for (std::size_t i = 0; i < robots.size(); ++i) {  // lowest index first: deterministic
    SimRobot& r = robots[i];
    if (r.flipper_left == nullptr || r.ignore_ball_until_clear || !in_mouth(r)) continue;
    const b2Vec2 relative =
        ball->GetLinearVelocity() - r.body->GetLinearVelocityFromWorldPoint(ball->GetPosition());
    if (relative.Length() > r.config.flippers.capture_max_speed) {
      r.ignore_ball_until_clear = true;  // too fast to catch: it bounces off or rolls through
      continue;
    }
    b2RevoluteJointDef def;
    def.bodyA = r.body;
    def.bodyB = ball;
    def.localAnchorA = hold_point(r.config, config.ball.radius);
    def.localAnchorB = b2Vec2(0.0f, 0.0f);
    def.collideConnected = false;  // the held ball no longer pushes against its holder
    hold = world.CreateJoint(&def);
    holder = static_cast<int>(i);
    return;
  }
}

void World::Impl::decelerate_ball(double dt) {
  if (hold != nullptr) return;  // a held ball moves with the robot
  const b2Vec2 v = ball->GetLinearVelocity();
  const double speed = v.Length();
  if (speed <= 0.0) return;
  // Constant deceleration along the velocity, capped so the ball stops rather than reverses:
  // the straight-line model of eq. 10, v(t) = v0 − a_b·t' with t' = min(t, v0/a_b).
  const double slower = std::max(0.0, speed - config.ball.deceleration * dt);
  ball->SetLinearVelocity(static_cast<float>(slower / speed) * v);
}

}  // namespace csf::sim
