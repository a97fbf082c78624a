// google benchmarks of the eval layer: one oracle episode on the complex-2 benchmark world's first
// task, on the body tier and on the physics tier (mujoco with the low-level student), one thread.
#include <benchmark/benchmark.h>

#include "hipan/core/parallel.h"
#include "hipan/eval/evaluation.h"
#include "hipan/world/family.h"

namespace hipan::bench {

namespace {

void run_oracle(benchmark::State& state, bool physics) {
  const ThreadLimit one(1);
  const EvalConfig config = EvalConfig::load_default();
  auto w = NavWorld::build("complex-2", load_family("complex-2").benchmark_seed, 1, config.planner());
  if (physics) w->ensure_physics(config.physics);
  const NavTask& task = w->tasks.tasks.front();
  NavContext ctx;
  ctx.planner = w->planner.get();
  ctx.nominal = w->planner->shape().nominal();
  ctx.posture_table = &config.response.posture;
  double simulated = 0;
  for (auto _ : state) {
    auto nav = make_navigator("oracle", ctx);
    std::unique_ptr<NavTier> tier;
    if (physics) tier = std::make_unique<PhysicsTier>(*w->physics);
    else tier = std::make_unique<BodyTier>(*w->body, config.response, config.body);
    simulated += run_episode(*w, *nav, *tier, task, 0, config).time_s;
  }
  // simulated seconds per wall second
  state.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

void BM_OracleEpisodeBodyTier(benchmark::State& state) { run_oracle(state, false); }
BENCHMARK(BM_OracleEpisodeBodyTier)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_OracleEpisodePhysicsTier(benchmark::State& state) { run_oracle(state, true); }
BENCHMARK(BM_OracleEpisodePhysicsTier)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

}  // namespace hipan::bench

BENCHMARK_MAIN();
