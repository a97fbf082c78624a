// the `navigation` benchmark: the high-level teacher's training loop, timed by part: the tier's
// step, the observation (the local-map crops), the whole roll-out (policy forward included) and
// the ppo update, in one run. On the body tier (the default) the shipped config
// (configs/train/navigation-teacher.yaml); with --tier physics (issue #46) the teacher v3's config
// (configs/train/navigation-teacher-v3-visits.yaml, the one a physics-tier fine-tune resumes) with
// every robot in mujoco under the low-level student, and where the physics tier's step goes.
#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <tbb/info.h>

#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/rl/trainer.h"
#include "hipan/tasks/navigation.h"
#include "hipan/tier/physics_tier.h"
#include "hipan/world/family.h"
#include "workloads.h"

namespace hipan::bench {

nlohmann::json bench_navigation(int repeats, const std::string& tier) {
  check_tier_name(tier, "--tier");
  const bool physics = tier == "physics";
  const std::string config = physics ? "navigation-teacher-v3-visits.yaml" : "navigation-teacher.yaml";
  const ConfigReader reader = ConfigReader::load(config_dir() / "train" / config);
  TrainConfig c = TrainConfig::from_config(reader);
  NavigationConfig nc = NavigationConfig::from_config(reader.child("env"));
  if (physics) nc.physics.share = 1.0;  // every robot in mujoco
  NavigationEnv env(nc, c.num_envs, 7);
  const int n = env.num_envs(), d = env.obs_layout().size();
  std::vector<float> obs(static_cast<size_t>(n) * d), crit(obs.size()), act(static_cast<size_t>(n) * 5, 0.1f);
  StepResult res;
  const int step_runs = physics ? repeats : repeats * 4;  // a physics step is ~1000x a body step
  const double t_step = median_seconds([&] { env.step(act.data(), res); }, step_runs);
  const double t_obs = median_seconds([&] { env.observe(obs.data(), crit.data()); }, repeats * 4);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hipan_bench_navigation";
  PpoTrainer trainer(env, c, dir);
  const int64_t batch = static_cast<int64_t>(n) * c.ppo.steps_per_env;
  const double t_rollout = median_seconds([&] { trainer.rollout(); }, repeats);
  const double t_update = median_seconds([&] { trainer.update(); }, repeats);
  std::filesystem::remove_all(dir);
  const double total = t_rollout + t_update;
  nlohmann::json j = {{"benchmark", "navigation"},
                      {"tier", tier},
                      {"config", "configs/train/" + config},
                      {"robots", n},
                      {"steps_per_env", c.ppo.steps_per_env},
                      {"epochs", c.ppo.epochs},
                      {"torch_threads", c.torch_threads},
                      {"env_step_robot_steps_per_s", n / t_step},
                      {"observe_robot_steps_per_s", n / t_obs},
                      {"rollout_steps_per_s", batch / t_rollout},
                      {"update_samples_per_s", batch / t_update},
                      {"end_to_end_samples_per_s", batch / total},
                      {"share_env_step", t_step * c.ppo.steps_per_env / total},
                      {"share_observe", t_obs * c.ppo.steps_per_env / total},
                      {"share_update", t_update / total},
                      {"target_end_to_end_samples_per_s", physics ? 2000 : 5000}};
  if (physics) {
    // where a physics-tier robot's step goes, per robot and high-level step (the cpu time of the
    // robots' own tiers, summed over the pool's threads): mujoco's pd loop and mj_step, and the
    // low-level controller (proprioception, the student, the estimator)
    PhysicsTierTimes sum;
    for (int i = 0; i < n; ++i) {
      const auto* p = dynamic_cast<const PhysicsTier*>(&env.tier(i));
      if (p == nullptr) throw Error("bench navigation --tier physics: a robot is not on the physics tier");
      sum.physics_s += p->times().physics_s, sum.controller_s += p->times().controller_s;
      sum.low_level_steps += p->times().low_level_steps;
    }
    // per high-level robot step: the sums over every low-level step, times low_level_steps
    const double per_high =
        sum.low_level_steps > 0 ? static_cast<double>(nc.physics.tier.low_level_steps) / sum.low_level_steps : 0.0;
    j["physics_us_per_robot_step"] = 1e6 * sum.physics_s * per_high;
    j["controller_us_per_robot_step"] = 1e6 * sum.controller_s * per_high;
    j["env_step_cpu_us_per_robot_step"] = 1e6 * t_step * tbb::info::default_concurrency() / n;
  }
  return j;
}

}  // namespace hipan::bench
