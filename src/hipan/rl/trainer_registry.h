// the trainers by (algorithm, task): `hipan train` reads a run's config, asks
// here for its trainer and drives it (resume, train, report). a new learned
// method registers here, not in the cli. the environment comes from the
// caller's maker (tasks/registry's make_task), so rl/ stays below tasks/.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hipan/core/config.h"
#include "hipan/rl/runner.h"
#include "hipan/rl/vec_env.h"

namespace hipan {

/// The command line's values over the config's: the task, the iterations and the seed (negative:
/// the config's); the recorded config carries the values the run used.
struct RunOverrides {
  std::string task;
  int iterations{-1};
  int64_t seed{-1};
  /// Applies them to `run`, its resolved yaml included.
  void apply(RunSettings& run) const;
};

/// Makes a task's batched environment (tasks/registry.h: make_task).
using EnvMaker = std::function<std::unique_ptr<VecEnv>(const std::string& task, const ConfigReader& env, int num_envs,
                                                       uint64_t seed)>;

/// One training run, owning its environment.
class TrainingRun {
 public:
  virtual ~TrainingRun() = default;
  /// Continues from DIR/checkpoint.pt exactly where it stopped.
  virtual void resume() = 0;
  virtual void train() = 0;
  virtual int iteration() const = 0;
  /// The closing line: iterations, samples, the last losses or return, and where the exports are.
  virtual std::string report() const = 0;
};

/// The trainer for the run `config` describes (its `algorithm`, default ppo, and `task`), with
/// `overrides` applied; an unknown algorithm is refused naming the field. Unknown keys are
/// refused once the trainer and the task have read theirs.
std::unique_ptr<TrainingRun> make_training_run(const ConfigReader& config, const RunOverrides& overrides,
                                               const EnvMaker& make_env, const std::filesystem::path& out);

}  // namespace hipan
