// hipan world generate | tasks | render | info
#include <fmt/format.h>

#include <iostream>

#include "commands.h"
#include "hipan/body/response.h"
#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/plan/path.h"
#include "hipan/plan/planner.h"
#include "hipan/plan/task_sampler.h"
#include "hipan/viz/world_render.h"
#include "hipan/world/family.h"
#include "hipan/world/maps.h"
#include "hipan/world/world_io.h"

namespace hipan::cli {

namespace {

struct GenerateArgs {
  std::string family, config, out, size;
  int64_t seed{-1};
  bool benchmark{false};
};

void run_generate(const GenerateArgs& a) {
  if (a.family.empty() == a.config.empty()) {
    throw UsageError("world generate: give exactly one of --family NAME or --config FILE");
  }
  require_writable_output(a.out);
  FamilyConfig f = a.config.empty() ? load_family(a.family) : FamilyConfig::load(a.config);
  if (!a.size.empty()) {
    const Vec2 size = parse_xy(a.size, "--size");
    if (!(size.x() > 0 && size.y() > 0)) throw UsageError("--size: expected two positive numbers x,y");
    const double t = f.tiles.tile_size;
    if (std::abs(size.x() / t - std::round(size.x() / t)) > 1e-9 ||
        std::abs(size.y() / t - std::round(size.y() / t)) > 1e-9) {
      throw UsageError(fmt::format("--size: expected whole multiples of the tile size {} m", t));
    }
    f.size = size;
  }
  if (a.seed < 0 && !a.benchmark) throw UsageError("world generate: give --seed N or --benchmark");
  const uint64_t seed = a.benchmark ? f.benchmark_seed : static_cast<uint64_t>(a.seed);
  // the world that yields the benchmark's tasks (issue #44): a seed whose first obstacle placement
  // cannot fill every band is drawn again (generate_task_world's rule); the file records the draw
  // (a world too small for the longest band is generated as it comes)
  World w;
  const TaskSamplerConfig bands = TaskSamplerConfig::benchmark();
  double longest = 0;
  for (const auto& b : bands.bands) longest = std::max(longest, b[0]);
  if (f.size.norm() < longest) {
    w = generate_world(f, seed);
  } else {
    std::unique_ptr<Planner> planner;
    TaskSet tasks;
    try {
      generate_task_world(f, seed, robot_planner_config(), bands, seed, w, planner, tasks);
    } catch (const Error& e) {
      planner.reset();
      w = generate_world(f, seed);
      std::cerr << fmt::format("note: {}; the first draw is written\n", e.what());
    }
  }
  save_world(w, a.out);
  std::cout << fmt::format("{}: {} world, seed {}{}, {} x {} m, {} boxes\n", a.out, w.family, w.seed,
                           w.attempt > 0 ? fmt::format(" (placement draw {})", w.attempt) : "", w.size.x(), w.size.y(),
                           w.boxes.size());
}

struct TasksArgs {
  std::string world, out;
  int per_band{0};  // 0: configs/nav/tasks.yaml's
  int64_t seed{0};
};

void run_tasks(const TasksArgs& a) {
  require_writable_output(a.out);
  const World w = load_world(a.world);
  const Planner planner(w, robot_planner_config());
  TaskSamplerConfig config = TaskSamplerConfig::benchmark();
  if (a.per_band > 0) config.per_band = a.per_band;
  const TaskSet tasks = sample_tasks(planner, config, static_cast<uint64_t>(a.seed));
  save_tasks(tasks, a.out);
  double mean_ratio = 0;
  for (const NavTask& t : tasks.tasks) {
    mean_ratio += t.shortest_path_m / (t.goal.head<2>() - t.start.head<2>()).norm();
  }
  std::cout << fmt::format("{}: {} tasks ({} per band), mean l / euclidean = {:.3f}\n", a.out,
                           tasks.tasks.size(), config.per_band, mean_ratio / tasks.tasks.size());
}

struct RenderArgs {
  std::string world, tasks, out;
  std::vector<std::string> paths;
  bool gvd{false};
  int size{1000};
};

void run_render(const RenderArgs& a) {
  require_writable_output(a.out);
  const World w = load_world(a.world);
  RenderOptions o;
  o.map_pixels = a.size;
  TaskSet tasks;
  if (!a.tasks.empty()) {
    tasks = load_tasks(a.tasks);
    if (tasks.world_family != w.family || tasks.world_seed != w.seed) {
      throw Error(a.tasks + ": the tasks belong to the " + tasks.world_family + " world, seed " +
                  std::to_string(tasks.world_seed) + ", not to " + a.world);
    }
    o.tasks = &tasks;
  }
  std::vector<PlannedPath> paths;
  for (const auto& p : a.paths) paths.push_back(load_path(p));
  for (const auto& p : paths) o.paths.push_back(&p);
  std::unique_ptr<Planner> planner;
  if (a.gvd) {
    planner = std::make_unique<Planner>(w, robot_planner_config());
    o.gvd = &planner->gvd();
  }
  render_world_png(w, o, a.out);
  std::cout << a.out << "\n";
}

void run_info(const std::string& path) {
  const World w = load_world(path);
  std::map<std::string, int> kinds;
  for (const Box& b : w.boxes) kinds[box_kind_name(b.kind)]++;
  const Planner planner(w, robot_planner_config());
  const Traversability& t = planner.traversability();
  size_t standing = 0, any = 0, posture = 0;
  for (int iy = 0; iy < t.ny; ++iy) {
    for (int ix = 0; ix < t.nx; ++ix) {
      standing += t.standing[iy * t.nx + ix];
      any += t.passable_any(ix, iy);
      bool needs = false;
      for (int k = 0; k < t.headings; ++k) needs |= t.passage[t.index(k, ix, iy)] == Passage::kNeedsPosture;
      posture += needs;
    }
  }
  // how much of the free standing space one connected region holds
  std::map<int, size_t> region;
  for (size_t c = 0; c < t.standing.size(); ++c) {
    if (t.standing[c] && planner.components()[c] >= 0) region[planner.components()[c]]++;
  }
  size_t largest = 0;
  for (const auto& [id, count] : region) largest = std::max(largest, count);
  const double n = static_cast<double>(t.nx) * t.ny;
  std::cout << fmt::format("{}: {} world, seed {}, {} x {} m\n", path, w.family, w.seed, w.size.x(), w.size.y());
  for (const auto& [k, c] : kinds) std::cout << fmt::format("  {:9s} {}\n", k, c);
  std::cout << fmt::format("  free standing {:.1f}% | passable {:.1f}% | posture needed somewhere {:.1f}%\n",
                           100 * standing / n, 100 * any / n, 100 * posture / n);
  std::cout << fmt::format("  the largest connected region holds {:.1f}% of the standing space ({} regions)\n",
                           standing ? 100.0 * largest / standing : 0.0, region.size());
}

}  // namespace

void add_world_commands(CLI::App& app, Action& action) {
  CLI::App* world = app.add_subcommand("world", "generate, inspect and draw worlds");
  world->require_subcommand(1);

  auto* gen = world->add_subcommand("generate", "generate a world of a family (configs/worlds/)");
  auto ga = std::make_shared<GenerateArgs>();
  gen->add_option("--family", ga->family, "family name: train, corridor, room, complex-1, complex-2");
  gen->add_option("--config", ga->config, "a family yaml file instead of a name")->check(CLI::ExistingFile);
  gen->add_option("--seed", ga->seed, "world seed")->check(CLI::NonNegativeNumber);
  gen->add_flag("--benchmark", ga->benchmark, "use the family's fixed benchmark seed");
  gen->add_option("--size", ga->size, "override the size, x,y in metres");
  gen->add_option("--out", ga->out, "output world file (json)")->required();
  gen->callback([&action, ga] { action = [ga] { run_generate(*ga); }; });

  auto* tasks = world->add_subcommand("tasks", "sample start-goal tasks with shortest path lengths");
  auto ta = std::make_shared<TasksArgs>();
  tasks->add_option("world", ta->world, "world file")->required();
  tasks->add_option("--out", ta->out, "output tasks file (json)")->required();
  tasks->add_option("--per-band", ta->per_band, "tasks per distance band (default configs/nav/tasks.yaml's 100)")
      ->check(CLI::PositiveNumber);
  tasks->add_option("--seed", ta->seed, "sampling seed (default 0)")->check(CLI::NonNegativeNumber);
  tasks->callback([&action, ta] { action = [ta] { run_tasks(*ta); }; });

  auto* render = world->add_subcommand("render", "draw a top-down png of a world");
  auto ra = std::make_shared<RenderArgs>();
  render->add_option("world", ra->world, "world file")->required();
  render->add_option("--tasks", ra->tasks, "tasks file to draw");
  render->add_option("--path", ra->paths, "path file(s) to draw");
  render->add_flag("--gvd", ra->gvd, "draw the generalized voronoi diagram");
  render->add_option("--size", ra->size, "map side in pixels (default 1000)")->check(CLI::Range(200, 8000));
  render->add_option("--out", ra->out, "output png")->required();
  render->callback([&action, ra] { action = [ra] { run_render(*ra); }; });

  add_export_mjcf_command(*world, action);

  auto* info = world->add_subcommand("info", "summarise a world: boxes and traversability");
  auto path = std::make_shared<std::string>();
  info->add_option("world", *path, "world file")->required();
  info->callback([&action, path] { action = [path] { run_info(*path); }; });
}

}  // namespace hipan::cli
