// SimGoalSensor: the simulated camera pipeline's goal percept (the coloured goals in view).
#include <csf/model/sensors.hpp>
#include <csf/plugin.hpp>

#include <utility>

#include "robot_link.hpp"

namespace {

class SimGoalSensor final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("SimGoalSensor", csf::ComponentKind::sensor)
        .summary(
            "The simulated robot's goal percept (colour and bearing of the goals in view), "
            "read from the simulator's camera model")
        .requires_<csf::sim::SimulatedRobot>()
        .provides<csf::model::GoalPercept>();
  }
  void tick(csf::Context& context) override {
    auto percept = csf::sim_sensors::robot_sensors(context).goals(context.now());
    context.write<csf::model::GoalPercept>() = std::move(percept);
  }
};

}  // namespace

CSF_COMPONENT(SimGoalSensor);
