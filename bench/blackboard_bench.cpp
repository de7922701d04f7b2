// Blackboard access as a component sees it (csf::Context, with the access check) and raw
// (csf::Blackboard, as hosts and the player use it).
#include <benchmark/benchmark.h>

#include <csf/blackboard.hpp>
#include <csf/component.hpp>

namespace bench {
struct Foo {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  int count = 0;
};
}  // namespace bench

CSF_REPRESENTATION(bench::Foo, "bench.Foo");

namespace {

using bench::Foo;

csf::ComponentSpec reader_spec() {
  return csf::ComponentSpec("BenchReader", csf::ComponentKind::filter).requires_<Foo>();
}
csf::ComponentSpec writer_spec() {
  return csf::ComponentSpec("BenchWriter", csf::ComponentKind::filter).provides<Foo>();
}

void BM_ContextRead(benchmark::State& state) {
  csf::Blackboard blackboard;
  blackboard.put(Foo{1.0, 2.0, 0.5, 3});
  const csf::ComponentSpec spec = reader_spec();
  const csf::Context ctx(blackboard, spec, csf::TimePoint{}, csf::Duration{}, 0);
  for (auto _ : state) {
    const Foo& foo = ctx.read<Foo>();
    benchmark::DoNotOptimize(foo);
  }
}
BENCHMARK(BM_ContextRead);

void BM_ContextWrite(benchmark::State& state) {
  csf::Blackboard blackboard;
  blackboard.put(Foo{});
  const csf::ComponentSpec spec = writer_spec();
  csf::Context ctx(blackboard, spec, csf::TimePoint{}, csf::Duration{}, 0);
  for (auto _ : state) {
    Foo& foo = ctx.write<Foo>();
    foo.count += 1;
    benchmark::DoNotOptimize(foo);
  }
  benchmark::DoNotOptimize(blackboard.get<Foo>().count);
}
BENCHMARK(BM_ContextWrite);

// Context::updated<T>(): the freshness query a filter asks of a required representation.
void BM_ContextUpdated(benchmark::State& state) {
  csf::Blackboard blackboard;
  blackboard.put(Foo{});
  const csf::ComponentSpec spec = reader_spec();
  const csf::Context ctx(blackboard, spec, csf::TimePoint{}, csf::Duration{}, 0);
  for (auto _ : state) {
    bool fresh = ctx.updated<Foo>();
    benchmark::DoNotOptimize(fresh);
  }
}
BENCHMARK(BM_ContextUpdated);

void BM_BlackboardGetTyped(benchmark::State& state) {
  csf::Blackboard blackboard;
  blackboard.put(Foo{1.0, 2.0, 0.5, 3});
  for (auto _ : state) {
    Foo& foo = blackboard.get<Foo>();
    benchmark::DoNotOptimize(foo);
  }
}
BENCHMARK(BM_BlackboardGetTyped);

void BM_BlackboardGetById(benchmark::State& state) {
  csf::Blackboard blackboard;
  blackboard.put(Foo{1.0, 2.0, 0.5, 3});
  const csf::RepresentationId id = csf::representation_id<Foo>();
  for (auto _ : state) {
    void* slot = blackboard.get(id);
    benchmark::DoNotOptimize(slot);
  }
}
BENCHMARK(BM_BlackboardGetById);

// Blackboard::put<T>(): how a host writes an input (ensure + copy + write stamp).
void BM_BlackboardPut(benchmark::State& state) {
  csf::Blackboard blackboard;
  Foo value{1.0, 2.0, 0.5, 0};
  for (auto _ : state) {
    value.count += 1;
    Foo& slot = blackboard.put(value);
    benchmark::DoNotOptimize(slot);
  }
}
BENCHMARK(BM_BlackboardPut);

}  // namespace
