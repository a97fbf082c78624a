// the `navigation` benchmark: the high-level teacher's training loop, timed by part: the tier's
// step, the observation (the local-map crops), the whole roll-out (policy forward included) and
// the ppo update, in one run. On the body tier (the default) the shipped config
// (configs/train/navigation-teacher.yaml); with --tier physics (issue #46) the teacher v3's config
// (configs/train/navigation-teacher-v3-visits.yaml, the one a physics-tier fine-tune resumes) with
// every robot in mujoco under the low-level student, and where the physics tier's step goes.
#include <torch/torch.h>

#include <algorithm>
#include <array>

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
  double t_step = 0, t_step_alone = 0;
  // the robots' tier times now, summed (a tier's count restarts with its episode's new tier)
  auto tier_times = [&] {
    PhysicsTierTimes sum;
    for (int i = 0; i < n; ++i) {
      const auto* p = dynamic_cast<const PhysicsTier*>(&env.tier(i));
      if (p == nullptr) throw Error("bench navigation --tier physics: a robot is not on the physics tier");
      sum.physics_s += p->times().physics_s, sum.controller_s += p->times().controller_s;
      sum.low_level_steps += p->times().low_level_steps;
    }
    return sum;
  };
  std::array<PhysicsTierTimes, 2> spent{};  // batched, one robot a pass: over the timed steps
  auto timed_step = [&](PhysicsTierTimes& into) {
    const PhysicsTierTimes a = tier_times();
    const double t = median_seconds([&] { env.step(act.data(), res); }, 1);
    const PhysicsTierTimes b = tier_times();
    if (b.low_level_steps > a.low_level_steps) {  // no episode restarted its tier in between
      into.physics_s += b.physics_s - a.physics_s, into.controller_s += b.controller_s - a.controller_s;
      into.low_level_steps += b.low_level_steps - a.low_level_steps;
    }
    return t;
  };
  if (physics) {
    // the low-level student batched over the robots (issue #46) against one robot a pass, the
    // reference, alternated in this run
    const int batch = nc.physics.controller_batch;
    std::vector<double> batched, alone;
    for (int r = 0; r < std::max(3, step_runs); ++r) {
      env.set_controller_batch(1);
      alone.push_back(timed_step(spent[1]));
      env.set_controller_batch(batch);
      batched.push_back(timed_step(spent[0]));
    }
    std::sort(batched.begin(), batched.end()), std::sort(alone.begin(), alone.end());
    t_step = batched[batched.size() / 2], t_step_alone = alone[alone.size() / 2];
  } else {
    t_step = median_seconds([&] { env.step(act.data(), res); }, step_runs);
  }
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
    // low-level controller (proprioception, the student, the estimator); over the timed steps of
    // each mode, the sums over the low-level steps times low_level_steps
    auto per_step_us = [&](const PhysicsTierTimes& t, double x) {
      return t.low_level_steps > 0 ? 1e6 * x * nc.physics.tier.low_level_steps / t.low_level_steps : 0.0;
    };
    j["physics_us_per_robot_step"] = per_step_us(spent[0], spent[0].physics_s);
    j["controller_us_per_robot_step"] = per_step_us(spent[0], spent[0].controller_s);
    j["controller_us_per_robot_step_one_robot_a_pass"] = per_step_us(spent[1], spent[1].controller_s);
    j["env_step_cpu_us_per_robot_step"] = 1e6 * t_step * tbb::info::default_concurrency() / n;
    j["controller_batch"] = nc.physics.controller_batch;
    j["env_step_one_robot_a_pass_robot_steps_per_s"] = n / t_step_alone;
    j["env_step_batched_over_one_robot_a_pass"] = t_step_alone / t_step;
  }
  return j;
}

}  // namespace hipan::bench
