// google benchmarks of the sim layer: policy steps of a batch of go1s on the
// complex-2 benchmark world and on flat ground, one thread and all.
#include <benchmark/benchmark.h>

#include "hipan/core/parallel.h"
#include "hipan/sim/sim_batch.h"
#include "workloads.h"

namespace hipan::bench {

namespace {

void run_batch(benchmark::State& state, bool flat) {
  const FamilyConfig family = load_family("complex-2");
  const World world = generate_world(family, family.benchmark_seed);
  const Planner planner(world);
  const auto model = SimModel::build(flat ? nullptr : &world);
  const int n = 8;
  SimBatch sim(*model, n, 1);
  std::vector<int> ids;
  int i = 0;
  for (const BasePose& b : standing_poses(planner, n, 3)) {
    const double g = flat ? 0.0 : world.ground_height(b.position.x(), b.position.y());
    sim.set_spawn(i, {b.position.x(), b.position.y(), g + 0.32}, 0.0);
    ids.push_back(i++);
  }
  sim.reset(ids);
  const ThreadLimit limit(static_cast<int>(state.range(0)));
  const std::vector<float> zeros(n * kNumJoints, 0.0f);
  for (auto _ : state) sim.step(zeros);
  // physics steps per second: robots x decimation per policy step
  state.counters["physics_steps_per_s"] =
      benchmark::Counter(static_cast<double>(n) * 4, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_PolicyStepComplex2(benchmark::State& state) { run_batch(state, false); }
BENCHMARK(BM_PolicyStepComplex2)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_PolicyStepFlat(benchmark::State& state) { run_batch(state, true); }
BENCHMARK(BM_PolicyStepFlat)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

}  // namespace hipan::bench

BENCHMARK_MAIN();
