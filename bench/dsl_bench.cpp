// Behavior-network benchmarks: compiling networks/field_player.ebn, one decision of it, and
// decisions on random networks of 10, 100 and 1000 modules (to see how cost grows with links).
#include <benchmark/benchmark.h>
#include <csf/dsl/compiler.hpp>
#include <csf/dsl/engine.hpp>

#include <random>
#include <string>

namespace {

const std::string kFieldPlayer = std::string(CSF_SOURCE_DIR) + "/networks/field_player.ebn";

void BM_CompileFieldPlayer(benchmark::State& state) {
  for (auto _ : state) {
    auto result = csf::dsl::compile_file(kFieldPlayer);
    if (!result.network) {
      state.SkipWithError("networks/field_player.ebn does not compile");
      return;
    }
    benchmark::DoNotOptimize(result.network);
  }
}
BENCHMARK(BM_CompileFieldPlayer)->Unit(benchmark::kMicrosecond);

// A typical in-match state: ball seen at mid range, this player active.
std::vector<double> field_player_state(const csf::dsl::Network& net) {
  std::vector<double> truth(net.propositions.size(), 0.0);
  for (const char* name : {"ball_seen", "role_active"}) {
    const auto i = net.find_proposition(name);
    if (i != csf::dsl::kNotFound) truth[i] = 1.0;
  }
  std::vector<double> features(net.features.size(), 2.0);
  csf::dsl::evaluate_propositions(net, truth, features);
  return truth;
}

void BM_DecideFieldPlayer(benchmark::State& state) {
  auto result = csf::dsl::compile_file(kFieldPlayer);
  if (!result.network) {
    state.SkipWithError("networks/field_player.ebn does not compile");
    return;
  }
  const auto truth = field_player_state(*result.network);
  csf::dsl::Engine engine(result.network);
  for (auto _ : state) {
    engine.reset();  // a full decision from zero activations, the worst case of one cycle
    benchmark::DoNotOptimize(engine.decide(truth));
  }
  state.counters["modules"] = static_cast<double>(result.network->modules.size());
  state.counters["links"] =
      static_cast<double>(result.network->goal_links.size() + result.network->module_links.size());
}
BENCHMARK(BM_DecideFieldPlayer)->Unit(benchmark::kMicrosecond);

// Random networks shaped like hand-written ones: 3 goals, P = modules propositions, each module
// with 2 preconditions and 2 effects drawn from the propositions.
std::shared_ptr<csf::dsl::Network> random_network(std::size_t modules, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto net = std::make_shared<csf::dsl::Network>();
  const std::size_t propositions = std::max<std::size_t>(4, modules);
  std::uniform_int_distribution<csf::dsl::Index> pick(0, static_cast<csf::dsl::Index>(propositions - 1));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::bernoulli_distribution coin(0.3);
  for (std::size_t p = 0; p < propositions; ++p) net->propositions.push_back({"p" + std::to_string(p), true, {}});
  for (int g = 0; g < 3; ++g) net->goals.push_back({"g" + std::to_string(g), {pick(rng), false}, unit(rng), {}});
  net->resources.push_back({"body", 1});
  for (std::size_t k = 0; k < modules; ++k) {
    csf::dsl::Module m;
    m.name = "m" + std::to_string(k);
    m.skill = "S";
    for (int i = 0; i < 2; ++i) m.preconditions.push_back({pick(rng), coin(rng)});
    for (int i = 0; i < 2; ++i) m.effects.push_back({{pick(rng), coin(rng)}, unit(rng)});
    m.uses.push_back({0, 1});
    net->modules.push_back(std::move(m));
  }
  net->parameters.max_iterations = 10;
  net->parameters.theta = 1000.0;  // never select: every decision runs all iterations
  csf::dsl::build_links(*net);
  return net;
}

void BM_DecideRandom(benchmark::State& state) {
  const auto net = random_network(static_cast<std::size_t>(state.range(0)), 42);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> truth(net->propositions.size());
  for (auto& t : truth) t = unit(rng);
  csf::dsl::Engine engine(net);
  for (auto _ : state) {
    benchmark::DoNotOptimize(engine.decide(truth));
  }
  const double links = static_cast<double>(net->goal_links.size() + net->module_links.size());
  state.counters["links"] = links;
  state.counters["iterations"] = net->parameters.max_iterations;
  state.SetComplexityN(static_cast<benchmark::IterationCount>(links));
}
BENCHMARK(BM_DecideRandom)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond)->Complexity();

}  // namespace
