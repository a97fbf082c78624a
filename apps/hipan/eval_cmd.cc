// hipan eval nav | hipan eval compare | hipan eval knock-hazard | hipan eval episode
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <thread>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/body/response.h"
#include "hipan/eval/benchmark.h"
#include "hipan/eval/diagnostics.h"
#include "hipan/rl/distributed.h"

namespace hipan::cli {

namespace {

// eval nav's flags: the spec's fields, and how they arrive (a family name or all, the seeds' default)
struct NavArgs {
  BenchmarkSpec spec;
  std::string from, family{"all"}, out;
  int seeds{0};  // 0: 10 for --family all (SPEC §7, issue #24), else 1
  bool json{false};
};

void run_eval_nav(NavArgs a) {
  BenchmarkSpec spec = a.spec;
  if (!a.from.empty()) {
    spec = BenchmarkSpec::from_record(a.from);
  } else {
    spec.families = a.family == "all" ? benchmark_families() : std::vector<std::string>{a.family};
    spec.seeds = a.seeds > 0 ? a.seeds : a.family == "all" ? 10 : 1;
  }
  ProcessGroup* group = process_group();
  if (group == nullptr) return run_benchmark_into(spec, a.out, a.json);
  // ranks (issue #47): each runs its share of the jobs, rank 0 gathers them through the store. A
  // rank is alive while its heartbeat (one count an episode) moves; one silent for the timeout
  // without its episodes has stopped
  BenchmarkRanks ranks;
  ranks.rank = group->rank(), ranks.size = group->size();
  const std::string beat = fmt::format("hipan/eval/beat/{}", group->rank());
  ranks.beat = [group, beat] { group->add(beat, 1); };
  ranks.send = [group](const std::string& bytes) {
    group->publish(fmt::format("hipan/eval/episodes/{}", group->rank()), bytes);
  };
  ranks.receive = [group](int r) {
    const std::string key = fmt::format("hipan/eval/episodes/{}", r), beat = fmt::format("hipan/eval/beat/{}", r);
    int64_t last = -1;
    auto since = std::chrono::steady_clock::now();
    while (!group->has(key)) {
      const int64_t now = group->add(beat, 0);
      if (now != last) last = now, since = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count() > group->env().timeout_s) {
        throw Error(fmt::format("rank 0 of {}: rank {} sent neither an episode nor its results for "
                                "HIPAN_DIST_TIMEOUT={} s (after {} episodes): it stopped",
                                group->size(), r, group->env().timeout_s, std::max<int64_t>(0, last)));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    return group->fetch(key);
  };
  run_benchmark_into(spec, a.out, a.json, &ranks);
}

void run_compare(const std::vector<std::string>& dirs, const std::string& out) {
  if (dirs.size() < 1) throw UsageError("eval compare: give one or more run directories");
  require_writable_output(std::filesystem::path(out) / "table.md");
  std::vector<EpisodeRecord> all;
  for (const auto& d : dirs) {
    auto e = read_episodes(d);
    all.insert(all.end(), e.begin(), e.end());
  }
  const auto sums = summarize(all);
  const std::string table = summary_table(sums);
  std::filesystem::create_directories(out);
  write_file_atomic(std::filesystem::path(out) / "table.md", table);
  std::string csv = "method,family,episodes,seeds,sr_mean,sr_std,spl_mean,spl_std,collisions_mean\n";
  for (const auto& s : sums) {
    csv += fmt::format("{},{},{},{},{:.2f},{:.2f},{:.2f},{:.2f},{:.3f}\n", s.method, s.family, s.episodes, s.seeds,
                       s.sr_mean, s.sr_std, s.spl_mean, s.spl_std, s.collisions_mean);
  }
  write_file_atomic(std::filesystem::path(out) / "table.csv", csv);
  std::cout << table;
}

struct KnockArgs {
  std::vector<std::string> dirs;
  std::string into, out;
  std::vector<double> speeds{0.0, 0.15, 0.3, 0.5}, heights{0.0, 0.22, 0.27};
  double window{1.0};
  int min_collisions{20};
};

// the physics tier's chance that a collision ends in a fall, by approach speed and height (issue #45)
void run_knock_hazard(const KnockArgs& a) {
  std::vector<EpisodeRecord> all;
  for (const auto& d : a.dirs) {
    auto e = read_episodes(d);
    all.insert(all.end(), e.begin(), e.end());
  }
  KnockHazard grid;
  grid.speeds = a.speeds, grid.heights = a.heights, grid.window = a.window;
  for (const auto* edges : {&a.speeds, &a.heights}) {
    if (edges->empty() || edges->front() != 0.0 || !std::is_sorted(edges->begin(), edges->end()) ||
        std::adjacent_find(edges->begin(), edges->end()) != edges->end()) {
      throw UsageError("--speeds, --heights: increasing lower edges from 0 (e.g. 0,0.15,0.3,0.5)");
    }
  }
  grid.source = fmt::format("hipan eval knock-hazard {}", fmt::join(a.dirs, " "));
  if (!a.into.empty()) require_writable_output(a.into);
  if (!a.out.empty()) require_writable_output(std::filesystem::path(a.out) / "knock.md");
  const KnockHazard k = measure_knock_hazard(all, grid, a.min_collisions);
  int collisions = 0;
  for (int n : k.collisions) collisions += n;
  const std::string md = fmt::format(
      "A collision's chance of a fall within {:.1f} s, physics tier, by its approach (share (collisions); a cell "
      "with fewer than {} takes its row's, or the table's): {} collisions\n\n{}",
      k.window, a.min_collisions, collisions, knock_hazard_table(k));
  if (!a.out.empty()) {
    std::filesystem::create_directories(a.out);
    write_file_atomic(std::filesystem::path(a.out) / "knock.md", md);
  }
  if (!a.into.empty()) {
    ResponseModel m = ResponseModel::load(a.into);
    m.knock = k;
    m.save(a.into);
  }
  std::cout << md;
}

void run_episode_lines(const std::vector<std::string>& dirs, const std::string& family, int task, int seed) {
  for (const auto& d : dirs) {
    int found = 0;
    for (const EpisodeRecord& e : read_episodes(d)) {
      if (e.task_id != task || (!family.empty() && e.family != family) || (seed >= 0 && e.run_seed != uint64_t(seed))) {
        continue;
      }
      std::cout << "  " << episode_line(e) << "\n";
      ++found;
    }
    if (found == 0) {
      throw UsageError(fmt::format("eval episode: {} holds no episode of task {}{}{}", d, task,
                                   family.empty() ? "" : " in " + family,
                                   seed >= 0 ? fmt::format(" with run seed {}", seed) : ""));
    }
  }
}

}  // namespace

void add_eval_commands(CLI::App& app, Action& action) {
  CLI::App* eval = app.add_subcommand("eval", "evaluate navigators (and, later, policies)");
  eval->require_subcommand(1);
  auto na = std::make_shared<NavArgs>();
  BenchmarkSpec& sp = na->spec;
  CLI::App* nav = eval->add_subcommand("nav", "the navigation benchmark: SR, SPL and collisions (SPEC §7)");
  auto* method = nav->add_option("--method", sp.method, "navigator: " + fmt::format("{}", fmt::join(navigator_names(), ", ")));
  nav->add_option("--family", na->family, "corridor, room, complex-1, complex-2 or all (default all)");
  nav->add_option("--seeds", na->seeds, "run seeds, in parallel (mean and std over them, SPEC §7; default 10 with --family all, else 1)")->check(CLI::PositiveNumber);
  nav->add_option("--seed", sp.seed, "the first run seed")->check(CLI::NonNegativeNumber);
  nav->add_option("--tasks-per-band", sp.tasks_per_band, "tasks per distance band (default 100, SPEC §2)")
      ->check(CLI::PositiveNumber);
  nav->add_option("--worlds", sp.worlds, "world instances per family (the benchmark seed, then the next ones)")
      ->check(CLI::PositiveNumber);
  nav->add_option("--task", sp.task, "only this task id (of each world's set)")->check(CLI::NonNegativeNumber);
  nav->add_option("--tier", sp.tier, "dynamics tier: body (default) or physics (mujoco with the low-level student)");
  nav->add_option("--dr", sp.dr, "physics tier: domain randomisation preset none (default), train or test");
  nav->add_flag("--pushes", sp.pushes, "physics tier: the preset's pushes (off by default)");
  nav->add_flag("--record-joints", sp.record_joints,
                "physics tier: every step's pitch and joint positions in trajectories/ (for hipan view's legs)");
  nav->add_option("--low-level", sp.low_level,
                  "physics tier: the low-level student (default models/lowlevel/student.safetensors)");
  nav->add_option("--policy", sp.policy,
                  "a learned method's policy file (hipan: default models/highlevel/student.safetensors; hipan-teacher: "
                  "models/highlevel/teacher.safetensors)");
  nav->add_option("--guide-every", sp.guide_every,
                  "a diagnostic: privileged sub-goals every D m along the planner's path (skill against way-finding)");
  nav->add_option("--guide-radius", sp.guide_radius, "m: with --guide-every, the next sub-goal is taken within this (1)");
  nav->add_option("--eval-config", sp.eval_file, "the evaluation's settings (default configs/nav/eval.yaml)");
  nav->add_option("--response", sp.response_file, "the body tier's response model (default models/lowlevel/response.yaml)");
  nav->add_option("--world", sp.world_file, "evaluate on this world file instead (with --tasks)");
  nav->add_option("--tasks", sp.tasks_file, "the tasks file of --world");
  nav->add_option("--out", na->out, "output directory")->required();
  nav->add_flag("--json", na->json, "print summary.json");
  // the record's arguments and config files, and nothing else but where to write
  auto* from = nav->add_option("--from", na->from,
                               "run an earlier evaluation again: its arguments and config files from DIR/summary.json");
  for (CLI::Option* o : nav->get_options()) {
    const std::string n = o->get_name();
    if (o != from && o != method && n != "--out" && n != "--json" && n != "--help") from->excludes(o);
  }
  from->excludes(method);
  nav->callback([na, &action] { action = [na] { run_eval_nav(*na); }; });

  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmp = eval->add_subcommand("compare", "merge evaluation runs into one table (table.md, table.csv)");
  cmp->add_option("dirs", *dirs, "run directories of hipan eval nav")->required();
  cmp->add_option("--out", *out, "output directory")->required();
  cmp->callback([dirs, out, &action] { action = [dirs, out] { run_compare(*dirs, *out); }; });

  auto ka = std::make_shared<KnockArgs>();
  CLI::App* kn = eval->add_subcommand(
      "knock-hazard", "the physics tier's chance that a collision ends in a fall, by approach speed and height, from "
                      "physics-tier evaluations (the body tier's knock hazard)");
  kn->add_option("dirs", ka->dirs, "run directories of hipan eval nav --tier physics")->required();
  kn->add_option("--into", ka->into, "a response file (models/lowlevel/response.yaml) to write the table into");
  kn->add_option("--out", ka->out, "output directory (knock.md)");
  kn->add_option("--speeds", ka->speeds, "the speed cells' lower edges, m/s (default 0,0.15,0.3,0.5)")->delimiter(',');
  kn->add_option("--heights", ka->heights, "the height cells' lower edges, m (default 0,0.22,0.27)")->delimiter(',');
  kn->add_option("--window", ka->window, "s from a collision's onset to a fall it caused (default 1)")
      ->check(CLI::PositiveNumber);
  kn->add_option("--min-collisions", ka->min_collisions, "a cell with fewer takes its row's share (default 20)")
      ->check(CLI::PositiveNumber);
  kn->callback([ka, &action] { action = [ka] { run_knock_hazard(*ka); }; });

  struct EpisodeArgs {
    std::vector<std::string> dirs;
    std::string family;
    int task{0}, seed{-1};
  };
  auto ea = std::make_shared<EpisodeArgs>();
  CLI::App* ep = eval->add_subcommand("episode", "print one task's episodes of evaluation runs, a line each");
  ep->add_option("dirs", ea->dirs, "run directories of hipan eval nav")->required();
  ep->add_option("--task", ea->task, "the task id")->required()->check(CLI::NonNegativeNumber);
  ep->add_option("--family", ea->family, "only this family's episodes");
  ep->add_option("--seed", ea->seed, "only this run seed's episodes")->check(CLI::NonNegativeNumber);
  ep->callback([ea, &action] { action = [ea] { run_episode_lines(ea->dirs, ea->family, ea->task, ea->seed); }; });
  add_locomotion_commands(app, *eval, action);
}

}  // namespace hipan::cli
