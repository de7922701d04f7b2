// The plugin the load-time benchmarks open: one sensor (with a parameter, so instantiation
// validates something) and one skill, like a small real plugin.
#include <csf/plugin.hpp>

namespace bench_plugin {
struct Reading {
  double value = 0.0;
};
struct Command {
  double v = 0.0;
};
}  // namespace bench_plugin

CSF_REPRESENTATION(bench_plugin::Reading, "bench.plugin.Reading");
CSF_REPRESENTATION(bench_plugin::Command, "bench.plugin.Command");

namespace {

class BenchSource final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("BenchSource", csf::ComponentKind::sensor)
        .summary("bench: a reading that grows by `step` per tick")
        .parameter(csf::ParameterSpec::real("step", 0.1, "1", "increment per tick").range(0, 1))
        .provides<bench_plugin::Reading>();
  }
  void configure(const csf::Parameters& p) override { step_ = p.real("step"); }
  void tick(csf::Context& ctx) override { ctx.write<bench_plugin::Reading>().value += step_; }

 private:
  double step_ = 0.0;
};

class BenchSkill final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("BenchSkill", csf::ComponentKind::skill)
        .summary("bench: copies the reading into a command")
        .requires_<bench_plugin::Reading>()
        .provides<bench_plugin::Command>();
  }
  void tick(csf::Context& ctx) override {
    ctx.write<bench_plugin::Command>().v = ctx.read<bench_plugin::Reading>().value;
  }
};

}  // namespace

CSF_PLUGIN("bench_plugin", "0.1.0");
CSF_COMPONENT(BenchSource);
CSF_COMPONENT(BenchSkill);
