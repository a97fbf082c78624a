#include "hipan/rl/trainer_registry.h"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <utility>

#include "hipan/core/error.h"
#include "hipan/rl/distributed.h"
#include "hipan/rl/nav_student.h"
#include "hipan/rl/student.h"
#include "hipan/rl/trainer.h"

namespace hipan {

void RunOverrides::apply(RunSettings& run) const {
  if (!task.empty()) run.task = task;
  if (iterations >= 0) run.iterations = iterations;
  if (seed >= 0) run.seed = static_cast<uint64_t>(seed);
  YAML::Node resolved = YAML::Load(run.source_yaml);
  resolved["task"] = run.task;
  resolved["iterations"] = run.iterations;
  resolved["seed"] = run.seed;
  run.source_yaml = YAML::Dump(resolved) + "\n";
}

namespace {

// a trainer of type T (PpoTrainer, StudentTrainer, NavStudentTrainer) over its own environment
template <class T, class Config>
class Run : public TrainingRun {
 public:
  using Report = std::function<std::string(const T&, const std::filesystem::path&)>;
  Run(std::unique_ptr<VecEnv> env, const Config& config, const std::filesystem::path& out, Report report)
      : env_(std::move(env)), trainer_(*env_, config, out), out_(out), report_(std::move(report)) {}
  void resume() override { trainer_.resume(); }
  void train() override { trainer_.train(); }
  int iteration() const override { return trainer_.iteration(); }
  std::string report() const override { return report_(trainer_, out_); }

