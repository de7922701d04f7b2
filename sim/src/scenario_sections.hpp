#pragma once
// Sections of a scenario file that map one to one onto a configuration struct of the simulator,
// read with the shared csf::TomlReader. Internal to csf_sim.
#include <toml++/toml.h>

#include <csf/toml_reader.hpp>

#include "csf/sim/referee.hpp"
#include "csf/sim/scenario.hpp"
#include "csf/sim/sensors.hpp"

namespace csf::sim::detail {

/// [sensors] with its sub-tables laser, ball, odometry and goals (docs/sim.md lists the keys).
/// Angles are in degrees in the file. Ranges are checked loosely here (types, signs); the
/// SensorSuite validates the finished configuration against the world.
void read_sensors(TomlReader& reader, const toml::table& table, SensorConfig& sensors);

/// [referee]: the referee's figures and choices (docs/sim.md) and how the scenario starts. The
/// goalkeepers are the robots of kind "goalkeeper"; the Referee validates the rest.
void read_referee(TomlReader& reader, const toml::table& table, RefereeSetup& referee);

}  // namespace csf::sim::detail
