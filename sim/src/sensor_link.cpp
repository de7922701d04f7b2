// SuiteSensorSource: one robot's view of a SensorSuite, behind the plugin-facing interface.
#include "csf/sim/sensor_link.hpp"

#include "csf/sim/sensors.hpp"

namespace csf::sim {

model::LaserScan SuiteSensorSource::laser(TimePoint now) {
  return suite_->laser(robot_, now);
}

model::BallPercept SuiteSensorSource::ball(TimePoint now) {
  return suite_->ball(robot_, now);
}

model::GoalPercept SuiteSensorSource::goals(TimePoint now) {
  return suite_->goals(robot_, now);
}

model::Odometry SuiteSensorSource::odometry(TimePoint now) {
  return suite_->odometry(robot_, now);
}

}  // namespace csf::sim
