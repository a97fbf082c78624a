// the navigation benchmark as one call (SPEC §7): a method by name from the
// navigator registry, the families' benchmark worlds (or a given world and
// tasks), the job list (world x run seed x task), the episodes in parallel on
// a tier, and the record: episodes.csv, summary.json (with the resolved spec
// and every input), table.md. `hipan eval nav` parses its flags into a
// BenchmarkSpec and calls run_benchmark.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hipan/eval/evaluation.h"

namespace hipan {

/// Corridor, Room, Complex-1, Complex-2 (SPEC §2), in Table I's order.
const std::vector<std::string>& benchmark_families();

/// What one benchmark run is; its fields are listed once (visit), for the flags' values, the
/// record in summary.json (`run`) and `--from`'s re-run alike.
struct BenchmarkSpec {
  std::string method;
  std::vector<std::string> families = benchmark_families();
  std::string tier{"body"};
  int seeds{1};                   // run seeds, from `seed` on (SPEC §7: mean and std over them)
  int64_t seed{0};
  int tasks_per_band{100};        // the first ones of each band of the benchmark set (SPEC §2: 100)
  int worlds{1};                  // world instances per family: the benchmark seed, then the next ones
  int task{-1};                   // only this task id (of each world's set); -1: all
  std::string world_file, tasks_file;  // a given world and its tasks, instead of the families'
  std::string policy;             // a learned method's file; empty: its shipped one
  std::string low_level;          // physics tier: the low-level student; empty: the shipped one
  std::string dr{"none"};         // physics tier: the randomisation preset
  bool pushes{false};             // physics tier: the preset's pushes
  bool record_joints{false};      // physics tier: every step's pitch and joints in trajectories/
  double guide_every{0};          // issue #44's diagnostic: privileged sub-goals every D m (0: the goal only)
  double guide_radius{1.0};       // m: the next sub-goal is taken within this of the current one
  // the settings' files (EvalFiles); empty: the defaults (configs/nav/eval.yaml, configs/sense.yaml,
  // models/lowlevel/response.yaml, configs/nav/navigators.yaml); the record names what was read
  std::string eval_file, sense_file, response_file, navigators_file;

  template <class Self, class V>
  static void visit(Self& s, V& v) {
    v("method", s.method), v("families", s.families), v("tier", s.tier), v("seeds", s.seeds), v("seed", s.seed);
    v("tasks_per_band", s.tasks_per_band), v("worlds", s.worlds), v("task", s.task);
    v("world_file", s.world_file), v("tasks_file", s.tasks_file), v("policy", s.policy);
    v("low_level", s.low_level), v("dr", s.dr), v("pushes", s.pushes), v("record_joints", s.record_joints);
    v("guide_every", s.guide_every), v("guide_radius", s.guide_radius);
    v("eval_file", s.eval_file), v("sense_file", s.sense_file), v("response_file", s.response_file);
    v("navigators_file", s.navigators_file);
  }
  /// Refuses an unknown method, tier or family and physics-tier options on the body tier (UsageError).
  void validate() const;
  /// `eval nav --from DIR`: the spec an earlier evaluation recorded, with its config files replayed
  /// as it read them (ConfigReader::replay_inputs); refused if a file it read besides them changed.
  static BenchmarkSpec from_record(const std::filesystem::path& dir);
};

/// A finished benchmark: its episodes, the configuration they ran under, and the record.
struct BenchmarkResult {
  std::vector<EpisodeRecord> episodes;
  EvalConfig config;
  nlohmann::json run;  // the resolved spec, the command, the files read besides the configs
};

/// How the ranks of a sharded benchmark meet (issue #47). The job list is the one-process run's;
/// rank r of n runs its jobs r, r + n, r + 2n, ..., and rank 0 gathers every rank's episodes into
/// the one folder, byte for byte the one-process run's. apps/ implements it over the process group.
struct BenchmarkRanks {
  int rank{0}, size{1};
  std::function<void()> beat;                        // after each of this rank's episodes: it lives
  std::function<void(const std::string&)> send;      // rank > 0: its episodes (encode_episodes) to rank 0
  std::function<std::string(int rank)> receive;      // rank 0: rank r's, waiting while it lives
};

/// Runs `spec`; checks the method's policy and the low level, and the output folder `out` (when
/// given), before any episode runs. quiet: the progress line as json, as --json wants it. With
/// `ranks`, this rank's share of the jobs only (the others' records stay empty).
BenchmarkResult run_benchmark(const BenchmarkSpec& spec, const std::filesystem::path& out = {}, bool quiet = false,
                              const BenchmarkRanks* ranks = nullptr);

/// run_benchmark, then its folder written into `out` (write_evaluation), then the table (or
/// summary.json with `json`) on stdout: `hipan eval nav`. With `ranks`, each rank's share, gathered
/// by rank 0, which alone writes and prints.
void run_benchmark_into(const BenchmarkSpec& spec, const std::filesystem::path& out, bool json,
                        const BenchmarkRanks* ranks = nullptr);

/// The episodes at `indices` of `records` as bytes (exact: every field, the trajectories whole),
/// and back into their slots of `records` (Error on malformed bytes).
std::string encode_episodes(const std::vector<EpisodeRecord>& records, const std::vector<int64_t>& indices);
void decode_episodes(const std::string& bytes, std::vector<EpisodeRecord>& records);

}  // namespace hipan
