// The engine against shared/EBN.md: the worked example to 1e-6, link building, resources and
// thresholds, selection rules, decisions, and the derived-proposition evaluator.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "csf/dsl/engine.hpp"
#include "csf/dsl/network.hpp"
#include "engine_networks.hpp"

namespace csf::dsl {
namespace {

using testing::NetworkBuilder;
using testing::worked_example;
using testing::worked_example_builder;
using testing::worked_example_truth;

constexpr double kTol = 1e-6;
constexpr double kRounded = 5e-5;  // EBN.md gives some values rounded to 4 places

// EBN.md's module order in the worked example.
enum : Index { kGoToBall, kGetBall, kDribble, kShoot };
enum : Index { kScore, kKeepBall };

void expect_module(const ModuleActivation& m, double score, double keep, double a, double h) {
  ASSERT_EQ(m.per_goal.size(), 2u);
  EXPECT_NEAR(m.per_goal[kScore], score, kTol);
  EXPECT_NEAR(m.per_goal[kKeepBall], keep, kTol);
  EXPECT_NEAR(m.activation, a, kTol);
  EXPECT_NEAR(m.h, h, kTol);
}

std::vector<std::string> names(const Network& n, const std::vector<Index>& modules) {
  std::vector<std::string> out;
  for (Index k : modules) out.push_back(n.modules[k].name);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Network lookups and links

TEST(EngineNetwork, FindsByName) {
  auto n = worked_example();
  EXPECT_EQ(n->find_proposition("haveBall"), 1u);
  EXPECT_EQ(n->find_module("Shoot"), kShoot);
  EXPECT_EQ(n->find_goal("keepBall"), kKeepBall);
  EXPECT_EQ(n->find_proposition("nope"), kNotFound);
  EXPECT_EQ(n->find_module("haveBall"), kNotFound);
  EXPECT_EQ(n->find_goal(""), kNotFound);
}

TEST(EngineLinks, WorkedExampleHasExactlyTheLinksOfTheTable) {
  auto n = worked_example();
  const Literal have_ball{1, false};
  const Literal not_have_ball{1, true};
  const Literal ball_close{0, false};
  const Literal in_shoot_range{3, false};

  EXPECT_EQ(n->goal_link_begin, (std::vector<Index>{0, 0, 1, 1, 3}));
  ASSERT_EQ(n->goal_links.size(), 3u);
  // GetBall: haveBall achieves keepBall's condition.
  EXPECT_EQ(n->goal_links[0].goal, kKeepBall);
  EXPECT_DOUBLE_EQ(n->goal_links[0].expectation, 0.8);
  EXPECT_FALSE(n->goal_links[0].protected_goal);
  // Shoot: ballInOppGoal achieves score; not haveBall undoes keepBall (protected goal).
  EXPECT_EQ(n->goal_links[1].goal, kScore);
  EXPECT_DOUBLE_EQ(n->goal_links[1].expectation, 0.6);
  EXPECT_FALSE(n->goal_links[1].protected_goal);
  EXPECT_EQ(n->goal_links[2].goal, kKeepBall);
  EXPECT_DOUBLE_EQ(n->goal_links[2].expectation, 1.0);
  EXPECT_TRUE(n->goal_links[2].protected_goal);

  EXPECT_EQ(n->module_link_begin, (std::vector<Index>{0, 1, 4, 5, 8}));
  struct Expected {
    Index source;
    Literal precondition;
    double expectation;
    bool conflictor;
  };
  const std::vector<Expected> expected = {
      {kGetBall, ball_close, 0.9, false},      // into GoToBall
      {kGoToBall, not_have_ball, 0.8, true},   // into GetBall: it undoes GoToBall's pre
      {kDribble, have_ball, 0.8, false},       // into GetBall
      {kShoot, have_ball, 0.8, false},         // into GetBall: Shoot needs haveBall
      {kShoot, in_shoot_range, 0.7, false},    // into Dribble
      {kGoToBall, not_have_ball, 1.0, false},  // into Shoot (via not haveBall)
      {kGetBall, not_have_ball, 1.0, false},   // into Shoot
      {kDribble, have_ball, 1.0, true},        // into Shoot: conflictor from Dribble
  };
  ASSERT_EQ(n->module_links.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(n->module_links[i].source, expected[i].source);
    EXPECT_EQ(n->module_links[i].precondition, expected[i].precondition);
    EXPECT_DOUBLE_EQ(n->module_links[i].expectation, expected[i].expectation);
    EXPECT_EQ(n->module_links[i].conflictor, expected[i].conflictor);
  }
}

TEST(EngineLinks, NoSelfLinksAndRebuildingIsIdempotent) {
  NetworkBuilder b;
  b.proposition("p").proposition("q");
  b.goal("g", "q");
  // Loop achieves its own precondition and undoes another: neither is a link into itself.
  b.module("Loop", {"p", "not q"}, {{"p", 0.5}, {"q", 0.5}});
  auto n = b.build();
  EXPECT_TRUE(n->module_links.empty());
  EXPECT_EQ(n->module_link_begin, (std::vector<Index>{0, 0}));
  ASSERT_EQ(n->goal_links.size(), 1u);

  const auto goal_links = n->goal_links;
  build_links(*n);
  EXPECT_EQ(n->goal_links.size(), goal_links.size());
  EXPECT_EQ(n->goal_link_begin, (std::vector<Index>{0, 1}));
}

TEST(EngineLinks, OneEffectCanLinkToSeveralGoals) {
  NetworkBuilder b;
  b.proposition("p");
  b.goal("wantP", "p").goal("wantNotP", "not p");
  b.module("MakeP", {}, {{"p", 0.4}});
  auto n = b.build();
  ASSERT_EQ(n->goal_links.size(), 2u);
  EXPECT_EQ(n->goal_links[0].goal, 0u);
  EXPECT_FALSE(n->goal_links[0].protected_goal);
  EXPECT_EQ(n->goal_links[1].goal, 1u);
  EXPECT_TRUE(n->goal_links[1].protected_goal);
}

// ---------------------------------------------------------------------------------------------
// EBN.md's worked example

TEST(EngineWorkedExample, MotivationsAndExecutabilities) {
  Engine engine(worked_example());
  engine.decide(worked_example_truth());
  ASSERT_EQ(engine.motivations().size(), 2u);
  EXPECT_NEAR(engine.motivations()[kScore], 1.0, kTol);
  EXPECT_NEAR(engine.motivations()[kKeepBall], 0.25, kTol);
  EXPECT_NEAR(engine.modules()[kGoToBall].executability, 0.8, kTol);
  EXPECT_NEAR(engine.modules()[kGetBall].executability, 0.48, kTol);
  EXPECT_NEAR(engine.modules()[kDribble].executability, 0.2, kTol);
  EXPECT_NEAR(engine.modules()[kShoot].executability, 0.1, kTol);
}

TEST(EngineWorkedExample, FirstTwoIterationsMatchTheTable) {
  Engine engine(worked_example());
  engine.set_tracing(true);
  const Decision d = engine.decide(worked_example_truth());
  ASSERT_GE(d.trace.size(), 2u);

  const auto& t1 = d.trace[0].modules;
  EXPECT_EQ(d.trace[0].iteration, 1);
  expect_module(t1[kGoToBall], 0, 0, 0, 0);
  expect_module(t1[kGetBall], 0, 0.16, 0.16, 0.0768);
  expect_module(t1[kDribble], 0, 0, 0, 0);
  expect_module(t1[kShoot], 0.48, -0.175, 0.305, 0.0305);

  const auto& t2 = d.trace[1].modules;
  EXPECT_EQ(d.trace[1].iteration, 2);
  expect_module(t2[kGoToBall], 0, 0.04608, 0.04608, 0.036864);
  expect_module(t2[kGetBall], 0.24576, 0.16, 0.48576, 0.233165);
  expect_module(t2[kDribble], 0.1344, -0.049, 0.0854, 0.01708);
  expect_module(t2[kShoot], 0.48, -0.175, 0.4575, 0.04575);
}

TEST(EngineWorkedExample, GetBallExecutesAtIterationSixWithThetaPointThree) {
  Engine engine(worked_example());
  engine.set_tracing(true);
  const Decision d = engine.decide(worked_example_truth());

  const double h[] = {0.0768, 0.2332, 0.3113, 0.3504, 0.3700, 0.3798};
  const double theta[] = {0.8, 0.7, 0.6, 0.5, 0.4, 0.3};
  ASSERT_EQ(d.trace.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(i + 1);
    EXPECT_EQ(d.trace[i].iteration, i + 1);
    EXPECT_NEAR(d.trace[i].modules[kGetBall].h, h[i], kRounded);
    ASSERT_EQ(d.trace[i].thresholds.size(), 1u);
    EXPECT_NEAR(d.trace[i].thresholds[0], theta[i], kTol);
    EXPECT_EQ(d.trace[i].executed.empty(), i < 5);
  }
  EXPECT_EQ(d.selected, (std::vector<Index>{kGetBall}));
  EXPECT_EQ(d.trace[5].executed, d.selected);
  EXPECT_EQ(d.iteration, 6);
  ASSERT_EQ(d.thresholds.size(), 1u);
  EXPECT_NEAR(d.thresholds[0], 0.3, kTol);
  // Executing resets body's threshold for the next decision.
  EXPECT_NEAR(engine.thresholds()[0], 0.8, kTol);
  EXPECT_NEAR(engine.modules()[kGetBall].h, 0.3798, kRounded);
}

TEST(EngineWorkedExample, SigmoidTransfer) {
  auto network = worked_example(Transfer::sigmoid);
  const double sigma0 = 1.0 / (1.0 + std::exp(5.0 * 0.55));
  EXPECT_NEAR(sigma0, 0.0600867, 1e-7);

  Engine engine(network);
  engine.set_tracing(true);
  const Decision d = engine.decide(worked_example_truth());
  // At t = 1 every a_jg is 0, so σ(0) leaks: GoToBall gets 0.8·σ(0)·0.9·(1 − 0.6) from GetBall
  // for both goals.
  const auto& t1 = d.trace.at(0).modules;
  EXPECT_NEAR(t1[kGoToBall].per_goal[kScore], 0.8 * sigma0 * 0.9 * 0.4, kTol);
  EXPECT_NEAR(t1[kGoToBall].per_goal[kKeepBall], 0.8 * sigma0 * 0.9 * 0.4, kTol);

  const double h[] = {0.0916, 0.2242, 0.2905, 0.3236, 0.3402, 0.3485};
  ASSERT_EQ(d.trace.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(i + 1);
    EXPECT_NEAR(d.trace[i].modules[kGetBall].h, h[i], kRounded);
  }
  EXPECT_EQ(d.selected, (std::vector<Index>{kGetBall}));
  EXPECT_EQ(d.iteration, 6);
  EXPECT_NEAR(d.thresholds[0], 0.3, kTol);
}

TEST(EngineWorkedExample, TracingOffRecordsNothing) {
  Engine engine(worked_example());
  const Decision d = engine.decide(worked_example_truth());
  EXPECT_TRUE(d.trace.empty());
  EXPECT_EQ(d.iteration, 6);
}

// ---------------------------------------------------------------------------------------------
// Decisions: max_iterations, persistence, reset

TEST(EngineDecisions, MaxIterationsIsRespected) {
  auto b = worked_example_builder();
  b.parameters().max_iterations = 5;
  Engine engine(b.build());
  engine.set_tracing(true);
  const Decision d = engine.decide(worked_example_truth());
  EXPECT_TRUE(d.selected.empty());
  EXPECT_EQ(d.iteration, std::nullopt);
  EXPECT_EQ(d.trace.size(), 5u);
  EXPECT_NEAR(d.thresholds[0], 0.4, kTol);  // as used in the last pass
  EXPECT_NEAR(engine.thresholds()[0], 0.3, kTol);

  // Both activations and θ carry over: the next decision selects in its first iteration.
  const Decision next = engine.decide(worked_example_truth());
  EXPECT_EQ(next.selected, (std::vector<Index>{kGetBall}));
  EXPECT_EQ(next.iteration, 1);
  EXPECT_NEAR(next.thresholds[0], 0.3, kTol);
  EXPECT_NEAR(engine.modules()[kGetBall].h, 0.3798, kRounded);
}

TEST(EngineDecisions, OneIterationPerDecisionReproducesTheIterations) {
  auto b = worked_example_builder();
  b.parameters().max_iterations = 1;
  Engine engine(b.build());
  const double h[] = {0.0768, 0.2332, 0.3113, 0.3504, 0.3700, 0.3798};
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(i + 1);
    const Decision d = engine.decide(worked_example_truth());
    EXPECT_NEAR(engine.modules()[kGetBall].h, h[i], kRounded);
    if (i < 5) {
      EXPECT_TRUE(d.selected.empty());
    } else {
      EXPECT_EQ(d.selected, (std::vector<Index>{kGetBall}));
      EXPECT_EQ(d.iteration, 1);
    }
  }
}

TEST(EngineDecisions, ZeroMaxIterationsRunsNothing) {
  auto b = worked_example_builder();
  b.parameters().max_iterations = 0;
  Engine engine(b.build());
  const Decision d = engine.decide(worked_example_truth());
  EXPECT_TRUE(d.selected.empty());
  EXPECT_EQ(d.iteration, std::nullopt);
  EXPECT_EQ(d.thresholds, (std::vector<double>{0.8}));
  EXPECT_EQ(engine.modules()[kGetBall].activation, 0.0);
}

TEST(EngineDecisions, ResetRestoresTheInitialState) {
  auto b = worked_example_builder();
  b.parameters().max_iterations = 3;
  auto network = b.build();
  Engine engine(network);
  const Decision first = engine.decide(worked_example_truth());
  engine.decide(worked_example_truth());
  engine.reset();
  for (const ModuleActivation& m : engine.modules()) {
    EXPECT_EQ(m.activation, 0.0);
    EXPECT_EQ(m.h, 0.0);
    for (double v : m.per_goal) EXPECT_EQ(v, 0.0);
  }
  EXPECT_EQ(engine.thresholds(), (std::vector<double>{0.8}));

  const Decision again = engine.decide(worked_example_truth());
  EXPECT_EQ(again.selected, first.selected);
  EXPECT_EQ(again.iteration, first.iteration);
  EXPECT_EQ(again.thresholds, first.thresholds);
  Engine fresh(network);
  fresh.decide(worked_example_truth());
  for (std::size_t k = 0; k < network->modules.size(); ++k) {
    EXPECT_EQ(engine.modules()[k].activation, fresh.modules()[k].activation);
  }
}

TEST(EngineSpreading, EqualMagnitudesKeepTheEarlierLink) {
  // Into Target: a successor link from Needs (+) and a conflictor link from Hates (−) with
  // exactly equal magnitudes (γ = δ, equal activations). The link from the module declared
  // first comes first and wins.
  for (bool needs_first : {true, false}) {
    NetworkBuilder b;
    b.parameters().delta = b.parameters().gamma;
    b.proposition("p").proposition("done");
    b.goal("g", "done");
    const auto add_source = [&](bool needs) {
      if (needs) {
        b.module("Needs", {"p"}, {{"done", 0.5}});
      } else {
        b.module("Hates", {"not p"}, {{"done", 0.5}});
      }
    };
    add_source(needs_first);
    add_source(!needs_first);
    b.module("Target", {}, {{"p", 0.5}});
    Engine engine(b.build());
    engine.set_tracing(true);
    const Decision d = engine.decide(std::vector<double>{0.5, 0.0});
    // At t = 2: γ · a_jg^1 · ex · (1 − τ(p)), with a_jg^1 = γ · 1 · 0.5 for both sources.
    const double expected = 0.8 * 0.4 * 0.5 * 0.5;
    EXPECT_NEAR(d.trace.at(1).modules[2].per_goal[0], needs_first ? expected : -expected, kTol);
  }
}

TEST(EngineDecisions, MisuseIsRefused) {
  EXPECT_THROW(Engine(nullptr), std::invalid_argument);
  auto unlinked = std::make_shared<Network>(*worked_example());
  unlinked->goal_link_begin.clear();
  EXPECT_THROW(Engine{unlinked}, std::invalid_argument);
  auto bad_literal = std::make_shared<Network>(*worked_example());
  bad_literal->modules[0].preconditions.push_back({99, false});
  EXPECT_THROW(Engine{bad_literal}, std::invalid_argument);
  Engine engine(worked_example());
  const std::vector<double> short_truth = {0.5, 0.5};
  EXPECT_THROW(engine.decide(short_truth), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Resources and selection. These networks keep h fixed: β = 0, γ = 1 and only goal links (no
// preconditions, so no module links), so every iteration h = γ·m·ex = ex.

NetworkBuilder fixed_h_builder() {
  NetworkBuilder b;
  b.proposition("done");
  b.goal("g", "done");
  b.parameters().beta = 0.0;
  b.parameters().gamma = 1.0;
  return b;
}

void add_fixed(NetworkBuilder& b, const std::string& name, double h,
               const std::vector<testing::UseSpec>& uses = {{"body", 1}}) {
  b.module(name, {}, {{"done", h}}, uses);
}

const std::vector<double> kNotDone = {0.0};

TEST(EngineResources, ModuleNeedingMoreUnitsThanExistNeverRuns) {
  auto b = fixed_h_builder();
  add_fixed(b, "Greedy", 0.9, {{"body", 2}});
  add_fixed(b, "Modest", 0.55);
  Engine engine(b.build());
  const Decision d = engine.decide(kNotDone);
  // Greedy clears θ but never fits; Modest waits until θ has decayed to 0.5.
  EXPECT_EQ(names(engine.network(), d.selected), (std::vector<std::string>{"Modest"}));
  EXPECT_EQ(d.iteration, 4);
  for (int i = 0; i < 20; ++i) {
    for (Index k : engine.decide(kNotDone).selected) EXPECT_NE(k, 0u);
  }
}

TEST(EngineResources, OnlyModuleNeedingTooManyUnitsSelectsNothing) {
  auto b = fixed_h_builder();
  add_fixed(b, "Greedy", 0.9, {{"body", 2}});
  Engine engine(b.build());
  const Decision d = engine.decide(kNotDone);
  EXPECT_TRUE(d.selected.empty());
  EXPECT_EQ(d.iteration, std::nullopt);
  // It failed on units, not on θ: nothing to lower.
  EXPECT_EQ(engine.thresholds(), (std::vector<double>{0.8}));
}

TEST(EngineResources, ModulesOnDifferentResourcesExecuteInOnePass) {
  auto b = fixed_h_builder();
  b.resource("kicker", 1);
  add_fixed(b, "Walk", 0.9);
  add_fixed(b, "Kick", 0.95, {{"kicker", 1}});
  Engine engine(b.build());
  const Decision d = engine.decide(kNotDone);
  EXPECT_EQ(names(engine.network(), d.selected), (std::vector<std::string>{"Kick", "Walk"}));
  EXPECT_EQ(d.iteration, 1);
}

TEST(EngineResources, ModuleUsingBodyAndAnotherResource) {
  {
    auto b = fixed_h_builder();
    b.resource("kicker", 1);
    add_fixed(b, "Walk", 0.9);
    add_fixed(b, "WalkAndKick", 0.85, {{"body", 1}, {"kicker", 1}});
    add_fixed(b, "Kick", 0.82, {{"kicker", 1}});
    Engine engine(b.build());
    // Walk takes body, so WalkAndKick does not fit; the kicker stays free for Kick.
    EXPECT_EQ(names(engine.network(), engine.decide(kNotDone).selected),
              (std::vector<std::string>{"Walk", "Kick"}));
  }
  {
    auto b = fixed_h_builder();
    b.resource("kicker", 1);
    add_fixed(b, "Walk", 0.9);
    add_fixed(b, "WalkAndKick", 0.95, {{"body", 1}, {"kicker", 1}});
    add_fixed(b, "Kick", 0.82, {{"kicker", 1}});
    Engine engine(b.build());
    EXPECT_EQ(names(engine.network(), engine.decide(kNotDone).selected),
              (std::vector<std::string>{"WalkAndKick"}));
  }
}

TEST(EngineResources, MultiUnitResourceIsShared) {
  auto b = fixed_h_builder();
  b.resource("radio", 2);
  add_fixed(b, "A", 0.9, {{"radio", 1}});
  add_fixed(b, "B", 0.85, {{"radio", 1}});
  add_fixed(b, "C", 0.95, {{"radio", 1}});
  Engine engine(b.build());
  EXPECT_EQ(names(engine.network(), engine.decide(kNotDone).selected),
            (std::vector<std::string>{"C", "A"}));
}

TEST(EngineResources, ThresholdsDecayPerResource) {
  auto b = fixed_h_builder();
  b.resource("kicker", 1).resource("arm", 1);
  b.parameters().max_iterations = 1;
  add_fixed(b, "Walk", 0.35);
  add_fixed(b, "Kick", 0.65, {{"kicker", 1}});
  Engine engine(b.build());
  enum { kBody, kKicker, kArm };

  engine.decide(kNotDone);  // both blocked; nobody uses the arm
  EXPECT_NEAR(engine.thresholds()[kBody], 0.7, kTol);
  EXPECT_NEAR(engine.thresholds()[kKicker], 0.7, kTol);
  EXPECT_NEAR(engine.thresholds()[kArm], 0.8, kTol);
  engine.decide(kNotDone);
  const Decision d = engine.decide(kNotDone);  // θ 0.6: Kick clears it
  EXPECT_EQ(names(engine.network(), d.selected), (std::vector<std::string>{"Kick"}));
  EXPECT_NEAR(d.thresholds[kBody], 0.6, kTol);
  EXPECT_NEAR(d.thresholds[kKicker], 0.6, kTol);
  EXPECT_NEAR(engine.thresholds()[kBody], 0.5, kTol);    // still blocking Walk
  EXPECT_NEAR(engine.thresholds()[kKicker], 0.8, kTol);  // used: reset
  EXPECT_NEAR(engine.thresholds()[kArm], 0.8, kTol);
  engine.decide(kNotDone);
  EXPECT_NEAR(engine.thresholds()[kBody], 0.4, kTol);
  EXPECT_NEAR(engine.thresholds()[kKicker], 0.7, kTol);
}

TEST(EngineResources, UsedResourceResetsEvenWhenItAlsoBlocked) {
  auto b = fixed_h_builder();
  b.resource("body", 2);
  add_fixed(b, "Strong", 0.9);
  add_fixed(b, "Weak", 0.3);
  Engine engine(b.build());
  const Decision d = engine.decide(kNotDone);
  EXPECT_EQ(names(engine.network(), d.selected), (std::vector<std::string>{"Strong"}));
  EXPECT_NEAR(engine.thresholds()[0], 0.8, kTol);
}

TEST(EngineResources, ThresholdNeverDropsBelowTheFloor) {
  auto b = fixed_h_builder();
  b.parameters().theta_decay = 0.5;
  add_fixed(b, "Faint", 0.02);
  Engine engine(b.build());
  engine.set_tracing(true);
  const Decision d = engine.decide(kNotDone);
  ASSERT_EQ(d.trace.size(), 3u);
  EXPECT_NEAR(d.trace[1].thresholds[0], 0.3, kTol);
  EXPECT_EQ(d.trace[2].thresholds[0], 1e-5);
  EXPECT_EQ(d.iteration, 3);
}

TEST(EngineSelection, TiesGoToTheModuleDeclaredFirst) {
  for (const auto& [first, second] : {std::pair{"Alpha", "Beta"}, std::pair{"Beta", "Alpha"}}) {
    auto b = fixed_h_builder();
    add_fixed(b, first, 0.9);
    add_fixed(b, second, 0.9);
    Engine engine(b.build());
    const Decision d = engine.decide(kNotDone);
    EXPECT_EQ(names(engine.network(), d.selected), (std::vector<std::string>{first}));
  }
}

TEST(EngineSelection, HigherHWinsRegardlessOfDeclarationOrder) {
  auto b = fixed_h_builder();
  add_fixed(b, "Low", 0.85);
  add_fixed(b, "High", 0.9);
  Engine engine(b.build());
  EXPECT_EQ(names(engine.network(), engine.decide(kNotDone).selected),
            (std::vector<std::string>{"High"}));
}

TEST(EngineSelection, HBelowOneHundredthIsNeverSelectedAndBlocksNothing) {
  auto b = fixed_h_builder();
  b.parameters().max_iterations = 100;
  add_fixed(b, "Whisper", 0.009);
  // Negative h: its only effect undoes the goal (protected-goal link).
  b.module("Spoiler", {}, {{"not done", 0.5}});
  Engine engine(b.build());
  const Decision d = engine.decide(kNotDone);
  EXPECT_NEAR(engine.modules()[0].h, 0.009, kTol);
  EXPECT_NEAR(engine.modules()[1].h, -0.35, kTol);
  EXPECT_TRUE(d.selected.empty());
  EXPECT_EQ(d.iteration, std::nullopt);
  EXPECT_EQ(engine.thresholds(), (std::vector<double>{0.8}));
}

// ---------------------------------------------------------------------------------------------
// Derived propositions

Instruction push(double v) {
  return {OpCode::constant, 0, v};
}
Instruction feature(Index i) {
  return {OpCode::feature, i, 0.0};
}
Instruction prop(Index i) {
  return {OpCode::proposition, i, 0.0};
}
Instruction op(OpCode code) {
  return {code, 0, 0.0};
}

// Runs `program` as the derived proposition 1 of a network whose proposition 0 is an input
// with truth 0.7.
double evaluate(std::vector<Instruction> program, const std::vector<double>& features = {}) {
  Network n;
  n.propositions.push_back({"in", true, {}});
  n.propositions.push_back({"derived", false, std::move(program)});
  n.evaluation_order = {1};
  std::vector<double> truth = {0.7, -1.0};
  evaluate_propositions(n, truth, features);
  EXPECT_EQ(truth[0], 0.7);  // inputs are left alone
  return truth[1];
}

double call(OpCode code, const std::vector<double>& args) {
  std::vector<Instruction> program;
  for (double a : args) program.push_back(push(a));
  program.push_back(op(code));
  return evaluate(program);
}

TEST(DerivedPropositions, Leaves) {
  EXPECT_DOUBLE_EQ(evaluate({push(0.3)}), 0.3);
  EXPECT_DOUBLE_EQ(evaluate({feature(1)}, {0.9, 0.42}), 0.42);
  EXPECT_DOUBLE_EQ(evaluate({prop(0)}), 0.7);
}

TEST(DerivedPropositions, FuzzyLogic) {
  EXPECT_DOUBLE_EQ(call(OpCode::negate, {0.3}), 0.7);
  EXPECT_DOUBLE_EQ(call(OpCode::product, {0.5, 0.4}), 0.2);
  EXPECT_DOUBLE_EQ(call(OpCode::sum, {0.5, 0.4}), 0.7);
}

TEST(DerivedPropositions, ComparisonsAreCrispAndOrdered) {
  EXPECT_EQ(call(OpCode::less, {1.0, 2.0}), 1.0);
  EXPECT_EQ(call(OpCode::less, {2.0, 1.0}), 0.0);
  EXPECT_EQ(call(OpCode::less, {1.0, 1.0}), 0.0);
  EXPECT_EQ(call(OpCode::less_equal, {1.0, 1.0}), 1.0);
  EXPECT_EQ(call(OpCode::less_equal, {2.0, 1.0}), 0.0);
  EXPECT_EQ(call(OpCode::greater, {2.0, 1.0}), 1.0);
  EXPECT_EQ(call(OpCode::greater, {1.0, 1.0}), 0.0);
  EXPECT_EQ(call(OpCode::greater_equal, {1.0, 1.0}), 1.0);
  EXPECT_EQ(call(OpCode::greater_equal, {1.0, 2.0}), 0.0);
}

TEST(DerivedPropositions, Ramps) {
  EXPECT_DOUBLE_EQ(call(OpCode::ramp_up, {1.0, 0.5, 1.5}), 0.5);
  EXPECT_EQ(call(OpCode::ramp_up, {0.2, 0.5, 1.5}), 0.0);
  EXPECT_EQ(call(OpCode::ramp_up, {2.0, 0.5, 1.5}), 1.0);
  EXPECT_NEAR(call(OpCode::ramp_down, {0.8, 0.3, 1.5}), 1.0 - 0.5 / 1.2, 1e-12);
  EXPECT_EQ(call(OpCode::ramp_down, {0.1, 0.3, 1.5}), 1.0);
  EXPECT_EQ(call(OpCode::ramp_down, {3.0, 0.3, 1.5}), 0.0);
  // lo == hi: a step at hi.
  EXPECT_EQ(call(OpCode::ramp_up, {1.0, 1.0, 1.0}), 1.0);
  EXPECT_EQ(call(OpCode::ramp_up, {0.9, 1.0, 1.0}), 0.0);
  EXPECT_EQ(call(OpCode::ramp_down, {1.0, 1.0, 1.0}), 0.0);
}

TEST(DerivedPropositions, TriangleAndTrapezoid) {
  EXPECT_DOUBLE_EQ(call(OpCode::triangle, {0.5, 0.0, 1.0, 2.0}), 0.5);
  EXPECT_EQ(call(OpCode::triangle, {1.0, 0.0, 1.0, 2.0}), 1.0);
  EXPECT_DOUBLE_EQ(call(OpCode::triangle, {1.5, 0.0, 1.0, 3.0}), 0.75);
  EXPECT_EQ(call(OpCode::triangle, {-1.0, 0.0, 1.0, 2.0}), 0.0);
  EXPECT_EQ(call(OpCode::triangle, {2.0, 0.0, 1.0, 2.0}), 0.0);
  EXPECT_EQ(call(OpCode::triangle, {0.0, 0.0, 0.0, 1.0}), 1.0);  // a == b still peaks

  EXPECT_DOUBLE_EQ(call(OpCode::trapezoid, {0.5, 0.0, 1.0, 2.0, 3.0}), 0.5);
  EXPECT_EQ(call(OpCode::trapezoid, {1.5, 0.0, 1.0, 2.0, 3.0}), 1.0);
  EXPECT_DOUBLE_EQ(call(OpCode::trapezoid, {2.75, 0.0, 1.0, 2.0, 3.0}), 0.25);
  EXPECT_EQ(call(OpCode::trapezoid, {3.5, 0.0, 1.0, 2.0, 3.0}), 0.0);
  EXPECT_EQ(call(OpCode::trapezoid, {-0.5, 0.0, 1.0, 2.0, 3.0}), 0.0);
}

TEST(DerivedPropositions, MinMaxAbsClamp) {
  EXPECT_DOUBLE_EQ(call(OpCode::minimum, {0.3, 0.6}), 0.3);
  EXPECT_DOUBLE_EQ(call(OpCode::maximum, {0.3, 0.6}), 0.6);
  EXPECT_DOUBLE_EQ(call(OpCode::absolute, {-0.4}), 0.4);
  EXPECT_DOUBLE_EQ(call(OpCode::clamp, {0.9, 0.2, 0.6}), 0.6);
  EXPECT_DOUBLE_EQ(call(OpCode::clamp, {0.1, 0.2, 0.6}), 0.2);
  EXPECT_DOUBLE_EQ(call(OpCode::clamp, {0.4, 0.2, 0.6}), 0.4);
}

TEST(DerivedPropositions, ResultIsClampedToTheUnitIntervalAndNanIsFalse) {
  EXPECT_EQ(evaluate({push(2.5)}), 1.0);
  EXPECT_EQ(evaluate({push(-0.5)}), 0.0);
  EXPECT_EQ(call(OpCode::absolute, {-2.0}), 1.0);
  EXPECT_EQ(evaluate({feature(0)}, {std::numeric_limits<double>::quiet_NaN()}), 0.0);
}

TEST(DerivedPropositions, NestedExpressionAndDependencyOrder) {
  // d1 = ramp_down(ball.distance, 0.3, 1.5); d2 = d1 and not in
  Network n;
  n.features = {"ball.distance"};
  n.propositions.push_back({"in", true, {}});
  n.propositions.push_back(
      {"d2", false, {prop(2), prop(0), op(OpCode::negate), op(OpCode::product)}});
  n.propositions.push_back(
      {"d1", false, {feature(0), push(0.3), push(1.5), op(OpCode::ramp_down)}});
  n.evaluation_order = {2, 1};
  std::vector<double> truth = {0.25, 0.0, 0.0};
  const std::vector<double> features = {0.6};
  evaluate_propositions(n, truth, features);
  EXPECT_DOUBLE_EQ(truth[2], 0.75);
  EXPECT_DOUBLE_EQ(truth[1], 0.75 * 0.75);
}

TEST(DerivedPropositions, MalformedProgramsThrow) {
  EXPECT_THROW(evaluate({op(OpCode::product)}), std::invalid_argument);
  EXPECT_THROW(evaluate({push(0.1), push(0.2)}), std::invalid_argument);
  EXPECT_THROW(evaluate({}), std::invalid_argument);
  EXPECT_THROW(evaluate({feature(3)}, {0.1}), std::invalid_argument);
  EXPECT_THROW(evaluate({prop(9)}), std::invalid_argument);
  EXPECT_THROW(evaluate(std::vector<Instruction>(40, push(0.1))), std::invalid_argument);
}

}  // namespace
}  // namespace csf::dsl
