// hipan: hierarchical posture-adaptive navigation for quadruped robots.
// exit codes: 0 ok, 1 runtime error, 2 usage error.
#include <cstdio>
#include <sstream>

#include "commands.h"
#include "hipan/core/error.h"
#include "hipan/core/log.h"
#include "hipan/core/parallel.h"
#include "hipan/rl/blas_check.h"

namespace hipan::cli {

Vec2 parse_xy(const std::string& text, const std::string& option) {
  std::istringstream in(text);
  double x = 0, y = 0;
  char comma = 0;
  if (!(in >> x >> comma >> y) || comma != ',' || !in.eof() || !std::isfinite(x) || !std::isfinite(y)) {
    // istringstream leaves eof unset when nothing follows; accept that too
    std::istringstream again(text);
    std::string rest;
    if (!(again >> x >> comma >> y) || comma != ',' || (again >> rest) || !std::isfinite(x) ||
        !std::isfinite(y)) {
      throw UsageError(option + ": expected x,y in metres, got '" + text + "'");
    }
  }
  return {x, y};
}

}  // namespace hipan::cli

int main(int argc, char** argv) {
  using namespace hipan;
  // `hipan sim serve` is the ros program's, its options its own (apps/hipan_ros/sim_serve.cc)
  if (argc >= 3 && std::string(argv[1]) == "sim" && std::string(argv[2]) == "serve") {
    try {
      cli::run_sim_serve(std::vector<std::string>(argv + 3, argv + argc));
    } catch (const Error& e) {
      std::fprintf(stderr, "hipan: error: %s\n", e.what());
      return e.exit_code();
    }
  }
  CLI::App app{"hipan: hierarchical posture-adaptive navigation for quadruped robots"};
  app.require_subcommand(1);
  cli::Globals globals;
  app.add_option("--threads", globals.threads, "worker threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("-v,--verbose", globals.verbosity, "more log output (repeat for debug)");
  cli::Action action;
  cli::add_world_commands(app, action);
  cli::add_plan_commands(app, action);
  cli::add_sense_commands(app, action);
  cli::add_sim_commands(app, action);
  cli::add_train_commands(app, action);
  cli::add_launch_command(app, action);
  cli::add_bench_commands(app, action);
  cli::add_eval_commands(app, action);
  cli::add_figure_commands(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  // the commands that run libtorch's parallel work (training, the benchmarks) want the idle workers
  // of openmp and openblas asleep (hipan/rl/blas_check.h); the rest start once (libtorch loads in
  // ~0.5 s)
  if (app.got_subcommand("train") || app.got_subcommand("bench")) {
    reexec_with_passive_thread_pools(argv);
  }
  init_logging(globals.verbosity);
  ThreadLimit limit(globals.threads);
  try {
    if (action) action();
  } catch (const Error& e) {
    std::fprintf(stderr, "hipan: error: %s\n", e.what());
    return e.exit_code();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hipan: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
