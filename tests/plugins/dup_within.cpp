// One plugin registering two components under one name.
#include "test_components.hpp"

namespace {
class AlsoPoseSource final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("PoseSource", csf::ComponentKind::sensor)
        .provides<csf::model::Pose2D>();
  }
  void tick(csf::Context&) override {}
};
}  // namespace

CSF_PLUGIN("dup_within", "1.0.0");
CSF_COMPONENT(csf_test::PoseSource);
CSF_COMPONENT(AlsoPoseSource);
