#pragma once
// The link between a simulated robot and its sensor plugins. The sensor plugins
// (plugins/sensors/sim_sensors) are the only code that knows a robot's data is simulated; they
// must not link the simulator (Box2D, Cairo) into every plugin, so they see the world through
// this small interface only. The host (csf::sim::TeamHost) writes a SimulatedRobot onto each
// robot player's blackboard before every cycle; the plugins call its source. A hardware sensor
// plugin replaces exactly those plugins and never sees this header.
//
//   // host side (links csf::sim)
//   csf::sim::SuiteSensorSource source(suite, /*robot=*/0);
//   player.blackboard().put(csf::sim::SimulatedRobot{&source, 0});
//   // plugin side (links csf::sim_link, an include directory and the kernel only)
//   const auto& link = ctx.read<csf::sim::SimulatedRobot>();
//   ctx.write<csf::model::LaserScan>() = link.sensors->laser(ctx.now());
//
// This header includes kernel headers only: keep it that way.
#include <csf/model/sensors.hpp>
#include <csf/representation.hpp>
#include <csf/time.hpp>

namespace csf::sim {

/// The sensors of one simulated robot. Each call reads the world at the moment of the call;
/// `now` stamps the output. Calls may throw csf::Error (e.g. a robot the world does not have).
/// Every function is inline or pure, so a plugin needs no symbol of the simulator to call it.
class RobotSensorSource {
 public:
  virtual ~RobotSensorSource() = default;
  virtual model::LaserScan laser(TimePoint now) = 0;
  virtual model::BallPercept ball(TimePoint now) = 0;
  /// The goals in the camera's view, each with its colour: what tells the field's ends apart.
  virtual model::GoalPercept goals(TimePoint now) = 0;
  /// Dead reckoning since the previous call: call once per control cycle.
  virtual model::Odometry odometry(TimePoint now) = 0;

 protected:
  RobotSensorSource() = default;
  RobotSensorSource(const RobotSensorSource&) = default;
  RobotSensorSource& operator=(const RobotSensorSource&) = default;
};

/// Which simulated robot a player is and where its sensors are: written by the host as an input
/// once per cycle. The default (no sensors) is what a player sees when no host wrote it, and
/// the sensor plugins refuse it with an error naming the component and this representation.
/// The source is owned by the host and stays valid while the host runs the player.
struct SimulatedRobot {
  RobotSensorSource* sensors = nullptr;
  int robot = -1;  // the world's robot index (for messages; the source already knows it)
};

class SensorSuite;  // csf/sim/sensors.hpp; only csf_sim needs its definition

/// The sensors of robot `robot` of a SensorSuite (csf/sim/sensors.hpp). Defined in csf_sim:
/// hosts that link the simulator use it; plugins only see RobotSensorSource. Keeps a reference
/// to the suite, which must outlive it. An unknown robot is refused by the suite on the first
/// call (csf::Error(config_invalid)).
class SuiteSensorSource final : public RobotSensorSource {
 public:
  SuiteSensorSource(SensorSuite& suite, int robot) : suite_(&suite), robot_(robot) {}
  model::LaserScan laser(TimePoint now) override;
  model::BallPercept ball(TimePoint now) override;
  model::GoalPercept goals(TimePoint now) override;
  model::Odometry odometry(TimePoint now) override;
  int robot() const { return robot_; }

 private:
  SensorSuite* suite_;
  int robot_;
};

}  // namespace csf::sim

CSF_REPRESENTATION(csf::sim::SimulatedRobot, "csf.sim.SimulatedRobot");
