#include "hipan/eval/benchmark.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <iostream>

#include "hipan/core/config_visit.h"
#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/core/parallel.h"
#include "hipan/core/progress.h"
#include "hipan/sim/sim_batch.h"
#include "hipan/world/family.h"
#include "hipan/world/world_io.h"

namespace hipan {

namespace fs = std::filesystem;

const std::vector<std::string>& benchmark_families() {
  static const std::vector<std::string> f{"corridor", "room", "complex-1", "complex-2"};
  return f;
}

namespace {

// the files an evaluation read besides its configs (which summary.json's `inputs` holds whole):
// path -> digest, so that a re-run can tell whether they are still what ran
nlohmann::json read_files_digests(const std::vector<std::string>& paths) {
  nlohmann::json d = nlohmann::json::object();
  for (const std::string& p : paths) {
    if (!p.empty()) d[p] = file_digest(p);
  }
  return d;
}

// rank r of n's share of `count` jobs: r, r + n, ... (every job without ranks); interleaved, so each
// rank gets a like mix of bands, families and seeds
std::vector<int64_t> rank_jobs(int64_t count, const BenchmarkRanks* ranks) {
  const int r = ranks != nullptr ? ranks->rank : 0, n = ranks != nullptr ? std::max(1, ranks->size) : 1;
  std::vector<int64_t> out;
  for (int64_t i = r; i < count; i += n) out.push_back(i);
  return out;
}

// the episodes' wire form: fields in order, little-endian as the machine writes them (the ranks of
// one run share an architecture), strings with their length
class Wire {
 public:
  template <class T>
  void put(const T& v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void put(const std::string& s) {
    put(static_cast<uint64_t>(s.size()));
    out_ += s;
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Unwire {
 public:
  explicit Unwire(const std::string& in) : in_(in) {}
  template <class T>
  void get(T& v) {
    need(sizeof v);
    std::memcpy(&v, in_.data() + at_, sizeof v);
    at_ += sizeof v;
  }
  void get(std::string& s) {
    uint64_t n = 0;
    get(n);
    need(n);
    s.assign(in_.data() + at_, n);
    at_ += n;
  }
  bool done() const { return at_ == in_.size(); }

 private:
  void need(size_t n) const {
    if (at_ + n > in_.size()) throw Error("a rank's episodes: truncated bytes (the ranks run different builds?)");
  }
  const std::string& in_;
  size_t at_{0};
};

// one visit of a record's fields, for both directions
template <class F, class R>
void each_field(R& e, F&& f) {
  f(e.method), f(e.family), f(e.tier), f(e.world_seed), f(e.run_seed), f(e.task_id), f(e.band_lo), f(e.band_hi);
  f(e.success), f(e.timeout), f(e.fell), f(e.time_s), f(e.path_length_m), f(e.shortest_path_m), f(e.spl);
  f(e.straight_m), f(e.timeout_kind), f(e.collisions), f(e.fall_cause);
}

template <class F, class S>
void each_sample_field(S& s, F&& f) {
  f(s.t), f(s.x), f(s.y), f(s.yaw), f(s.height), f(s.roll), f(s.collision), f(s.has_joints), f(s.pitch), f(s.joints);
}

}  // namespace

std::string encode_episodes(const std::vector<EpisodeRecord>& records, const std::vector<int64_t>& indices) {
  Wire w;
  w.put(static_cast<uint64_t>(indices.size()));
  for (const int64_t i : indices) {
    const EpisodeRecord& e = records.at(static_cast<size_t>(i));
    w.put(i);
    each_field(e, [&](const auto& v) { w.put(v); });
    w.put(static_cast<uint64_t>(e.collision_log.size()));
    for (const CollisionRecord& c : e.collision_log) w.put(c);
    w.put(static_cast<uint64_t>(e.trajectory.size()));
    for (const TrajectorySample& s : e.trajectory) each_sample_field(s, [&](const auto& v) { w.put(v); });
  }
  return w.take();
}

void decode_episodes(const std::string& bytes, std::vector<EpisodeRecord>& records) {
  Unwire u(bytes);
  uint64_t n = 0;
  u.get(n);
  for (uint64_t k = 0; k < n; ++k) {
    int64_t i = 0;
    u.get(i);
    if (i < 0 || static_cast<size_t>(i) >= records.size()) {
      throw Error(fmt::format("a rank's episodes: job {} is not in this run's {} jobs (the ranks ran different "
                              "specs?)",
                              i, records.size()));
    }
    EpisodeRecord& e = records[static_cast<size_t>(i)];
    each_field(e, [&](auto& v) { u.get(v); });
    uint64_t collisions = 0;
    u.get(collisions);
    if (collisions > bytes.size()) throw Error("a rank's episodes: truncated bytes (the ranks run different builds?)");
    e.collision_log.resize(collisions);
    for (CollisionRecord& c : e.collision_log) u.get(c);
    uint64_t samples = 0;
    u.get(samples);
    e.trajectory.resize(samples);
    for (TrajectorySample& s : e.trajectory) each_sample_field(s, [&](auto& v) { u.get(v); });
  }
  if (!u.done()) throw Error("a rank's episodes: bytes left over (the ranks run different builds?)");
}

void BenchmarkSpec::validate() const {
  if (method.empty()) throw UsageError("eval nav: --method is required (or --from an earlier evaluation)");
  check_navigator_name(method);
  check_tier_name(tier, "--tier");
  const auto known = list_families();
  for (const std::string& f : families) {
    if (std::find(known.begin(), known.end(), f) == known.end()) {
      throw UsageError(fmt::format("--family: unknown family '{}' (known: all, {})", f, fmt::join(known, ", ")));
    }
  }
  if (families.empty()) throw UsageError("--family: no family to evaluate");
  check_dr_preset(dr);
  if (tier == "body" && (dr != "none" || pushes || !low_level.empty() || record_joints)) {
    throw UsageError("--dr, --pushes, --low-level and --record-joints set the physics tier (add --tier physics)");
  }
  if (world_file.empty() != tasks_file.empty()) throw UsageError("--world and --tasks go together");
  if (!(guide_every >= 0) || !(guide_radius > 0)) {
    throw UsageError("--guide-every: metres between sub-goals (0: none), --guide-radius: a positive radius");
  }
}

BenchmarkSpec BenchmarkSpec::from_record(const fs::path& dir) {
  const fs::path summary = dir / "summary.json";
  if (!fs::exists(summary)) {
    throw UsageError(fmt::format("--from: {} is not an evaluation (no summary.json)", dir.string()));
  }
  const nlohmann::json j = read_json(summary);
  if (!j.contains("run") || !j["run"].is_object() || !j.contains("inputs") || !j["inputs"].is_object()) {
    throw Error(fmt::format("{}: no 'run' and 'inputs' record (written before evaluations recorded them)", summary.string()));
  }
  // the record is json, which is yaml: the spec reads it as it reads any config, its fields listed once
  nlohmann::json fields = j["run"];
  fields.erase("command"), fields.erase("files");  // what ran, and the digests checked below
  const ConfigReader run = ConfigReader::parse(fields.dump(), summary.string() + ", field 'run'");
  BenchmarkSpec s;
  s.families.clear();
  read_config(run, s);
  run.check_unknown();
  // the other files it read must be what it read
  if (j["run"].contains("files") && j["run"]["files"].is_object()) {
    for (const auto& [path, digest] : j["run"]["files"].items()) {
      if (!fs::exists(path) || file_digest(path) != digest.get<std::string>()) {
        throw Error(fmt::format("--from: {} has changed since the evaluation in {} read it (or is gone); the re-run "
                                "would not be the same",
                                path, dir.string()));
      }
    }
  }
  std::vector<std::pair<std::string, std::string>> inputs;
  for (const auto& [path, text] : j["inputs"].items()) inputs.emplace_back(path, text.get<std::string>());
  ConfigReader::replay_inputs(inputs);
  return s;
}

BenchmarkResult run_benchmark(const BenchmarkSpec& spec, const fs::path& out, bool quiet, const BenchmarkRanks* ranks) {
  spec.validate();
  BenchmarkResult result;
  // a learned method's weights: loaded (and checked) once, shared read-only by every episode
  fs::path policy_path;  // the file loaded (recorded in summary.json)
  const std::shared_ptr<const PolicyFile> policy = load_navigator_policy(spec.method, spec.policy, &policy_path);
  EvalConfig& config = result.config;
  EvalFiles files = EvalFiles::defaults();
  if (!spec.eval_file.empty()) files.eval = spec.eval_file;
  if (!spec.sense_file.empty()) files.sense = spec.sense_file;
  if (!spec.response_file.empty()) files.response = spec.response_file;
  if (!spec.navigators_file.empty()) files.navigators = spec.navigators_file;
  config = EvalConfig::load(files);
  config.tier = spec.tier;
  config.physics.dr = spec.dr;
  config.physics.pushes = spec.pushes;
  config.record_joints = config.record_joints || spec.record_joints;
  config.guide_every = spec.guide_every, config.guide_radius = spec.guide_radius;
  if (!spec.low_level.empty()) {
    // a student given by hand: its motion estimator beside it, if there is one
    const PhysicsTierConfig given = PhysicsTierConfig::for_low_level(spec.low_level);
    config.physics.policy = given.policy, config.physics.motion = given.motion;
  }
  const bool physics = spec.tier == "physics";
  // the low level is checked before anything is written
  if (physics) (void)LowLevelController::load(1, config.physics.policy.string(), config.physics.motion.string());
  if (!out.empty()) require_evaluation_output(out);
  // the worlds: the family's benchmark world, then further instances by seed
  std::vector<std::unique_ptr<NavWorld>> worlds;
  if (!spec.world_file.empty()) {
    worlds.push_back(NavWorld::from(load_world(spec.world_file), load_tasks(spec.tasks_file), config.planner()));
  } else {
    for (const auto& f : spec.families) {
      const FamilyConfig fc = load_family(f);
      for (int w = 0; w < spec.worlds; ++w) {
        worlds.push_back(NavWorld::build(f, fc.benchmark_seed + static_cast<uint64_t>(w), spec.tasks_per_band,
                                         config.planner()));
      }
    }
  }
  if (spec.task >= 0) {
    for (auto& w : worlds) {
      std::vector<NavTask> one;
      for (const NavTask& t : w->tasks.tasks) {
        if (t.id == spec.task) one.push_back(t);
      }
      if (one.empty()) throw UsageError(fmt::format("--task: no task {} in {}'s tasks", spec.task, w->family));
      w->tasks.tasks = one;
    }
  }
  // the jobs: world x run seed x task, each episode its own stream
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
    probe.navigators_file = config.navigators_file;
    // a learned navigator's depth from the camera it was trained on
    const NavNeeds needs = make_navigator(spec.method, probe)->needs();
    if (needs.depth) w->ensure_renderer(fitted_camera(config.camera, needs));
    if (physics) w->ensure_physics(config.physics);
    for (int s = 0; s < spec.seeds; ++s) {
      for (const NavTask& t : w->tasks.tasks) jobs.push_back({w.get(), &t, static_cast<uint64_t>(spec.seed + s)});
    }
  }
  const std::string family_label = spec.families == benchmark_families() ? "all" : fmt::format("{}", fmt::join(spec.families, ", "));
  std::vector<EpisodeRecord>& records = result.episodes;
  records.resize(jobs.size());
  // this rank's jobs (every one without ranks); each episode's stream is its job's, so a share runs
  // exactly what the one-process run ran for those jobs
  const std::vector<int64_t> mine = rank_jobs(static_cast<int64_t>(jobs.size()), ranks);
  Progress line(fmt::format("eval {} ({}, {} tier){}", spec.method, family_label, spec.tier,
                            ranks != nullptr && ranks->size > 1 ? fmt::format(", rank {} of {}", ranks->rank, ranks->size)
                                                                : ""),
                static_cast<int64_t>(mine.size()), "episodes", quiet);
  std::atomic<int> done{0}, ok{0}, falls{0};
  parallel_for(static_cast<int64_t>(mine.size()), [&](int64_t k) {
    const int64_t i = mine[k];
    const Job& j = jobs[i];
    NavContext ctx;
    ctx.planner = j.world->planner.get();
    ctx.nominal = j.world->planner->shape().nominal();
    ctx.camera = config.camera;
    ctx.policy = policy;
    ctx.posture_table = &config.response.posture;
    ctx.navigators_file = config.navigators_file;
    auto nav = make_navigator(spec.method, ctx);
    records[i] = run_episode(*j.world, *nav, *j.task, j.run_seed, config);
    const int d = ++done, s = ok += records[i].success, f = falls += records[i].fell;
    line.advance(1, fmt::format("SR {:.1f} %, falls {:.1f} %", 100.0 * s / d, 100.0 * f / d));
    if (ranks != nullptr && ranks->beat) ranks->beat();
  });
  line.finish();
  // what ran, resolved: re-running this record on these inputs gives the same episodes
  BenchmarkSpec resolved = spec;
  resolved.policy = policy_path.string();
  resolved.low_level = physics ? config.physics.policy.string() : "";
  resolved.record_joints = config.record_joints;
  resolved.eval_file = files.eval.string(), resolved.sense_file = files.sense.string();
  resolved.response_file = files.response.string(), resolved.navigators_file = files.navigators.string();
  result.run = resolved_config(resolved);
  result.run["command"] = "eval nav";
  result.run["files"] = read_files_digests({spec.world_file, spec.tasks_file, policy_path.string(),
                                           physics ? config.physics.policy.string() : "",
                                           physics ? config.physics.motion.string() : ""});
  return result;
}

void run_benchmark_into(const BenchmarkSpec& spec, const fs::path& out, bool json, const BenchmarkRanks* ranks) {
  const bool sharded = ranks != nullptr && ranks->size > 1;
  const bool writer = !sharded || ranks->rank == 0;
  BenchmarkResult r = run_benchmark(spec, writer ? out : fs::path(), json, sharded ? ranks : nullptr);
  if (sharded) {
    const std::vector<int64_t> mine = rank_jobs(static_cast<int64_t>(r.episodes.size()), ranks);
    if (!writer) {
      ranks->send(encode_episodes(r.episodes, mine));
      std::cerr << fmt::format("rank {} of {}: {} episodes sent to rank 0\n", ranks->rank, ranks->size, mine.size());
      return;
    }
    for (int k = 1; k < ranks->size; ++k) decode_episodes(ranks->receive(k), r.episodes);
  }
  write_evaluation(r.episodes, out, r.config.response.source, r.run);
  if (json) {
    std::cout << read_json(out / "summary.json").dump() << "\n";
    return;
  }
  std::cout << summary_table(summarize(r.episodes)) << "\nSR by l / straight, time-outs by kind:\n"
            << diagnostics_table(r.episodes);
  if (spec.tier == "body") {
    std::cout << fmt::format("{} episodes in {} (body tier, response model: {})\n", r.episodes.size(), out.string(),
                             r.config.response.source);
  } else {
    std::cout << fmt::format("{} episodes in {} (physics tier, low level: {}, randomisation: {}{})\n",
                             r.episodes.size(), out.string(), r.config.physics.policy.string(), spec.dr,
                             spec.pushes ? ", pushes" : "");
  }
}

}  // namespace hipan
