#pragma once
// The one check every simulated sensor makes: that the host wrote this player's robot link.
#include <csf/component.hpp>
#include <csf/sim/sensor_link.hpp>

namespace csf::sim_sensors {

/// The sensors of the player's simulated robot. Throws csf::Error(config_invalid) naming the
/// component and what the host must write when there is none (a player not run by a simulator
/// host, or a host that forgot the input): the player reports it and the robot keeps running.
sim::RobotSensorSource& robot_sensors(const Context& context);

}  // namespace csf::sim_sensors
