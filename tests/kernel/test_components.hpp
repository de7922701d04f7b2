#pragma once
// In-process components for kernel tests, registered with ComponentRegistry::add_builtin (the
// same way a plugin's unit test would mock a neighbour).
#include <csf/model/geometry.hpp>
#include <csf/model/motion.hpp>
#include <csf/plugin.hpp>
#include <csf/registry.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace kernel_test {

// Three representations for dependency graphs.
struct Alpha {
  int value = 0;
};
struct Beta {
  int value = 0;
};
struct Gamma {
  int value = 0;
};

}  // namespace kernel_test

CSF_REPRESENTATION(kernel_test::Alpha, "test.Alpha");
CSF_REPRESENTATION(kernel_test::Beta, "test.Beta");
CSF_REPRESENTATION(kernel_test::Gamma, "test.Gamma");

namespace kernel_test {

/// Global journal of ticks, to assert execution order.
inline std::vector<std::string>& journal() {
  static std::vector<std::string> j;
  return j;
}

#define KERNEL_TEST_COMPONENT(ClassName, Kind, Body)                        \
  class ClassName final : public csf::Component {                           \
   public:                                                                  \
    static csf::ComponentSpec describe() {                                  \
      return csf::ComponentSpec(#ClassName, csf::ComponentKind::Kind) Body; \
    }                                                                       \
    void tick(csf::Context& ctx) override;                                  \
  }

// alpha -> beta -> gamma chain.
KERNEL_TEST_COMPONENT(MakeAlpha, sensor, .provides<Alpha>());
KERNEL_TEST_COMPONENT(AlphaToBeta, filter, .requires_<Alpha>().provides<Beta>());
KERNEL_TEST_COMPONENT(BetaToGamma, strategy, .requires_<Beta>().provides<Gamma>());
// Problems.
KERNEL_TEST_COMPONENT(AlsoMakeAlpha, sensor, .provides<Alpha>());
KERNEL_TEST_COMPONENT(GammaToAlpha, filter, .requires_<Gamma>().provides<Alpha>());
KERNEL_TEST_COMPONENT(NeedsGamma, other, .requires_<Gamma>());
KERNEL_TEST_COMPONENT(WatchBeta, other, .requires_<Beta>());
KERNEL_TEST_COMPONENT(Throws, filter, .requires_<Alpha>().provides<Beta>());
KERNEL_TEST_COMPONENT(ReadsUndeclared, filter, .requires_<Alpha>().provides<Beta>());
KERNEL_TEST_COMPONENT(WritesUndeclared, filter, .requires_<Alpha>().provides<Beta>());

inline void MakeAlpha::tick(csf::Context& ctx) {
  journal().push_back("MakeAlpha");
  ctx.write<Alpha>().value += 1;
}
inline void AlphaToBeta::tick(csf::Context& ctx) {
  journal().push_back("AlphaToBeta");
  ctx.write<Beta>().value = ctx.read<Alpha>().value * 10;
}
inline void BetaToGamma::tick(csf::Context& ctx) {
  journal().push_back("BetaToGamma");
  ctx.write<Gamma>().value = ctx.read<Beta>().value + 1;
}
inline void AlsoMakeAlpha::tick(csf::Context& ctx) {
  ctx.write<Alpha>();
}
inline void GammaToAlpha::tick(csf::Context& ctx) {
  ctx.write<Alpha>().value = ctx.read<Gamma>().value;
}
inline void NeedsGamma::tick(csf::Context& ctx) {
  journal().push_back("NeedsGamma:" + std::to_string(ctx.read<Gamma>().value) +
                      (ctx.updated<Gamma>() ? "" : ":stale"));
}
inline void WatchBeta::tick(csf::Context& ctx) {
  journal().push_back("WatchBeta:" + std::to_string(ctx.read<Beta>().value) +
                      (ctx.updated<Beta>() ? "" : ":stale"));
}
inline void Throws::tick(csf::Context&) {
  journal().push_back("Throws");
  throw std::runtime_error("wheel encoder disconnected");
}
inline void ReadsUndeclared::tick(csf::Context& ctx) {
  (void)ctx.read<Gamma>();
}
inline void WritesUndeclared::tick(csf::Context& ctx) {
  ctx.write<Alpha>().value = 99;
}

/// A skill recording start/stop; throws on tick when its `fail` parameter is true.
class RecordingSkill final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("RecordingSkill", csf::ComponentKind::skill)
        .parameter(csf::ParameterSpec::boolean("fail", false, "throw on every tick"))
        .parameter(csf::ParameterSpec::real("speed", 0.5, "m/s", "forward speed").range(0, 2))
        .requires_<Alpha>()
        .provides<csf::model::MotionCommand>();
  }
  void configure(const csf::Parameters& p) override {
    fail_ = p.boolean("fail");
    speed_ = p.real("speed");
  }
  void start(csf::Context&) override { journal().push_back("RecordingSkill.start"); }
  void stop(csf::Context&) override { journal().push_back("RecordingSkill.stop"); }
  void tick(csf::Context& ctx) override {
    journal().push_back("RecordingSkill.tick");
    if (fail_) throw std::runtime_error("kicker jammed");
    ctx.write<csf::model::MotionCommand>().v = speed_;
  }

 private:
  bool fail_ = false;
  double speed_ = 0;
};

class OtherSkill final : public csf::Skill {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("OtherSkill", csf::ComponentKind::skill)
        .provides<csf::model::MotionCommand>();
  }
  void start(csf::Context&) override { journal().push_back("OtherSkill.start"); }
  void stop(csf::Context&) override { journal().push_back("OtherSkill.stop"); }
  void tick(csf::Context& ctx) override {
    journal().push_back("OtherSkill.tick");
    ctx.write<csf::model::MotionCommand>().omega = 1.0;
  }
};

/// Registers every test component in a registry.
inline void register_all(csf::ComponentRegistry& r) {
  r.add_builtin<MakeAlpha>("kernel_test");
  r.add_builtin<AlphaToBeta>("kernel_test");
  r.add_builtin<BetaToGamma>("kernel_test");
  r.add_builtin<AlsoMakeAlpha>("kernel_test");
  r.add_builtin<GammaToAlpha>("kernel_test");
  r.add_builtin<NeedsGamma>("kernel_test");
  r.add_builtin<WatchBeta>("kernel_test");
  r.add_builtin<Throws>("kernel_test");
  r.add_builtin<ReadsUndeclared>("kernel_test");
  r.add_builtin<WritesUndeclared>("kernel_test");
  r.add_builtin<RecordingSkill>("kernel_test");
  r.add_builtin<OtherSkill>("kernel_test");
}

}  // namespace kernel_test

namespace kernel_test {

/// Declarations that contradict themselves, refused by in-process registration as by the loader.
class SkillKindButNoSkill final : public csf::Component {
 public:
  static csf::ComponentSpec describe() { return csf::ComponentSpec("SkillKindButNoSkill", csf::ComponentKind::skill); }
  void tick(csf::Context&) override {}
};
class DefaultOutOfRange final : public csf::Component {
 public:
  static csf::ComponentSpec describe() {
    return csf::ComponentSpec("DefaultOutOfRange", csf::ComponentKind::filter)
        .parameter(csf::ParameterSpec::real("gain", 5.0, "", "gain").range(0, 1));
  }
  void tick(csf::Context&) override {}
};

}  // namespace kernel_test
