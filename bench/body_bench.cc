// google benchmarks of the body tier: one high-level step, with and without the teacher's maps.
#include <benchmark/benchmark.h>

#include "workloads.h"

namespace hipan::bench {

namespace {

BodyWorkload& workload() {
  static BodyWorkload w(64);
  return w;
}

void BM_BodyStep(benchmark::State& state) {
  BodyWorkload& w = workload();
  for (auto _ : state) w.step(false);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(w.bodies.size()));
}
BENCHMARK(BM_BodyStep)->Unit(benchmark::kMicrosecond);

void BM_BodyStepWithMaps(benchmark::State& state) {
  BodyWorkload& w = workload();
  for (auto _ : state) w.step(true);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(w.bodies.size()));
}
BENCHMARK(BM_BodyStepWithMaps)->Unit(benchmark::kMicrosecond);

}  // namespace

}  // namespace hipan::bench

BENCHMARK_MAIN();
