// google benchmark: the gradient all-reduce of data-parallel training (issue #47) between two ranks
// on the loopback, each with its own c10d/Gloo group; the second rank answers from a thread.
#include <benchmark/benchmark.h>

#include <thread>

#include "hipan/rl/data_parallel.h"
#include "hipan/rl/distributed.h"

namespace {

hipan::ProcessGroup* group(int rank, int port) {
  hipan::LaunchEnv e;
  e.world_size = 2, e.rank = rank, e.master_port = port, e.timeout_s = 60;
  return new hipan::ProcessGroup(e);  // left alive: a group's teardown may wait on its peer
}

void BM_GradientAllReduce(benchmark::State& state) {
  if (!hipan::distributed_available()) {
    state.SkipWithError("built without libgloo-dev");
    return;
  }
  const int64_t n = state.range(0);
  const int port = hipan::free_loopback_port();
  // rank 1 mirrors every all-reduce until the kl it receives says stop
  std::thread peer([&] {
    hipan::ProcessGroup* g = group(1, port);
    auto w = torch::zeros({n}, torch::requires_grad());
    w.mutable_grad() = torch::ones({n});
    for (;;) {
      double kl = 0;
      hipan::average_gradients(g, {w}, true, kl);
      if (kl > 1e5) break;
    }
  });
  hipan::ProcessGroup* g = group(0, port);
  auto w = torch::zeros({n}, torch::requires_grad());
  w.mutable_grad() = torch::ones({n});
  for (auto _ : state) {
    double kl = 0;
    hipan::average_gradients(g, {w}, true, kl);
  }
  double stop = 1e7;
  hipan::average_gradients(g, {w}, true, stop);
  peer.join();
  state.SetBytesProcessed(state.iterations() * n * static_cast<int64_t>(sizeof(float)));
}
BENCHMARK(BM_GradientAllReduce)->Arg(1 << 16)->Arg(1 << 18)->Arg(1 << 20)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
