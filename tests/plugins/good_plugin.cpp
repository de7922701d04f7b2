// A well-formed plugin with a sensor and a skill.
#include "test_components.hpp"

namespace {

class Creep final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("Creep", csf::ComponentKind::skill)
        .summary("test: drives forward slowly")
        .parameter(csf::ParameterSpec::enumeration("mode", "slow", {"slow", "fast"}, "speed"))
        .requires_<csf::model::Pose2D>()
        .provides<csf::model::MotionCommand>();
  }
  void configure(const csf::Parameters& p) override { v_ = p.string("mode") == "fast" ? 1.0 : 0.1; }
  void tick(csf::Context& ctx) override { ctx.write<csf::model::MotionCommand>().v = v_; }

 private:
  double v_ = 0;
};

}  // namespace

CSF_PLUGIN("good_plugin", "1.2.3");
CSF_COMPONENT(csf_test::PoseSource);
CSF_COMPONENT(Creep);
