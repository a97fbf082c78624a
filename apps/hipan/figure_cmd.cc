// hipan figure trajectories | hipan figure collisions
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
#include "hipan/world/family.h"

namespace hipan::cli {

namespace {

struct FigureArgs {
  std::vector<std::string> dirs;
  std::string out;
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
    worlds[f] = generate_world(load_family(families[f]), world_seed);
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
    const TaskSet ts = sample_tasks(planner, TaskSamplerConfig{}, world_seed);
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
}

}  // namespace hipan::cli
