// the `distributed` benchmark (issue #47): the gradient all-reduce between two ranks on the
// loopback, and training as 1 rank x 2 threads against 2 ranks x 1 thread (the navigation and the
// locomotion teachers, the same samples an iteration), from the runs' own metrics.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "hipan/core/config.h"
#include "hipan/core/error.h"
#include "hipan/rl/data_parallel.h"
#include "hipan/rl/distributed.h"
#include "workloads.h"

namespace hipan::bench {

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// a column of a metrics.csv, from row `skip` on (the first iterations warm up)
std::vector<double> column(const fs::path& csv, const std::string& name, int skip) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string f; std::getline(hs, f, ',');) header.push_back(f);
  const auto at = std::find(header.begin(), header.end(), name);
  if (at == header.end()) throw Error(fmt::format("bench distributed: {} has no column {}", csv.string(), name));
  const size_t k = static_cast<size_t>(at - header.begin());
  std::vector<double> out;
  for (int row = 0; std::getline(in, line); ++row) {
    if (row < skip) continue;
    std::stringstream s(line);
    std::string f;
    for (size_t i = 0; i <= k && std::getline(s, f, ','); ++i) {
    }
    if (!f.empty()) out.push_back(std::stod(f));
  }
  return out;
}

// one short training run of `config` by this binary, as `ranks` ranks of `threads` threads each,
// the config's envs split over the ranks; its metrics.csv
fs::path train_run(const fs::path& config, int ranks, int threads, int iterations, const fs::path& dir) {
  const ConfigReader c = ConfigReader::load(config);
  const int envs = static_cast<int>(c.get_int("num_envs", 16));
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  const std::string sets = fmt::format(
      "--iterations {} --set num_envs={} --set torch_threads={} --set ppo.update_threads={} --set save_interval=100000",
      iterations, envs / ranks, threads, threads);
  const std::string train = fmt::format("train --config {} --out {} {}", config.string(), dir.string(), sets);
  const std::string self = fs::read_symlink("/proc/self/exe").string();  // this hipan (not the shell's)
  const std::string cmd =
      ranks == 1 ? fmt::format("{} --threads {} {}", self, threads, train)
                 : fmt::format("{} launch --nproc {} --threads-per-rank {} -- {}", self, ranks, threads, train);
  if (std::system((cmd + " > /dev/null 2> " + (dir.string() + ".err")).c_str()) != 0) {
    throw Error(fmt::format("bench distributed: '{}' failed (see {}.err)", cmd, dir.string()));
  }
  return dir / "metrics.csv";
}

}  // namespace

json bench_distributed(int repeats) {
  json out = {{"benchmark", "distributed"}, {"backend", distributed_available() ? "gloo" : "none"}};
  if (!distributed_available()) return out;
  // the all-reduce of a gradient of n floats between two ranks (threads, their own groups, loopback)
  for (const int n : {1 << 16, 1 << 18, 1 << 20}) {
    std::vector<double> times;
    const int port = free_loopback_port();
    std::vector<std::thread> threads;
    for (int r = 0; r < 2; ++r) {
      threads.emplace_back([&, r] {
        LaunchEnv e;
        e.world_size = 2, e.rank = r, e.master_port = port, e.timeout_s = 60;
        auto* group = new ProcessGroup(e);  // left alive: a group's teardown may wait on its peer
        auto w = torch::zeros({n}, torch::requires_grad());
        w.mutable_grad() = torch::ones({n});
        for (int k = 0; k < 3 + repeats * 4; ++k) {
          group->barrier();
          const auto t0 = std::chrono::steady_clock::now();
          double kl = 0;
          average_gradients(group, {w}, true, kl);
          if (r == 0 && k >= 3) times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
      });
    }
    for (auto& t : threads) t.join();
    out[fmt::format("allreduce_ms_{}k_floats", n / 1024)] = 1e3 * median_of(times);
  }
  // training: the same samples an iteration, 1 rank x 2 threads and 2 ranks x 1 thread, alternated
  const fs::path tmp = fs::temp_directory_path() / fmt::format("hipan_bench_distributed_{}", getpid());
  for (const auto& [task, file, iterations] :
       {std::tuple{"navigation", "navigation-teacher.yaml", 12}, std::tuple{"locomotion", "locomotion-teacher.yaml", 12}}) {
    const fs::path config = config_dir() / "train" / file;
    std::vector<double> one, two, comm, update;
    for (int k = 0; k < std::max(1, repeats); ++k) {
      const fs::path a = train_run(config, 1, 2, iterations, tmp / "one");
      const fs::path b = train_run(config, 2, 1, iterations, tmp / "two");
      one.push_back(median_of(column(a, "samples_per_s", 3)));
      two.push_back(median_of(column(b, "samples_per_s", 3)));
      comm.push_back(median_of(column(b, "dist/comm_s", 3)));
      update.push_back(median_of(column(b, "update_s", 3)));
    }
    const double r1 = median_of(one), r2 = median_of(two);
    out[fmt::format("{}_samples_per_s_1x2", task)] = r1;
    out[fmt::format("{}_samples_per_s_2x1", task)] = r2;
    out[fmt::format("{}_ratio_2x1_vs_1x2", task)] = r2 / r1;
    out[fmt::format("{}_comm_s_per_iteration", task)] = median_of(comm);
    out[fmt::format("{}_update_s_per_iteration_2x1", task)] = median_of(update);
  }
  out["ratio_target"] = 0.9;
  fs::remove_all(tmp);
  return out;
}

}  // namespace hipan::bench
