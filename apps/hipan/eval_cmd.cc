// hipan eval nav | hipan eval compare
#include <fmt/format.h>

#include <atomic>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "hipan/core/config.h"
#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/core/parallel.h"
#include "hipan/core/progress.h"
#include "hipan/eval/evaluation.h"
#include "hipan/nav/hipan_student.h"
#include "hipan/nav/hipan_teacher.h"
#include "hipan/world/family.h"
#include "hipan/world/tasks.h"
#include "hipan/world/world_io.h"

namespace hipan::cli {

namespace {

struct NavArgs {
  std::string from;  // an earlier evaluation to run again (its summary.json)
  std::string method, family{"all"}, tier{"body"}, out, world_file, tasks_file, policy, dr{"none"}, low_level;
  bool pushes{false}, record_joints{false};
  int seeds{0}, tasks_per_band{100}, worlds{1}, task{-1};  // seeds 0: 10 for --family all, else 1
  int64_t seed{0};
  bool json{false};
};

const std::vector<std::string>& benchmark_families() {
  static const std::vector<std::string> f{"corridor", "room", "complex-1", "complex-2"};
  return f;
}

// the files an evaluation read besides its configs (which summary.json's `inputs` holds whole):
// path -> digest, so that a re-run can tell whether they are still what ran
nlohmann::json read_files_digests(const std::vector<std::string>& paths) {
  nlohmann::json d = nlohmann::json::object();
  for (const std::string& p : paths) {
    if (!p.empty()) d[p] = file_digest(p);
  }
  return d;
}

// `eval nav --from DIR`: the arguments of the evaluation in DIR, and its config files as it read
// them (issue #23: re-running a run from its record reproduces it)
NavArgs args_from_record(const NavArgs& given) {
  const std::filesystem::path summary = std::filesystem::path(given.from) / "summary.json";
  if (!std::filesystem::exists(summary)) {
    throw UsageError(fmt::format("--from: {} is not an evaluation (no summary.json)", given.from));
  }
  const nlohmann::json j = read_json(summary);
  if (!j.contains("run") || !j["run"].is_object() || !j.contains("inputs") || !j["inputs"].is_object()) {
    throw Error(fmt::format("{}: no 'run' and 'inputs' record (written before evaluations recorded them)", summary.string()));
  }
  const nlohmann::json& run = j["run"];
  NavArgs a;
  try {
    a.method = run.at("method").get<std::string>();
    const auto families = run.at("families").get<std::vector<std::string>>();
    if (families == benchmark_families()) {
      a.family = "all";
    } else if (families.size() == 1) {
      a.family = families[0];
    } else {
      throw Error(fmt::format("{}: field 'run.families': expected the four benchmark families or one", summary.string()));
    }
    a.tier = run.at("tier").get<std::string>();
    a.seeds = run.at("seeds").get<int>();
    a.seed = run.at("seed").get<int64_t>();
    a.tasks_per_band = run.at("tasks_per_band").get<int>();
    a.worlds = run.at("worlds").get<int>();
    a.task = run.at("task").get<int>();
    a.world_file = run.at("world_file").get<std::string>();
    a.tasks_file = run.at("tasks_file").get<std::string>();
    // the policy the run loaded, as it named it; "" where the method takes none
    if (a.method == "hipan" || a.method == "hipan-teacher") a.policy = run.at("policy").get<std::string>();
    a.low_level = run.at("low_level").get<std::string>();
    a.dr = run.at("dr").get<std::string>();
    a.pushes = run.at("pushes").get<bool>();
    a.record_joints = run.at("record_joints").get<bool>();
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("{}: the 'run' record is incomplete or malformed ({})", summary.string(), e.what()));
  }
  // the other files it read must be what it read
  if (run.contains("files") && run["files"].is_object()) {
    for (const auto& [path, digest] : run["files"].items()) {
      if (!std::filesystem::exists(path) || file_digest(path) != digest.get<std::string>()) {
        throw Error(fmt::format("--from: {} has changed since the evaluation in {} read it (or is gone); the re-run "
                                "would not be the same",
                                path, given.from));
      }
    }
  }
  std::vector<std::pair<std::string, std::string>> inputs;
  for (const auto& [path, text] : j["inputs"].items()) inputs.emplace_back(path, text.get<std::string>());
  ConfigReader::replay_inputs(inputs);
  a.out = given.out;
  a.json = given.json;
  return a;
}

void run_eval_nav(NavArgs a) {
  if (!a.from.empty()) a = args_from_record(a);
  if (a.method.empty()) throw UsageError("eval nav: --method is required (or --from an earlier evaluation)");
  // the paper's protocol for a whole benchmark: 10 run seeds, mean ± std (SPEC §7, issue #24)
  if (a.seeds == 0) a.seeds = a.family == "all" ? 10 : 1;
  const auto names = navigator_names();
  if (std::find(names.begin(), names.end(), a.method) == names.end()) {
    throw UsageError(fmt::format("--method: unknown method '{}' (known: {})", a.method, fmt::join(names, ", ")));
  }
  const auto& tiers = tier_names();
  if (std::find(tiers.begin(), tiers.end(), a.tier) == tiers.end()) {
    throw UsageError(fmt::format("--tier: unknown tier '{}' (known: {})", a.tier, fmt::join(tiers, ", ")));
  }
  check_dr(a.dr);
  if (a.tier == "body" && (a.dr != "none" || a.pushes || !a.low_level.empty() || a.record_joints)) {
    throw UsageError("--dr, --pushes, --low-level and --record-joints set the physics tier (add --tier physics)");
  }
  std::vector<std::string> families;
  if (a.family == "all") {
    families = benchmark_families();
  } else {
    const auto known = list_families();
    if (std::find(known.begin(), known.end(), a.family) == known.end()) {
      throw UsageError(fmt::format("--family: unknown family '{}' (known: all, {})", a.family, fmt::join(known, ", ")));
    }
    families = {a.family};
  }
  // a learned method's weights: loaded (and checked) once, shared read-only by every episode
  std::shared_ptr<const PolicyFile> policy;
  std::filesystem::path policy_path;  // the file loaded (recorded in summary.json)
  if (a.method == "hipan-teacher") {
    policy_path = a.policy.empty() ? default_teacher_policy() : std::filesystem::path(a.policy);
    policy = load_teacher_policy(policy_path);
  } else if (a.method == "hipan") {
    policy_path = a.policy.empty() ? default_student_policy() : std::filesystem::path(a.policy);
    policy = load_student_policy(policy_path);
  } else if (!a.policy.empty()) {
    throw UsageError(fmt::format("--policy: method '{}' takes no policy file", a.method));
  }
  EvalConfig config = EvalConfig::load_default();
  config.tier = a.tier;
  config.physics.dr = a.dr;
  config.physics.pushes = a.pushes;
  config.record_joints = config.record_joints || a.record_joints;
  if (!a.low_level.empty()) {
    // a student given by hand: its motion estimator beside it, if there is one
    const PhysicsTierConfig given = PhysicsTierConfig::for_low_level(a.low_level);
    config.physics.policy = given.policy, config.physics.motion = given.motion;
  }
  // the low level is checked before anything is written
  if (a.tier == "physics") (void)LowLevelController::load(1, config.physics.policy.string(), config.physics.motion.string());
  require_evaluation_output(a.out);
  // the worlds: the family's benchmark world, then further instances by seed
  std::vector<std::unique_ptr<NavWorld>> worlds;
  if (!a.world_file.empty() || !a.tasks_file.empty()) {
    if (a.world_file.empty() || a.tasks_file.empty()) throw UsageError("--world and --tasks go together");
    worlds.push_back(NavWorld::from(load_world(a.world_file), load_tasks(a.tasks_file), config.planner()));
  } else {
    for (const auto& f : families) {
      const FamilyConfig fc = load_family(f);
      for (int w = 0; w < a.worlds; ++w) {
        worlds.push_back(NavWorld::build(f, fc.benchmark_seed + static_cast<uint64_t>(w), a.tasks_per_band, config.planner()));
      }
    }
  }
  if (a.task >= 0) {
    for (auto& w : worlds) {
      std::vector<NavTask> one;
      for (const NavTask& t : w->tasks.tasks) {
        if (t.id == a.task) one.push_back(t);
      }
      if (one.empty()) throw UsageError(fmt::format("--task: no task {} in {}'s tasks", a.task, w->family));
      w->tasks.tasks = one;
    }
  }
  struct Job {
    const NavWorld* world;
    const NavTask* task;
    uint64_t run_seed;
  };
  std::vector<Job> jobs;
  for (auto& w : worlds) {
    NavContext probe;
    probe.planner = w->planner.get();
    probe.policy = policy;
    if (make_navigator(a.method, probe)->needs().depth) w->ensure_renderer(config.camera);
    if (a.tier == "physics") w->ensure_physics(config.physics);
    for (int s = 0; s < a.seeds; ++s) {
      for (const NavTask& t : w->tasks.tasks) jobs.push_back({w.get(), &t, static_cast<uint64_t>(a.seed + s)});
    }
  }
  std::vector<EpisodeRecord> records(jobs.size());
  Progress line(fmt::format("eval {} ({}, {} tier)", a.method, a.family, a.tier), static_cast<int64_t>(jobs.size()),
                "episodes", a.json);
  std::atomic<int> done{0}, ok{0}, falls{0};
  parallel_for(static_cast<int64_t>(jobs.size()), [&](int64_t i) {
    const Job& j = jobs[i];
    NavContext ctx;
    ctx.planner = j.world->planner.get();
    ctx.nominal = j.world->planner->shape().nominal();
    ctx.camera = config.camera;
    ctx.policy = policy;
    ctx.posture_table = &config.response.posture;
    auto nav = make_navigator(a.method, ctx);
    records[i] = run_episode(*j.world, *nav, *j.task, j.run_seed, config);
    const int d = ++done, s = ok += records[i].success, f = falls += records[i].fell;
    line.advance(1, fmt::format("SR {:.1f} %, falls {:.1f} %", 100.0 * s / d, 100.0 * f / d));
  });
  line.finish();
  // what ran, resolved: re-running this command on these inputs gives the same episodes
  const nlohmann::json run{
      {"command", "eval nav"},
      {"method", a.method},
      {"families", families},
      {"tier", a.tier},
      {"seeds", a.seeds},
      {"seed", a.seed},
      {"tasks_per_band", a.tasks_per_band},
      {"worlds", a.worlds},
      {"task", a.task},
      {"world_file", a.world_file},
      {"tasks_file", a.tasks_file},
      {"policy", policy_path.string()},
      {"low_level", a.tier == "physics" ? config.physics.policy.string() : ""},
      {"dr", a.dr},
      {"pushes", a.pushes},
      {"record_joints", config.record_joints},
      {"files", read_files_digests({a.world_file, a.tasks_file, policy_path.string(),
                                    a.tier == "physics" ? config.physics.policy.string() : "",
                                    a.tier == "physics" ? config.physics.motion.string() : ""})}};
  write_evaluation(records, a.out, config.response.source, run);
  const auto sums = summarize(records);
  if (a.json) {
    std::cout << read_json(std::filesystem::path(a.out) / "summary.json").dump() << "\n";
  } else {
    std::cout << summary_table(sums);
    if (a.tier == "body") {
      std::cout << fmt::format("{} episodes in {} (body tier, response model: {})\n", records.size(), a.out,
                               config.response.source);
    } else {
      std::cout << fmt::format("{} episodes in {} (physics tier, low level: {}, randomisation: {}{})\n", records.size(),
                               a.out, config.physics.policy.string(), a.dr, a.pushes ? ", pushes" : "");
    }
  }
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
  CLI::App* nav = eval->add_subcommand("nav", "the navigation benchmark: SR, SPL and collisions (SPEC §7)");
  auto* method = nav->add_option("--method", na->method, "navigator: " + fmt::format("{}", fmt::join(navigator_names(), ", ")));
  nav->add_option("--family", na->family, "corridor, room, complex-1, complex-2 or all (default all)");
  nav->add_option("--seeds", na->seeds, "run seeds, in parallel (mean and std over them, SPEC §7; default 10 with --family all, else 1)")->check(CLI::PositiveNumber);
  nav->add_option("--seed", na->seed, "the first run seed")->check(CLI::NonNegativeNumber);
  nav->add_option("--tasks-per-band", na->tasks_per_band, "tasks per distance band (default 100, SPEC §2)")
      ->check(CLI::PositiveNumber);
  nav->add_option("--worlds", na->worlds, "world instances per family (the benchmark seed, then the next ones)")
      ->check(CLI::PositiveNumber);
  nav->add_option("--task", na->task, "only this task id (of each world's set)")->check(CLI::NonNegativeNumber);
  nav->add_option("--tier", na->tier, "dynamics tier: body (default) or physics (mujoco with the low-level student)");
  nav->add_option("--dr", na->dr, "physics tier: domain randomisation preset none (default), train or test");
  nav->add_flag("--pushes", na->pushes, "physics tier: the preset's pushes (off by default)");
  nav->add_flag("--record-joints", na->record_joints,
                "physics tier: every step's pitch and joint positions in trajectories/ (for hipan view's legs)");
  nav->add_option("--low-level", na->low_level,
                  "physics tier: the low-level student (default models/lowlevel/student.safetensors)");
  nav->add_option("--policy", na->policy,
                  "a learned method's policy file (hipan: default models/highlevel/student.safetensors; hipan-teacher: "
                  "models/highlevel/teacher.safetensors)");
  nav->add_option("--world", na->world_file, "evaluate on this world file instead (with --tasks)");
  nav->add_option("--tasks", na->tasks_file, "the tasks file of --world");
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
