// SimBallSensor: the simulated camera pipeline's ball percept (range noise growing with range).
#include <csf/model/sensors.hpp>
#include <csf/plugin.hpp>

#include "robot_link.hpp"

namespace {

class SimBallSensor final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("SimBallSensor", csf::ComponentKind::sensor)
        .summary("The simulated robot's ball percept, read from the simulator's camera model")
        .requires_<csf::sim::SimulatedRobot>()
        .provides<csf::model::BallPercept>();
  }
  void tick(csf::Context& context) override {
    const auto percept = csf::sim_sensors::robot_sensors(context).ball(context.now());
    context.write<csf::model::BallPercept>() = percept;
  }
};

}  // namespace

CSF_COMPONENT(SimBallSensor);
