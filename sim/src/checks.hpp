#pragma once
// Configuration checks shared by the world's files. Every failure is one csf::Error
// (config_invalid) whose message names the owner ("robot 2 'opp-1': "), the key and the value.
#include <string>
#include <string_view>

#include "csf/sim/config.hpp"

namespace csf::sim {

/// Throws config_invalid "<who><key> = <value> <rule>" unless ok.
void check(bool ok, std::string_view who, std::string_view key, double value,
           std::string_view rule);

/// The world-wide figures: field, steps, solver, ball, surfaces. Robots are checked one by one.
void validate_world(const WorldConfig& config);
/// A robot's own figures (not its placement). `who` prefixes every message.
void validate_robot(const RobotConfig& robot, const BallConfig& ball, const std::string& who);

}  // namespace csf::sim
