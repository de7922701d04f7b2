#pragma once
// The World's insides: the Box2D world and what the simulator keeps beside it. Private to the
// library, so Box2D never reaches a public header.
#include <box2d/box2d.h>

#include <cstdint>
#include <string>
#include <vector>

#include "csf/sim/world.hpp"

namespace csf::sim {

// What a fixture is, stored in its user data, for contact materials and overlap checks.
// Robots are kRobotTag + index.
constexpr std::uintptr_t kWallTag = 1;
constexpr std::uintptr_t kBallTag = 2;
constexpr std::uintptr_t kRobotTag = 16;

struct SimRobot {
  RobotConfig config;
  std::string label;  // "robot 2 'opp-1'", for messages
  b2Body* body = nullptr;
  b2Fixture* flipper_left = nullptr;  // present while the flippers are closed
  b2Fixture* flipper_right = nullptr;
  csf::model::MotionCommand command;
  bool kick_armed = false;           // set_command asked for a kick not yet fired
  std::int64_t kick_ready_step = 0;  // the plate is re-strained from this step on
  // Just kicked, or the ball came in too fast: no capture until the ball leaves the mouth.
  bool ignore_ball_until_clear = false;
  // The heading in which the body's world velocity was set (mid-step, see drive_robots): the
  // frame in which that velocity is the robot's own (vx, vy).
  float velocity_frame = 0.0f;
  std::uint64_t placements = 0;  // place_robot calls
};

struct World::Impl {
  // Sets friction and restitution per contact from the configuration (Box2D would mix the two
  // fixtures' values, which cannot express "ball against wall" and "robot against wall" apart),
  // and marks a ball that hits a robot too fast to be caught.
  class ContactMaterials : public b2ContactListener {
   public:
    explicit ContactMaterials(Impl* impl) : impl_(impl) {}
    void PreSolve(b2Contact* contact, const b2Manifold* old_manifold) override;

   private:
    Impl* impl_;
  };

  explicit Impl(WorldConfig c);

  WorldConfig config;
  std::int64_t steps_per_cycle = 10;
  b2World world{b2Vec2(0.0f, 0.0f)};  // seen from above: no gravity
  ContactMaterials materials{this};
  b2Body* statics = nullptr;
  b2Body* ball = nullptr;
  std::vector<SimRobot> robots;
  b2Joint* hold = nullptr;  // ball pinned in the mouth of robots[holder]
  int holder = -1;
  std::int64_t steps = 0;

  // world_build.cpp
  void build_field();
  void build_ball();
  int add_robot(RobotConfig rc);
  void check_robot_pose(int index, const RobotConfig& rc, const csf::model::Pose2D& pose) const;
  void check_ball_spot(double x, double y) const;
  void set_flipper_fixtures(SimRobot& robot, bool closed);

  // ball_handling.cpp
  bool in_mouth(const SimRobot& robot) const;
  void release_ball();
  void update_flippers();
  void fire_kicks();
  void capture_ball();
  void decelerate_ball(double dt);

  void step_once();
  void drive_robots();
  const SimRobot& robot_at(int index) const;  // throws config_invalid naming the index
  SimRobot& robot_at(int index);
};

}  // namespace csf::sim
