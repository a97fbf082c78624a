// the on-policy runner (rsl_rl's OnPolicyRunner): roll out a VecEnv, update
// with PPO, log, checkpoint atomically, resume bit for bit, export the policy.
#pragma once

#include <torch/torch.h>

#include <atomic>
#include <deque>
#include <filesystem>
#include <string>

#include "hipan/core/config.h"
#include "hipan/rl/distributed.h"
#include "hipan/rl/metrics_log.h"
#include "hipan/rl/ppo.h"
#include "hipan/rl/runner.h"
#include "hipan/rl/vec_env.h"

namespace hipan {

struct TrainConfig : RunSettings {
  PpoConfig ppo;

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

class PpoTrainer : public TrainingAlgorithm {
 public:
  /// group: the run's ranks (issue #47; process_group(), from the launch variables), nullptr for one
  /// process. Each rank rolls out its own envs with seed + rank; the replicas start from rank 0's
  /// parameters and stay one model (rl/data_parallel.h).
  PpoTrainer(VecEnv& env, const TrainConfig& config, std::filesystem::path out_dir,
             ProcessGroup* group = process_group());

  /// Trains until `config.iterations` (or a stop request); checkpoints every save_interval,
  /// at the end and on stop. progress: print the live line.
  void train(bool progress = true);
  /// Continues from DIR/checkpoint.pt: weights, optimiser, normalisers, rng, env, logs. Ranks: rank
  /// 0 reads it and hands it to the others through the store; each rank > 0 then reads its own
  /// env, rng and episodes from DIR/ranks/RANK.pt. Refused, by name, with another world size.
  void resume();
  void save_checkpoint(const std::filesystem::path& path) const;
  void load_checkpoint(const std::filesystem::path& path);
  /// A rank > 0's own part of a checkpoint: its env's state (a curriculum's levels), rng, episodes.
  void save_rank_state(const std::filesystem::path& path) const;
  void load_rank_state(const std::filesystem::path& path);
  /// The deployment file (safetensors): actor, log-std, normaliser, layout and config metadata.
  void export_policy(const std::filesystem::path& path) const;

  int iteration() const override { return iteration_; }
  double wall_s() const override { return wall_s_; }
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

  // --- the runner's algorithm (rl/runner.h) ---
  void collect() override { rollout(); }
  void learn() override { update(); }
  std::string close_iteration(const IterationTime& time) override;
  void save() override;
  std::string summary() const override;
  int rank() const override { return rank_of(group_); }
  std::vector<bool> agree(const std::vector<bool>& flags) override;

  /// Set from a signal handler: the trainer checkpoints and returns (training_stop_requested()).
  static std::atomic<bool>& stop_requested() { return training_stop_requested(); }

 private:
  /// ppo.init_policy: the actor, encoder, log-std and observation normaliser from an exported file.
  void init_from_policy(const std::filesystem::path& file);
  /// ppo.resume_widening: loads a checkpoint written without those slices into this wider network
  /// (their inputs at zero weight); false when the checkpoint is of this network's size.
  bool load_widened(torch::serialize::InputArchive& model, torch::serialize::InputArchive& obs_norm,
                    torch::serialize::InputArchive& critic_norm, const std::string& origin);
  /// ppo.unnormalized_slices: the normalisers keep those dims at mean 0, variance 1.
  void keep_identity_dims();
  struct Batch {
    torch::Tensor obs, critic, actions, values, log_probs, means, advantages, returns;  // (B x ...)
    torch::Tensor mirrored_obs, mirrored_critic, mirrored_actions;  // the env's mirror, normalised as obs
    torch::Tensor mirrored_log_probs;  // log pi_old(M a | M s), with mirrored_old_log_prob
  };
  /// The roll-out's (T x N x ...) tensors, kept from one iteration to the next.
  struct RolloutStorage {
    torch::Tensor obs, critic, actions, rewards, dones, values, log_probs, means;
    torch::Tensor mirrored_obs, mirrored_critic;
  };
  void write_logs() const;
  /// The checkpoint's archive, shared by the ranks (from a file or rank 0's bytes).
  void load_archive(torch::serialize::InputArchive& ar, const std::string& origin);
  /// The parameters and normaliser statistics every replica holds alike.
  std::vector<torch::Tensor> replicated() const;

  VecEnv& env_;
  TrainConfig config_;
  std::filesystem::path out_;
  ProcessGroup* group_{nullptr};
  double comm_s_{0};  // this iteration's wall time in the ranks' collectives (dist/comm_s)
  torch::Generator gen_;
  ActorCritic policy_{nullptr};
  Normalizer obs_norm_{nullptr}, critic_norm_{nullptr};
  torch::Tensor identity_obs_, identity_critic_;  // (dims) indices kept at mean 0, var 1
  // the env's mirror (VecEnv::symmetry) as (source, sign) tensors; undefined unless the config asks
  torch::Tensor mirror_obs_[2], mirror_critic_[2], mirror_action_[2];
  std::unique_ptr<torch::optim::Adam> optimizer_;
  double lr_{0};
  int iteration_{0};
  int64_t samples_{0};
  double wall_s_{0};
  EpisodeTracker episodes_;
  MetricsLog metrics_;
  IterationStats last_;
  Batch batch_;
  RolloutStorage storage_;
};

}  // namespace hipan
