// SimLaser: the simulated laser range finder (SICK LMS200 model of csf/sim/sensors.hpp).
#include <csf/model/sensors.hpp>
#include <csf/plugin.hpp>

#include "robot_link.hpp"

namespace {

class SimLaser final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("SimLaser", csf::ComponentKind::sensor)
        .summary("The simulated robot's laser scan, read from the simulator's sensor model")
        .requires_<csf::sim::SimulatedRobot>()
        .provides<csf::model::LaserScan>();
  }
  void tick(csf::Context& context) override {
    // Read before writing: a missing link must not leave a half-written scan behind.
    auto scan = csf::sim_sensors::robot_sensors(context).laser(context.now());
    context.write<csf::model::LaserScan>() = std::move(scan);
  }
};

}  // namespace

CSF_COMPONENT(SimLaser);
