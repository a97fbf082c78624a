// the `rl` benchmark: one ppo update against bare libtorch forward + backward +
// adam on the same networks and mini-batches, in one run.
#include <torch/torch.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "hipan/core/rng.h"
#include "hipan/rl/trainer.h"
#include "workloads.h"

namespace hipan::bench {

namespace {

// an env of random numbers with the go1 teacher's sizes: nothing to simulate
class NoiseEnv : public VecEnv {
 public:
  NoiseEnv(int n, int obs, int act) : n_(n), act_(act), layout_(ObsLayout::sequential("noise", {{"x", obs}})) {}
  int num_envs() const override { return n_; }
  int action_dim() const override { return act_; }
  const ObsLayout& obs_layout() const override { return layout_; }
  void reset(const std::vector<int>&) override {}
  void observe(float* o, float* c) const override {
    Rng rng(step_);
    for (int i = 0; i < n_ * layout_.size(); ++i) o[i] = c[i] = static_cast<float>(rng.normal());
  }
  void step(const float*, StepResult& r) override {
    Rng rng(step_++, 1);
    r.rewards.resize(n_);
    for (auto& x : r.rewards) x = static_cast<float>(rng.normal());
    r.terminated.assign(n_, 0);
    r.truncated.assign(n_, 0);
  }
  std::string save_state() const override { return ""; }
  void load_state(const std::string&) override {}

 private:
  int n_, act_;
  ObsLayout layout_;
  uint64_t step_{0};
};

}  // namespace

nlohmann::json bench_rl(int repeats) {
  const int envs = 256, obs = 64, act = 12;
  TrainConfig c;
  c.task = "noise";
  c.num_envs = envs;
  c.ppo.network.actor_hidden = {512, 256, 128};
  c.ppo.network.critic_hidden = {512, 256, 128};
  c.torch_threads = 2;
  NoiseEnv env(envs, obs, act);
  PpoTrainer trainer(env, c, std::filesystem::temp_directory_path() / "hipan_bench_rl");
  trainer.rollout();
  const int64_t batch = static_cast<int64_t>(envs) * c.ppo.steps_per_env;
  const int64_t passes = static_cast<int64_t>(c.ppo.epochs) * batch;  // samples seen per update
  const double t_update = median_seconds([&] { trainer.update(); }, repeats);
  // bare libtorch: the same actor and critic, the same mini-batches, forward + backward + adam
  torch::manual_seed(0);
  Mlp actor(obs, c.ppo.network.actor_hidden, act), critic(obs, c.ppo.network.critic_hidden, 1);
  std::vector<torch::Tensor> params = actor->parameters();
  for (const auto& p : critic->parameters()) params.push_back(p);
  torch::optim::Adam adam(params, torch::optim::AdamOptions(1e-3));
  const auto x = torch::randn({batch, obs}), target_a = torch::randn({batch, act}), target_v = torch::randn({batch, 1});
  const int64_t mb = batch / c.ppo.minibatches;
  const double t_raw = median_seconds(
      [&] {
        for (int e = 0; e < c.ppo.epochs; ++e) {
          for (int m = 0; m < c.ppo.minibatches; ++m) {
            const auto xs = x.slice(0, m * mb, (m + 1) * mb);
            const auto loss = (actor->forward(xs) - target_a.slice(0, m * mb, (m + 1) * mb)).pow(2).mean() +
                              (critic->forward(xs) - target_v.slice(0, m * mb, (m + 1) * mb)).pow(2).mean();
            adam.zero_grad();
            loss.backward();
            adam.step();
          }
        }
      },
      repeats);
  return {{"benchmark", "rl"},
          {"networks", "512-256-128 actor and critic"},
          {"batch", batch},
          {"minibatches", c.ppo.minibatches},
          {"epochs", c.ppo.epochs},
          {"torch_threads", c.torch_threads},
          {"update_samples_per_s", passes / t_update},
          {"raw_samples_per_s", passes / t_raw},
          {"ratio_vs_raw", t_raw / t_update},
          {"ratio_target", 0.8}};
}

}  // namespace hipan::bench
