// google benchmark: the high-level teacher's task, one 10 hz step and one
// observation (the teacher's local maps) of 64 robots on a training world.
#include <benchmark/benchmark.h>

#include "hipan/core/config.h"
#include "hipan/tasks/navigation.h"
#include "hipan/world/family.h"

namespace {

hipan::NavigationEnv& env() {
  static hipan::NavigationEnv e = [] {
    const auto reader = hipan::ConfigReader::load(hipan::config_dir() / "train" / "navigation-teacher.yaml");
    hipan::NavigationConfig c = hipan::NavigationConfig::from_config(reader.child("env"));
    c.world_seeds = {11};  // one of the six training worlds
    return hipan::NavigationEnv(c, 64, 1);
  }();
  return e;
}

void BM_NavigationStep(benchmark::State& state) {
  std::vector<float> act(64 * 5, 0.1f);
  hipan::StepResult res;
  for (auto _ : state) env().step(act.data(), res);
  state.SetItemsProcessed(state.iterations() * 64);
}
BENCHMARK(BM_NavigationStep)->Unit(benchmark::kMicrosecond);

void BM_NavigationObserve(benchmark::State& state) {
  const int d = env().obs_layout().size();
  std::vector<float> obs(64 * d), crit(64 * d);
  for (auto _ : state) env().observe(obs.data(), crit.data());
  state.SetItemsProcessed(state.iterations() * 64);
}
BENCHMARK(BM_NavigationObserve)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
