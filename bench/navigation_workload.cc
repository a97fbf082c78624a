// the `navigation` benchmark: the high-level teacher's training loop on the
// shipped config (configs/train/navigation-teacher.yaml), timed by part: the
// body-tier step, the observation (the local-map crops), the whole roll-out
// (policy forward included) and the ppo update, in one run.
#include <torch/torch.h>

#include <nlohmann/json.hpp>

#include "hipan/core/files.h"
#include "hipan/rl/trainer.h"
#include "hipan/tasks/navigation.h"
#include "hipan/world/family.h"
#include "workloads.h"

namespace hipan::bench {

nlohmann::json bench_navigation(int repeats) {
  const ConfigReader reader = ConfigReader::load(config_dir() / "train" / "navigation-teacher.yaml");
  TrainConfig c = TrainConfig::from_config(reader);
  NavigationEnv env(NavigationConfig::from_config(reader.child("env")), c.num_envs, 7);
  const int n = env.num_envs(), d = env.obs_layout().size();
  std::vector<float> obs(static_cast<size_t>(n) * d), crit(obs.size()), act(static_cast<size_t>(n) * 5, 0.1f);
  StepResult res;
  const double t_step = median_seconds([&] { env.step(act.data(), res); }, repeats * 4);
  const double t_obs = median_seconds([&] { env.observe(obs.data(), crit.data()); }, repeats * 4);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hipan_bench_navigation";
  PpoTrainer trainer(env, c, dir);
  const int64_t batch = static_cast<int64_t>(n) * c.ppo.steps_per_env;
  const double t_rollout = median_seconds([&] { trainer.rollout(); }, repeats);
  const double t_update = median_seconds([&] { trainer.update(); }, repeats);
  std::filesystem::remove_all(dir);
  return {{"benchmark", "navigation"},
          {"robots", n},
          {"steps_per_env", c.ppo.steps_per_env},
          {"epochs", c.ppo.epochs},
          {"torch_threads", c.torch_threads},
          {"env_step_robot_steps_per_s", n / t_step},
          {"observe_robot_steps_per_s", n / t_obs},
          {"rollout_steps_per_s", batch / t_rollout},
          {"update_samples_per_s", batch / t_update},
          {"end_to_end_samples_per_s", batch / (t_rollout + t_update)},
          {"share_env_step", t_step * c.ppo.steps_per_env / (t_rollout + t_update)},
          {"share_observe", t_obs * c.ppo.steps_per_env / (t_rollout + t_update)},
          {"share_update", t_update / (t_rollout + t_update)},
          {"target_end_to_end_samples_per_s", 5000}};
}

}  // namespace hipan::bench
