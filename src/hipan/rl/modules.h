// policy building blocks in libtorch: mlps (elu), a gaussian actor with a
// learnable state-independent log-std and a critic (asymmetric: the critic may
// read privileged observations), and an empirical observation normaliser.
#pragma once

#include <torch/torch.h>

#include <vector>

namespace hipan {

/// Linear layers with ELU between them (and after the last one if activate_last).
struct MlpImpl : torch::nn::Module {
  MlpImpl(int in, const std::vector<int>& hidden, int out, bool activate_last = false);
  torch::Tensor forward(const torch::Tensor& x) { return layers->forward(x); }
  torch::nn::Sequential layers{nullptr};
  int in_dim{0}, out_dim{0};
};
TORCH_MODULE(Mlp);

/// Running mean and variance of observations (rsl_rl's EmpiricalNormalization).
struct NormalizerImpl : torch::nn::Module {
  explicit NormalizerImpl(int dim, double eps = 1e-2);
  /// Folds a batch (B x dim) into the running statistics.
  void update(const torch::Tensor& x);
  torch::Tensor forward(const torch::Tensor& x) const;
  torch::Tensor mean, var, count;
  double eps{1e-2};
};
TORCH_MODULE(Normalizer);

struct ActorCriticConfig {
  std::vector<int> actor_hidden{256, 128, 64};
  std::vector<int> critic_hidden{256, 128, 64};
  double init_std{1.0};
};

struct ActorCriticImpl : torch::nn::Module {
  ActorCriticImpl(int obs_dim, int critic_dim, int action_dim, const ActorCriticConfig& config);
  torch::Tensor action_mean(const torch::Tensor& obs) { return actor->forward(obs); }
  torch::Tensor action_std() const { return log_std.exp(); }
  torch::Tensor value(const torch::Tensor& critic_obs) { return critic->forward(critic_obs).squeeze(-1); }
  Mlp actor{nullptr}, critic{nullptr};
  torch::Tensor log_std;
};
TORCH_MODULE(ActorCritic);

/// Log-density of a diagonal gaussian, summed over the last dimension.
torch::Tensor gaussian_log_prob(const torch::Tensor& x, const torch::Tensor& mean, const torch::Tensor& std);
/// Entropy of a diagonal gaussian per sample, summed over the action dimension.
torch::Tensor gaussian_entropy(const torch::Tensor& std, int64_t batch);

/// Re-initialises every linear layer from `gen` (pytorch's default: U(+-1/sqrt(fan_in))), so that
/// weights depend on the run's seed and no global rng.
void init_linear_layers(torch::nn::Module& module, torch::Generator& gen);

}  // namespace hipan
