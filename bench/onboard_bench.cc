// google benchmarks of the on-board step (issue #21): the high-level student's step (depth
// preprocessing and forward pass; at 45 x 80 and over the whole 180 x 320 image) and the
// low-level student's, batch 1, one thread.
#include <benchmark/benchmark.h>

#include "hipan/core/parallel.h"
#include "workloads.h"

namespace hipan::bench {

namespace {

void run(benchmark::State& state, void (OnboardWorkload::*step)(), bool full_resolution = false) {
  const ThreadLimit one(1);
  OnboardWorkload w(full_resolution);
  for (auto _ : state) (w.*step)();
}

void BM_HighLevelStudentStep(benchmark::State& state) { run(state, &OnboardWorkload::high_step); }
BENCHMARK(BM_HighLevelStudentStep)->Unit(benchmark::kMillisecond);

void BM_HighLevelStudentStepFullResolution(benchmark::State& state) {
  run(state, &OnboardWorkload::high_step, true);
}
BENCHMARK(BM_HighLevelStudentStepFullResolution)->Unit(benchmark::kMillisecond);

void BM_LowLevelStudentForward(benchmark::State& state) { run(state, &OnboardWorkload::low_forward); }
BENCHMARK(BM_LowLevelStudentForward)->Unit(benchmark::kMicrosecond);

void BM_LowLevelControllerStep(benchmark::State& state) { run(state, &OnboardWorkload::low_step); }
BENCHMARK(BM_LowLevelControllerStep)->Unit(benchmark::kMicrosecond);

}  // namespace

}  // namespace hipan::bench

BENCHMARK_MAIN();
