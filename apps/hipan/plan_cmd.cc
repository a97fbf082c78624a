// hipan plan
#include <fmt/format.h>

#include <iostream>

#include "commands.h"
#include "hipan/body/response.h"
#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/plan/planner.h"
#include "hipan/world/tasks.h"
#include "hipan/world/world_io.h"

namespace hipan::cli {

namespace {

struct PlanArgs {
  std::string world, from, to, out, tasks, task{"longest"};
  bool gvd{false};
  double resample{0};
};

// start and goal of a task in a tasks file: an id, or "longest"
std::pair<Vec2, Vec2> task_endpoints(const PlanArgs& a, const World& w) {
  const TaskSet set = load_tasks(a.tasks);
  if (set.world_family != w.family || set.world_seed != w.seed) {
    throw Error(a.tasks + ": the tasks belong to the " + set.world_family + " world, seed " +
                std::to_string(set.world_seed) + ", not to " + a.world);
  }
  if (set.tasks.empty()) throw Error(a.tasks + ": field 'tasks': expected at least one task");
  const NavTask* chosen = nullptr;
  if (a.task == "longest") {
    for (const NavTask& t : set.tasks) {
      if (!chosen || t.shortest_path_m > chosen->shortest_path_m) chosen = &t;
    }
  } else {
    for (const NavTask& t : set.tasks) {
      if (std::to_string(t.id) == a.task) chosen = &t;
    }
    if (!chosen) throw UsageError("--task: no task with id '" + a.task + "' in " + a.tasks);
  }
  return {{chosen->start.x(), chosen->start.y()}, {chosen->goal.x(), chosen->goal.y()}};
}

void run_plan(const PlanArgs& a) {
  const bool by_task = !a.tasks.empty();
  if (by_task == (!a.from.empty() || !a.to.empty()) || (!by_task && (a.from.empty() || a.to.empty()))) {
    throw UsageError("plan: give --from X,Y and --to X,Y, or --tasks FILE with --task ID|longest");
  }
  Vec2 from, to;
  if (!by_task) from = parse_xy(a.from, "--from"), to = parse_xy(a.to, "--to");
  require_writable_output(a.out);
  const World w = load_world(a.world);
  if (by_task) std::tie(from, to) = task_endpoints(a, w);
  const Planner planner(w, robot_planner_config());
  planner.check_endpoint(from, "--from");
  planner.check_endpoint(to, "--to");
  PlannedPath path = a.gvd ? planner.gvd_path(from, to) : planner.shortest_path(from, to);
  if (!path.found) {
    throw Error(fmt::format("{}: no feasible path from ({}, {}) to ({}, {})", a.world, from.x(),
                            from.y(), to.x(), to.y()));
  }
  if (a.resample > 0) {
    // sub-goals every d metres, the way the path-guided curriculum places them
    std::vector<Vec2> pts = resample_path(path.points, a.resample);
    pts.insert(pts.begin(), from);
    path.points = pts;
    path.segments.assign(pts.size() - 1, PathSegment{});
    path.length = PlannedPath::polyline_length(pts);
  }
  save_path(path, a.out);
  int posture = 0;
  for (const auto& s : path.segments) posture += s.needs_posture;
  std::cout << fmt::format("{}: {} path, {:.2f} m, {} points, {} stretches need a posture\n", a.out,
                           a.gvd ? "gvd a*" : "any-angle", path.length, path.points.size(), posture);
}

}  // namespace

void add_plan_commands(CLI::App& app, Action& action) {
  auto* plan = app.add_subcommand("plan", "plan a posture-aware path between two points");
  auto a = std::make_shared<PlanArgs>();
  plan->add_option("world", a->world, "world file")->required();
  plan->add_option("--from", a->from, "start x,y in metres");
  plan->add_option("--to", a->to, "goal x,y in metres");
  plan->add_option("--tasks", a->tasks, "a tasks file, instead of --from and --to");
  plan->add_option("--task", a->task, "with --tasks: a task id, or 'longest'")->default_str("longest");
  plan->add_flag("--gvd", a->gvd, "a* over the generalized voronoi diagram (the curriculum's path)");
  plan->add_option("--resample", a->resample, "resample into points every d metres")
      ->check(CLI::PositiveNumber);
  plan->add_option("--out", a->out, "output path file (json)")->required();
  plan->callback([&action, a] { action = [a] { run_plan(*a); }; });
}

}  // namespace hipan::cli
