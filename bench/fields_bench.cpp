// Preferred-pose computation (paper IV-A): one field player's preferred poses for the three roles
// (active, strategic, support) from its own view of a 4-against-4 scene, with the shipped field
// definitions at their 0.1 m grid and refinement — what the strategy runs every 100 ms cycle.
// Also each role alone, and the active field at a finer grid, to see what resolution costs.
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include <csf/fields/preferred_pose.hpp>
#include <csf/fields/scene.hpp>

namespace {

namespace f = csf::fields;

const f::RoleFields& shipped_fields() {
  static const f::RoleFields fields = [] {
    auto loaded = f::load_role_fields(std::string(CSF_FIELDS_DATA_DIR) + "/definitions");
    if (!loaded.ok()) throw std::runtime_error(csf::format_problem(loaded.problems.front()));
    return *loaded.fields;
  }();
  return fields;
}

// The Figs. 9–11 scene (4 against 4) as the supporter sees it.
f::Situation four_against_four() {
  auto parsed = f::parse_scene_file(std::string(CSF_FIELDS_DATA_DIR) + "/scenes/fig9_11.toml");
  if (!parsed.ok()) throw std::runtime_error(csf::format_problem(parsed.problems.front()));
  return parsed.scene->situation_of(*parsed.scene->player_for(csf::model::Role::support));
}

void BM_PreferredPosesThreeRoles(benchmark::State& state) {
  const f::RoleFields& fields = shipped_fields();
  f::Situation situation = four_against_four();
  for (auto _ : state) {
    // Nudge the ball so that nothing can be hoisted out of the loop.
    situation.ball.x() += 1e-9;
    benchmark::DoNotOptimize(f::preferred_poses(fields, situation));
  }
  state.SetItemsProcessed(state.iterations() * 3);
}
BENCHMARK(BM_PreferredPosesThreeRoles)->Unit(benchmark::kMicrosecond);

void BM_PreferredPoseOneRole(benchmark::State& state) {
  const auto role = static_cast<csf::model::Role>(state.range(0));
  const f::FieldDefinition& definition = *shipped_fields().of(role);
  const f::Situation situation = four_against_four();
  for (auto _ : state) {
    benchmark::DoNotOptimize(f::preferred_pose(f::FieldEvaluator(definition, situation)));
  }
  state.SetLabel(std::string(csf::model::to_string(role)));
}
BENCHMARK(BM_PreferredPoseOneRole)
    ->Arg(static_cast<int>(csf::model::Role::active))
    ->Arg(static_cast<int>(csf::model::Role::strategic))
    ->Arg(static_cast<int>(csf::model::Role::support))
    ->Unit(benchmark::kMicrosecond);

void BM_ActiveFieldResolution(benchmark::State& state) {
  f::FieldDefinition definition = shipped_fields().active;
  definition.search.resolution = static_cast<double>(state.range(0)) / 100.0;
  const f::Situation situation = four_against_four();
  for (auto _ : state) {
    benchmark::DoNotOptimize(f::preferred_pose(f::FieldEvaluator(definition, situation)));
  }
  state.SetLabel(std::to_string(state.range(0)) + " cm grid");
}
BENCHMARK(BM_ActiveFieldResolution)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);

}  // namespace
