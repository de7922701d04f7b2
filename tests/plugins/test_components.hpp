#pragma once
// Small components used by the loader tests' plugins.
#include <csf/model/geometry.hpp>
#include <csf/model/motion.hpp>
#include <csf/plugin.hpp>

namespace csf_test {

/// Writes a pose that advances by `step` metres per tick.
class PoseSource final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("PoseSource", csf::ComponentKind::sensor)
        .summary("test: a pose moving along x")
        .parameter(csf::ParameterSpec::real("step", 0.1, "m", "advance per tick").range(0, 1))
        .provides<csf::model::Pose2D>();
  }
  void configure(const csf::Parameters& p) override { step_ = p.real("step"); }
  void tick(csf::Context& ctx) override { ctx.write<csf::model::Pose2D>().x += step_; }

 private:
  double step_ = 0;
};

}  // namespace csf_test
