#include "robot_link.hpp"

#include <string>

#include <csf/error.hpp>

namespace csf::sim_sensors {

sim::RobotSensorSource& robot_sensors(const Context& context) {
  const auto& link = context.read<sim::SimulatedRobot>();
  if (link.sensors == nullptr) {
    throw Error(ErrorCode::config_invalid,
                "component '" + context.component() +
                    "' has no simulated robot: the host must write csf.sim.SimulatedRobot "
                    "(a sensor source and a robot index) before every cycle; run the player "
                    "under the simulator's TeamHost, or use a hardware sensor plugin");
  }
  return *link.sensors;
}

}  // namespace csf::sim_sensors
