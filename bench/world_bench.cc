// google benchmarks of the world and plan layers, on the complex-2 benchmark world.
#include <benchmark/benchmark.h>

#include "hipan/plan/task_sampler.h"
#include "workloads.h"

namespace hipan::bench {

namespace {

const FamilyConfig& family() {
  static const FamilyConfig f = load_family("complex-2");
  return f;
}
const World& world() {
  static const World w = generate_world(family(), family().benchmark_seed);
  return w;
}
const Planner& planner() {
  static const Planner p(world());
  return p;
}

void BM_GenerateWorld(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(generate_world(family(), family().benchmark_seed));
}
BENCHMARK(BM_GenerateWorld)->Unit(benchmark::kMillisecond);

void BM_WorldMaps(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(WorldMaps::build(world()));
}
BENCHMARK(BM_WorldMaps)->Unit(benchmark::kMillisecond);

void BM_Traversability(benchmark::State& state) {
  const WorldMaps maps = WorldMaps::build(world());
  const RobotShape shape;
  for (auto _ : state) benchmark::DoNotOptimize(Traversability::build(maps, shape));
}
BENCHMARK(BM_Traversability)->Unit(benchmark::kMillisecond);

void BM_Gvd(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(Gvd::build(planner().traversability()));
}
BENCHMARK(BM_Gvd)->Unit(benchmark::kMillisecond);

void BM_ShortestPathAcross(benchmark::State& state) {
  const auto [from, to] = far_corners(planner());
  for (auto _ : state) benchmark::DoNotOptimize(planner().shortest_path(from, to));
}
BENCHMARK(BM_ShortestPathAcross)->Unit(benchmark::kMillisecond);

void BM_GvdPathAcross(benchmark::State& state) {
  const auto [from, to] = far_corners(planner());
  for (auto _ : state) benchmark::DoNotOptimize(planner().gvd_path(from, to));
}
BENCHMARK(BM_GvdPathAcross)->Unit(benchmark::kMillisecond);

void BM_Tasks300(benchmark::State& state) {
  const TaskSamplerConfig config;
  for (auto _ : state) benchmark::DoNotOptimize(sample_tasks(planner(), config, 0));
}
BENCHMARK(BM_Tasks300)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

}  // namespace hipan::bench

BENCHMARK_MAIN();
