// the on-policy runner (rsl_rl's OnPolicyRunner): roll out a VecEnv, update
// with PPO, log, checkpoint atomically, resume bit for bit, export the policy.
#pragma once

#include <torch/torch.h>

#include <atomic>
#include <deque>
#include <filesystem>
#include <string>

#include "hipan/core/config.h"
#include "hipan/rl/metrics_log.h"
#include "hipan/rl/ppo.h"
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
  std::string source_yaml;  // the fully resolved config, written to DIR/config.yaml

  /// Reads the keys above from the run's yaml (the top level), over the current values.
  void read_run_settings(const ConfigReader& c);
};

struct TrainConfig : RunSettings {
  PpoConfig ppo;
  std::string env_yaml;     // the task's own section, passed to its factory

  static TrainConfig from_config(const ConfigReader& c);
};

struct IterationStats {
  int iteration{0};
  int64_t samples{0};
  double wall_s{0};
  double mean_return{0}, mean_length{0};
  double surrogate{0}, value{0}, entropy{0}, kl{0}, learning_rate{0}, action_std{0};
  double samples_per_s{0};
  double rollout_s{0}, update_s{0};  // wall time of this iteration's two halves
  std::map<std::string, double> extras;
};

/// The span of the encoder's slices in `layout` (contiguous, in order); empty without an encoder.
EncodedSpan encoded_span(const ObsLayout& layout, const ActorCriticConfig& network);

class PpoTrainer {
 public:
  PpoTrainer(VecEnv& env, const TrainConfig& config, std::filesystem::path out_dir);

  /// Trains until `config.iterations` (or a stop request); checkpoints every save_interval,
  /// at the end and on stop. progress: print the live line.
  void train(bool progress = true);
  /// Continues from DIR/checkpoint.pt: weights, optimiser, normalisers, rng, env, logs.
  void resume();
  void save_checkpoint(const std::filesystem::path& path) const;
  void load_checkpoint(const std::filesystem::path& path);
  /// The deployment file (safetensors): actor, log-std, normaliser, layout and config metadata.
  void export_policy(const std::filesystem::path& path) const;

  int iteration() const { return iteration_; }
  const IterationStats& last() const { return last_; }
  /// Mean return of the most recent finished episodes (up to 100).
  double recent_return() const;
  ActorCritic& policy() { return policy_; }
  /// The mean action for raw (unnormalised) observations (N x obs_dim): the deployed behaviour.
  torch::Tensor act_deterministic(const torch::Tensor& obs);

  /// One rollout of steps_per_env steps into the batch (returns and advantages included).
  void rollout();
  /// The ppo update on the last rollout's batch.
  void update();

  /// Set from a signal handler: the trainer checkpoints and returns.
  static std::atomic<bool>& stop_requested();

 private:
  struct Batch {
    torch::Tensor obs, critic, actions, values, log_probs, means, advantages, returns;  // (B x ...)
  };
  void write_logs() const;

  VecEnv& env_;
  TrainConfig config_;
  std::filesystem::path out_;
  torch::Generator gen_;
  ActorCritic policy_{nullptr};
  Normalizer obs_norm_{nullptr}, critic_norm_{nullptr};
  torch::Tensor identity_obs_, identity_critic_;  // (dims) indices kept at mean 0, var 1
  std::unique_ptr<torch::optim::Adam> optimizer_;
  double lr_{0};
  int iteration_{0};
  int64_t samples_{0};
  double wall_s_{0};
  std::vector<float> cur_return_, cur_length_;
  std::deque<std::pair<float, float>> finished_;  // recent (return, length)
  MetricsLog metrics_;
  IterationStats last_;
  Batch batch_;
};

}  // namespace hipan
