// Plugin load time: csf::load_plugin (dlopen, descriptor checks, describe() of every component)
// and the dlclose when the last reference to the library goes.
#include <benchmark/benchmark.h>
#include <dlfcn.h>

#include <filesystem>

#include <csf/plugin_loader.hpp>
#include <csf/registry.hpp>

namespace {

const std::filesystem::path kPlugin = CSF_BENCH_PLUGIN_PATH;

// Whether the dynamic linker still has the plugin mapped (RTLD_NOLOAD never loads it).
bool plugin_mapped() {
  void* handle = dlopen(kPlugin.c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (handle == nullptr) return false;
  dlclose(handle);
  return true;
}

// Reports whether the library really was unmapped after the last iteration: if it was not
// (e.g. a unique symbol made it RTLD_NODELETE), the numbers exclude the mmap/relocation cost.
void check_unloaded(benchmark::State& state) {
  state.counters["unloaded"] = plugin_mapped() ? 0.0 : 1.0;
}

// Cold: every iteration maps, relocates and initialises the library, then closes it.
void BM_PluginLoad(benchmark::State& state) {
  for (auto _ : state) {
    csf::LoadedPlugin plugin = csf::load_plugin(kPlugin);
    benchmark::DoNotOptimize(plugin.components.data());
  }  // LoadedPlugin's shared_ptr<SharedLibrary> goes here: dlclose
  check_unloaded(state);
}
BENCHMARK(BM_PluginLoad);

// Warm: the library is held open elsewhere, so dlopen/dlclose only count references; what is left
// is the ELF check, the descriptor checks and describe() of each component.
void BM_PluginLoad_AlreadyOpen(benchmark::State& state) {
  const csf::LoadedPlugin keep = csf::load_plugin(kPlugin);
  for (auto _ : state) {
    csf::LoadedPlugin plugin = csf::load_plugin(kPlugin);
    benchmark::DoNotOptimize(plugin.components.data());
  }
}
BENCHMARK(BM_PluginLoad_AlreadyOpen);

// Load, register, instantiate (validate parameters, create, configure) one component, then tear
// everything down: the component, the registry, and with the last reference the library.
void BM_PluginLoadAndInstantiate(benchmark::State& state) {
  for (auto _ : state) {
    csf::ComponentRegistry registry;
    {
      const csf::LoadedPlugin plugin = csf::load_plugin(kPlugin);
      const auto refused = registry.add(plugin);
      if (!refused.empty()) {
        state.SkipWithError(refused.front().message.c_str());
        break;
      }
    }
    csf::ComponentInstance instance = registry.instantiate("BenchSource", {});
    benchmark::DoNotOptimize(instance.object.get());
  }
  check_unloaded(state);
}
BENCHMARK(BM_PluginLoadAndInstantiate);

}  // namespace
