// the one training loop every trainer runs (rsl_rl's OnPolicyRunner.learn):
// iterations until the count, a stop request or the wall cap; each one a
// collection and an update, timed; the metrics row and the progress line;
// checkpoints every save_interval iterations and every save_minutes of wall
// time, at the end and on a stop. PpoTrainer (ppo) and StudentTrainer
// (dagger) plug into it as algorithms; EpisodeTracker is their shared
// bookkeeping of finished episodes.
#pragma once

#include <atomic>
#include <deque>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "hipan/core/config.h"
#include "hipan/rl/vec_env.h"

namespace hipan {

/// What every training run has, ppo's and dagger's: the task, the batch, the budget, the saves.
struct RunSettings {
  std::string task;
  int num_envs{16};
  int iterations{100};
  uint64_t seed{0};
  int save_interval{50};   // iterations between checkpoints
  double save_minutes{10};  // and at least this often in wall time
  int torch_threads{1};    // libtorch's intra-op threads (the env pool takes the rest)
  double max_wall_hours{1e9};  // the run stops (checkpointed and exported) after this much training wall time
  // > 0: every this many iterations the exported policies are kept as DIR/snapshots/ITER/*.safetensors
  // (a curve of held-out results against samples, issue #44: scripts/eval-heldout on each)
  int snapshot_interval{0};
  std::string source_yaml;  // the fully resolved config, written to DIR/config.yaml

  /// Reads the keys above from the run's yaml (the top level), over the current values.
  void read_run_settings(const ConfigReader& c);
};

/// The wall time of one iteration's two halves.
struct IterationTime {
  double collect_s{0}, learn_s{0};
  double total() const { return collect_s + learn_s; }
};

/// A training algorithm as the loop drives it.
class TrainingAlgorithm {
 public:
  virtual ~TrainingAlgorithm() = default;
  /// The iteration's roll-out (ppo's batch, dagger's labelled samples).
  virtual void collect() = 0;
  /// Its update.
  virtual void learn() = 0;
  /// Advances the counters by the iteration that took `time`, adds and writes its metrics row;
  /// returns the progress line's note.
  virtual std::string close_iteration(const IterationTime& time) = 0;
  /// The checkpoint and the exported policy, atomically.
  virtual void save() = 0;
  virtual int iteration() const = 0;
  virtual double wall_s() const = 0;
  /// The progress line's last words ("return 12.3").
  virtual std::string summary() const = 0;
  /// This process's rank in a distributed run (issue #47): rank 0 alone writes the run's files and
  /// shows the progress line.
  virtual int rank() const { return 0; }
  /// The loop's decisions (stop, save) agreed on by every rank: each true if any rank's is.
  virtual std::vector<bool> agree(const std::vector<bool>& flags) { return flags; }
};

/// Set from a signal handler: the loop checkpoints and returns.
std::atomic<bool>& training_stop_requested();

/// Runs `algorithm` under `settings` (iterations, save cadence, wall cap), writing the resolved
/// config into out/config.yaml first. label: the progress line's ("train pendulum").
void run_training(TrainingAlgorithm& algorithm, const RunSettings& settings, const std::string& label,
                  const std::filesystem::path& out, bool progress);

/// The finished episodes' returns and lengths (the newest `keep`), from the env's step results.
class EpisodeTracker {
 public:
  explicit EpisodeTracker(int num_envs, size_t keep = 100);
  /// Adds a step's rewards; closes the episodes that ended in it.
  void record(const StepResult& step);
  double mean_return() const;
  double mean_length() const;
  /// (return, length) of the finished episodes, oldest first.
  const std::deque<std::pair<float, float>>& finished() const { return finished_; }
  const std::vector<float>& current_returns() const { return return_; }
  const std::vector<float>& current_lengths() const { return length_; }
  /// Restores a checkpoint's bookkeeping; lengths may be empty (older students kept returns only).
  void restore(const std::vector<float>& returns, const std::vector<float>& lengths);
  /// The episodes in flight, when they restart from scratch (an env that does not resume them).
  void restore_current(const std::vector<float>& returns, const std::vector<float>& lengths);
  void clear_current();

 private:
  size_t keep_{100};
  std::deque<std::pair<float, float>> finished_;
  std::vector<float> return_, length_;  // (num_envs) the episodes in flight
};

}  // namespace hipan