 private:
  std::unique_ptr<VecEnv> env_;
  T trainer_;
  std::filesystem::path out_;
  Report report_;
};

// the run's recorded config: every value it read, the code's defaults included (ConfigReader::resolved),
// once the trainer and the task have read theirs, with the command line's overrides over them
template <class Config>
void record_resolved(const ConfigReader& reader, const RunOverrides& o, Config& config) {
  config.source_yaml = YAML::Dump(reader.resolved()) + "\n";
  o.apply(config);
}

using Maker = std::function<std::unique_ptr<TrainingRun>(const ConfigReader&, const RunOverrides&, const EnvMaker&,
                                                         const std::filesystem::path&)>;

// a Run of trainer T: the overrides applied, the env made, the resolved config recorded
template <class T, class Config>
std::unique_ptr<TrainingRun> make_run(Config config, const ConfigReader& reader, const RunOverrides& o,
                                      const EnvMaker& make_env, const std::filesystem::path& out,
                                      typename Run<T, Config>::Report report) {
  o.apply(config);
  // a distributed run's ranks each roll out their own robots: the env's seed is seed + rank (issue #47)
  const ProcessGroup* group = process_group();
  auto env = make_env(config.task, reader.child("env"), config.num_envs, config.seed + rank_of(group));
  record_resolved(reader, o, config);
  return std::make_unique<Run<T, Config>>(std::move(env), config, out, std::move(report));
}

// a shaping term's discount must be the return's, or the shaping changes the objective (issue #44): the
// navigation task's r11 names its gamma, and ppo refuses any other but 1 (the plain difference d - d',
// v1-v2f's form: shaping plus a cost of (1 - gamma) d' a step, a declared departure where it is used)
void check_shaping_gamma(const ConfigReader& reader, const TrainConfig& config) {
  if (!reader.has("env") || !reader.child("env").has("rewards")) return;
  const ConfigReader rewards = reader.child("env").child("rewards");
  if (!rewards.has("progress_gamma")) return;
  const double g = rewards.get_double("progress_gamma", config.ppo.gamma);
  if (std::abs(g - config.ppo.gamma) > 1e-12 && g != 1.0) {
    throw UsageError(fmt::format("{}: {} is not ppo.gamma ({}): potential-based shaping needs the return's own "
                                 "discount, or it changes the objective",
                                 rewards.where("progress_gamma"), g, config.ppo.gamma));
  }
}

std::unique_ptr<TrainingRun> make_ppo(const ConfigReader& reader, const RunOverrides& o, const EnvMaker& make_env,
                                      const std::filesystem::path& out) {
  const TrainConfig config = TrainConfig::from_config(reader);
  check_shaping_gamma(reader, config);
  return make_run<PpoTrainer>(config, reader, o, make_env, out,
                              [](const PpoTrainer& t, const std::filesystem::path& dir) {
                                return fmt::format("{}: {} iterations, {} samples, mean return {:.2f}; policy in "
                                                   "{}/policy.safetensors",
                                                   dir.string(), t.iteration(), t.last().samples,
                                                   t.last().mean_return, dir.string());
                              });
}

// the low-level student (SPEC §4): dagger on the locomotion teacher
std::unique_ptr<TrainingRun> make_student(const ConfigReader& reader, const RunOverrides& o, const EnvMaker& make_env,
                                          const std::filesystem::path& out) {
  return make_run<StudentTrainer>(
      StudentTrainConfig::from_config(reader), reader, o, make_env, out,
      [](const StudentTrainer& t, const std::filesystem::path& dir) {
        const auto l = t.last_losses();
        return fmt::format("{}: {} iterations, {} samples, losses a {:.4f} z {:.4f} m {:.4f}; student in "
                           "{}/student.safetensors, motion estimator in {}/motion_estimator.safetensors",
                           dir.string(), t.iteration(), t.samples(), l[0], l[1], l[2], dir.string(), dir.string());
      });
}

// the high-level student (SPEC §5, issue #21): depth, a recurrent perception estimator, dagger on the teacher
std::unique_ptr<TrainingRun> make_nav_student(const ConfigReader& reader, const RunOverrides& o,
                                              const EnvMaker& make_env, const std::filesystem::path& out) {
  NavStudentTrainConfig config = NavStudentTrainConfig::from_config(reader);
  // a relative teacher path reads from the working directory, else from the repository (models/...)
  if (config.teacher.is_relative() && !std::filesystem::exists(config.teacher)) {
    config.teacher = repository_dir() / config.teacher;
  }
  return make_run<NavStudentTrainer>(
      config, reader, o, make_env, out, [](const NavStudentTrainer& t, const std::filesystem::path& dir) {
        const auto l = t.last_losses();
        return fmt::format("{}: {} iterations, {} samples, losses c {:.4f} z {:.4f}, success {:.2f}; student in "
                           "{}/student.safetensors",
                           dir.string(), t.iteration(), t.samples(), l[0], l[1], t.recent_success(), dir.string());
      });
}

// (algorithm, task) -> maker; "*" matches any task, an exact task first
const std::map<std::pair<std::string, std::string>, Maker>& registry() {
  static const std::map<std::pair<std::string, std::string>, Maker> r{
      {{"ppo", "*"}, make_ppo},
      {{"dagger", "navigation"}, make_nav_student},
      {{"dagger", "*"}, make_student},
  };
  return r;
}

}  // namespace

std::unique_ptr<TrainingRun> make_training_run(const ConfigReader& reader, const RunOverrides& overrides,
                                               const EnvMaker& make_env, const std::filesystem::path& out) {
  const std::string algorithm = reader.get_string("algorithm", "ppo");
  const std::string task = overrides.task.empty() ? reader.get_string("task", "") : overrides.task;
  const auto& r = registry();
  auto it = r.find({algorithm, task});
  if (it == r.end()) it = r.find({algorithm, "*"});
  if (it == r.end()) {
    std::vector<std::string> algorithms;
    for (const auto& [key, maker] : r) {
      if (algorithms.empty() || algorithms.back() != key.first) algorithms.push_back(key.first);
    }
    reader.fail("algorithm", fmt::format("one of {}", fmt::join(algorithms, ", ")));
  }
  auto run = it->second(reader, overrides, make_env, out);
  reader.check_unknown();  // the trainer and the task have read what they use
  return run;
}

}  // namespace hipan
