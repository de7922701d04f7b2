// A plugin whose component throws on every tick, for isolation tests across the plugin boundary.
#include <stdexcept>

#include "test_components.hpp"

namespace {
class Faulty final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("Faulty", csf::ComponentKind::filter)
        .requires_<csf::model::Pose2D>()
        .provides<csf::model::Velocity2D>();
  }
  void tick(csf::Context&) override { throw std::runtime_error("sensor cable unplugged"); }
};
}  // namespace

CSF_PLUGIN("throwing_plugin", "0.0.1");
CSF_COMPONENT(Faulty);
