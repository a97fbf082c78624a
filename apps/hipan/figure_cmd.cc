// hipan figure trajectories | hipan figure collisions | hipan view
#include <fmt/format.h>

#include <iostream>
#include <map>
#include <set>

#include "commands.h"
#include "hipan/body/response.h"
#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/plan/planner.h"
#include "hipan/plan/task_sampler.h"
#include "hipan/viz/nav_figures.h"
#include "hipan/viz/replay.h"
#include "hipan/world/world_io.h"
#include "hipan/world/family.h"

namespace hipan::cli {

namespace {

// a benchmark family's world at a seed, as the evaluation builds it (generate_task_world's redraw rule)
World benchmark_world(const std::string& family, uint64_t seed) {
  World world;
  std::unique_ptr<Planner> planner;
  TaskSet tasks;
  generate_task_world(load_family(family), seed, robot_planner_config(), TaskSamplerConfig::benchmark(), seed, world,
                      planner, tasks);
  planner.reset();
  return world;
}

struct FigureArgs {
  std::vector<std::string> dirs;
  std::string out, family, world_file, tasks_file;
  int task{-1};
  int64_t run_seed{-1};
};

// the task to show for a family: one where the first run succeeded and another failed, in the
// farthest band; else the farthest band's first task
int pick_task(const std::vector<std::vector<EpisodeRecord>>& runs, const std::string& family, uint64_t run_seed) {
  std::map<int, std::vector<int>> success;  // task -> per run (1/0, -1 missing)
  std::map<int, double> band;
  for (size_t r = 0; r < runs.size(); ++r) {
    for (const auto& e : runs[r]) {
      if (e.family != family || e.run_seed != run_seed) continue;
      auto& v = success[e.task_id];
      v.resize(runs.size(), -1);
      v[r] = e.success;
      band[e.task_id] = e.band_lo;
    }
  }
  int best = -1;
  double best_score = -1;
  for (const auto& [task, v] : success) {
    int others_failed = 0;
    for (size_t r = 1; r < v.size(); ++r) others_failed += v[r] == 0;
    const double score = band[task] * 10 + (v[0] == 1 ? 5 : 0) + others_failed;
    if (score > best_score) best_score = score, best = task;
  }
  return best;
}

void run_trajectories(const FigureArgs& a) {
  require_writable_output(a.out);
  std::vector<std::vector<EpisodeRecord>> runs;
  for (const auto& d : a.dirs) runs.push_back(read_episodes(d));
  if (runs.empty() || runs[0].empty()) throw UsageError("figure trajectories: the first run has no episodes");
  const uint64_t run_seed = a.run_seed >= 0 ? static_cast<uint64_t>(a.run_seed) : runs[0].front().run_seed;
  std::vector<std::string> families;
  for (const auto& e : runs[0]) {
    if (std::find(families.begin(), families.end(), e.family) == families.end()) families.push_back(e.family);
  }
  std::vector<World> worlds(families.size());
  std::vector<TrajectoryPanel> panels;
  for (size_t f = 0; f < families.size(); ++f) {
    const int task = a.task >= 0 ? a.task : pick_task(runs, families[f], run_seed);
    uint64_t world_seed = 0;
    const EpisodeRecord* ref = nullptr;
    for (const auto& e : runs[0]) {
      if (e.family == families[f] && e.task_id == task && e.run_seed == run_seed) ref = &e, world_seed = e.world_seed;
    }
    if (ref == nullptr) throw UsageError(fmt::format("figure trajectories: task {} is not in {} for {}", task, a.dirs[0], families[f]));
    worlds[f] = benchmark_world(families[f], world_seed);
    TrajectoryPanel p;
    p.world = &worlds[f];
    p.title = fmt::format("{} (world {}), task {}, {} tier: l = {:.1f} m", families[f], world_seed, task, ref->tier,
                          ref->shortest_path_m);
    for (size_t r = 0; r < runs.size(); ++r) {
      for (const auto& e : runs[r]) {
        if (e.family != families[f] || e.task_id != task || e.run_seed != run_seed) continue;
        TrajectoryPanel::Run run;
        run.method = e.method;
        run.success = e.success;
        run.samples = read_trajectory(a.dirs[r], families[f], task, run_seed);
        if (!run.samples.empty()) {
          if (p.runs.empty()) p.start = {run.samples[0].x, run.samples[0].y}, p.start_yaw = run.samples[0].yaw;
          p.runs.push_back(std::move(run));
        }
      }
    }
    // the goal from the benchmark tasks (the trajectories carry only the path)
    const Planner planner(worlds[f], robot_planner_config());
    const TaskSet ts = sample_tasks(planner, TaskSamplerConfig::benchmark(), world_seed);
    for (const auto& t : ts.tasks) {
      if (t.id == task) p.goal = {t.goal.x(), t.goal.y()}, p.start = {t.start.x(), t.start.y()}, p.start_yaw = t.start.z();
    }
    panels.push_back(std::move(p));
  }
  render_trajectories_png(panels, a.out);
  std::cout << "wrote " << a.out << "\n";
}

void run_collisions(const FigureArgs& a) {
  require_writable_output(a.out);
  std::vector<EpisodeRecord> all;
  for (const auto& d : a.dirs) {
    auto e = read_episodes(d);
    all.insert(all.end(), e.begin(), e.end());
  }
  if (all.empty()) throw UsageError("figure collisions: no episodes in the given runs");
  render_collisions_png(all, a.out);
  std::cout << "wrote " << a.out << "\n";
}

void run_view(const FigureArgs& a) {
  if (a.world_file.empty() != a.tasks_file.empty()) throw UsageError("view: --world and --tasks go together");
  std::vector<std::vector<EpisodeRecord>> runs;
  for (const auto& d : a.dirs) {
    runs.push_back(read_episodes(d));
    if (runs.back().empty()) throw UsageError(fmt::format("view: {} has no episodes", d));
    if (!std::filesystem::is_directory(std::filesystem::path(d) / "trajectories")) {
      throw UsageError(fmt::format("view: {} has no trajectories/ (shipped evaluations keep only their tables: "
                                   "run hipan eval nav again to replay one)",
                                   d));
    }
  }
  const std::string family = a.family.empty() ? runs[0].front().family : a.family;
  const uint64_t run_seed = a.run_seed >= 0 ? static_cast<uint64_t>(a.run_seed) : runs[0].front().run_seed;
  const int task = a.task >= 0 ? a.task : pick_task(runs, family, run_seed);
  // every run's episodes of this task: one world for all of them
  ReplayScene scene;
  scene.family = family, scene.run_seed = run_seed, scene.task_id = task;
  std::vector<std::pair<size_t, const EpisodeRecord*>> chosen;
  for (size_t r = 0; r < runs.size(); ++r) {
    const size_t before = chosen.size();
    for (const auto& e : runs[r]) {
      if (e.family == family && e.task_id == task && e.run_seed == run_seed) chosen.emplace_back(r, &e);
    }
    if (chosen.size() == before) {
      throw UsageError(fmt::format("view: task {} of {} (run seed {}) is not in {}", task, family, run_seed, a.dirs[r]));
    }
  }
  scene.world_seed = chosen.front().second->world_seed;
  for (const auto& [r, e] : chosen) {
    if (e->world_seed != scene.world_seed) {
      throw UsageError(fmt::format("view: the methods ran different worlds: {} in {} ran {} world {}, {} ran world {}",
                                   e->method, a.dirs[r], family, e->world_seed, chosen.front().second->method,
                                   scene.world_seed));
    }
  }
  World world;
  TaskSet tasks;
  if (!a.world_file.empty()) {
    world = load_world(a.world_file);
    tasks = load_tasks(a.tasks_file);
  } else {
    world = benchmark_world(family, scene.world_seed);
  }
  const Planner planner(world, robot_planner_config());
  if (a.world_file.empty()) {
    try {
      tasks = sample_tasks(planner, TaskSamplerConfig::benchmark(), scene.world_seed);
    } catch (const Error& e) {
      throw UsageError(fmt::format("view: the benchmark tasks of {} world {} cannot be rebuilt ({}); runs on a world "
                                   "and tasks of their own replay with the evaluation's --world and --tasks",
                                   family, scene.world_seed, e.what()));
    }
  }
  const NavTask* t = nullptr;
  for (const auto& x : tasks.tasks) {
    if (x.id == task) t = &x;
  }
  if (t == nullptr) throw UsageError(fmt::format("view: task {} is not in the world's task set", task));
  scene.world = &world;
  scene.start = t->start;
  scene.goal = {t->goal.x(), t->goal.y()};
  scene.shortest_path_m = t->shortest_path_m;
  const PlannedPath path = planner.shortest_path({t->start.x(), t->start.y()}, scene.goal);
  if (path.found) scene.path = path.points;
  scene.camera = EvalConfig::load_default().camera;
  for (const auto& [r, e] : chosen) {
    ReplayScene::Run run;
    run.method = e->method, run.tier = e->tier, run.outcome = outcome_name(e->outcome());
    run.success = e->success, run.time_s = e->time_s, run.spl = e->spl, run.collisions = e->collisions;
    run.samples = read_trajectory(a.dirs[r], family, task, run_seed, e->method);
    if (run.samples.empty()) {
      throw UsageError(fmt::format("view: {} has no trajectory of task {} for {}", a.dirs[r], task, e->method));
    }
    // a run on a world and tasks of its own (eval nav --world --tasks) replays only with them
    const double off = std::hypot(run.samples[0].x - t->start.x(), run.samples[0].y - t->start.y());
    if (off > 0.5) {
      throw UsageError(fmt::format("view: {}'s run of task {} starts {:.1f} m from the task's start: it ran other "
                                   "tasks (pass the evaluation's --world and --tasks)",
                                   e->method, task, off));
    }
    scene.runs.push_back(std::move(run));
  }
  write_replay(scene, a.out);
  std::cout << fmt::format("wrote {}: {} (world {}), task {}, {} run(s); open {}/index.html from a static server "
                           "(python3 -m http.server -d {})\n",
                           a.out, family, scene.world_seed, task, scene.runs.size(), a.out, a.out);
}

}  // namespace

void add_figure_commands(CLI::App& app, Action& action) {
  CLI::App* fig = app.add_subcommand("figure", "figures of evaluation runs (paper Fig. 5 and Fig. 7)");
  fig->require_subcommand(1);
  auto ta = std::make_shared<FigureArgs>();
  CLI::App* tr = fig->add_subcommand("trajectories", "several methods' paths for one task per family (Fig. 5)");
  tr->add_option("dirs", ta->dirs, "run directories of hipan eval nav (the first picks the task)")->required();
  tr->add_option("--task", ta->task, "task id (default: a far task the first run solved and another did not)");
  tr->add_option("--run-seed", ta->run_seed, "which run seed (default: the first run's first)");
  tr->add_option("--out", ta->out, "png file")->required();
  tr->callback([ta, &action] { action = [ta] { run_trajectories(*ta); }; });
  auto ca = std::make_shared<FigureArgs>();
  CLI::App* co = fig->add_subcommand("collisions", "box plots of collisions per episode (Fig. 7)");
  co->add_option("dirs", ca->dirs, "run directories of hipan eval nav")->required();
  co->add_option("--out", ca->out, "png file")->required();
  co->callback([ca, &action] { action = [ca] { run_collisions(*ca); }; });
  auto va = std::make_shared<FigureArgs>();
  CLI::App* view = app.add_subcommand("view", "a 3D replay of one task in the browser (three.js; works offline)");
  view->add_option("dirs", va->dirs, "run directories of hipan eval nav, one world (each method in its colour)")
      ->required();
  view->add_option("--task", va->task, "task id (default: a far task the first run solved and another did not)")
      ->check(CLI::NonNegativeNumber);
  view->add_option("--family", va->family, "which family's task (default: the first run's first)");
  view->add_option("--run-seed", va->run_seed, "which run seed (default: the first run's first)");
  view->add_option("--world", va->world_file, "the world file the runs were evaluated on (eval nav --world; with --tasks)");
  view->add_option("--tasks", va->tasks_file, "the tasks file of --world");
  view->add_option("--out", va->out, "the viewer folder to write (index.html inside)")->required();
  view->callback([va, &action] { action = [va] { run_view(*va); }; });
}

}  // namespace hipan::cli
