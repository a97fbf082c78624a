// hipan bench NAME [--json]
#include <fmt/format.h>

#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <utility>

#include "commands.h"
#include "hipan/core/progress.h"
#include "workloads.h"

namespace hipan::cli {

namespace {

struct BenchArgs {
  std::string name;
  bool json{false};
  int repeats{9};
  std::string tier;
};

void run_bench(const BenchArgs& a) {
  Progress::set_quiet(true);
  nlohmann::json figures = bench::run_bench(a.name, a.repeats, a.tier);
  // the settings libtorch's parallel work ran under (main.cc: PASSIVE and 4 unless the user chose)
  for (const auto& [key, name] :
       {std::pair{"omp_wait_policy", "OMP_WAIT_POLICY"},
        std::pair{"openblas_thread_timeout", "OPENBLAS_THREAD_TIMEOUT"}}) {
    const char* value = std::getenv(name);
    figures[key] = value != nullptr ? value : "";
  }
  if (a.json) {
    std::cout << figures.dump() << "\n";
    return;
  }
  std::cout << fmt::format("benchmark {} (medians of {} runs)\n", a.name, a.repeats);
  for (const auto& [k, v] : figures.items()) {
    if (v.is_number_float()) std::cout << fmt::format("  {:34s} {:.4g}\n", k, v.get<double>());
    else std::cout << fmt::format("  {:34s} {}\n", k, v.dump());
  }
}

}  // namespace

void add_bench_commands(CLI::App& app, Action& action) {
  auto* bench = app.add_subcommand("bench", "run a named benchmark (world, depth, physics, rl, body, navigation, tier, onboard, distributed)");
  auto a = std::make_shared<BenchArgs>();
  bench->add_option("name", a->name, "benchmark name: world, depth, physics, rl, body, navigation, tier, onboard or distributed")->required();
  bench->add_flag("--json", a->json, "print one json object of the figures");
  bench->add_option("--repeats", a->repeats, "timed runs; the median is reported (default 9)")
      ->check(CLI::PositiveNumber);
  bench->add_option("--tier", a->tier,
                    "navigation: the dynamics tier, body (default) or physics (every robot in mujoco with the "
                    "low-level student)");
  bench->callback([&action, a] { action = [a] { run_bench(*a); }; });
}

}  // namespace hipan::cli
