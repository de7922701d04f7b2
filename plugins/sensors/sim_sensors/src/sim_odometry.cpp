// SimOdometry: the simulated wheel odometry. The model integrates the motion since its previous
// call, so this component is the one caller per robot, once per cycle.
#include <csf/model/sensors.hpp>
#include <csf/plugin.hpp>

#include "robot_link.hpp"

namespace {

class SimOdometry final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("SimOdometry", csf::ComponentKind::sensor)
        .summary("The simulated robot's dead-reckoned pose and velocity (drifting odometry)")
        .requires_<csf::sim::SimulatedRobot>()
        .provides<csf::model::Odometry>();
  }
  void tick(csf::Context& context) override {
    const auto odometry = csf::sim_sensors::robot_sensors(context).odometry(context.now());
    context.write<csf::model::Odometry>() = odometry;
  }
};

}  // namespace

CSF_COMPONENT(SimOdometry);
