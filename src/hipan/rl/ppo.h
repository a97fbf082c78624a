// proximal policy optimisation (schulman et al. 2017) with rsl_rl's defaults,
// every one settable in yaml.
#pragma once

#include <torch/torch.h>

#include "hipan/core/config.h"
#include "hipan/rl/modules.h"

namespace hipan {

struct PpoConfig {
  int steps_per_env{24};      // rsl_rl num_steps_per_env
  int epochs{5};              // num_learning_epochs
  int minibatches{4};         // num_mini_batches
  double clip{0.2};           // clip_param
  bool clipped_value_loss{true};
  double value_coef{1.0};     // value_loss_coef
  double gamma{0.99};
  double lambda{0.95};
  double entropy_coef{0.01};
  double learning_rate{1e-3};
  bool adaptive_lr{true};     // schedule "adaptive" on a kl target
  bool linear_lr{false};      // schedule "linear": annealed from learning_rate to 0 over the iterations
  double desired_kl{0.01};
  double max_grad_norm{1.0};
  ActorCriticConfig network;
  bool normalize_obs{true};   // empirical normalisation, saved with the policy
  // slices passed through unnormalised (mean 0, var 1): occupancy and elevation maps, whose
  // rarely-seen cells would otherwise be scaled by 1 / eps when they first appear
  std::vector<std::string> unnormalized_slices;
  // rsl_rl's symmetry (its `symmetry_cfg`): the env's mirror (VecEnv::symmetry) of every sample
  // joins the update with the original's advantage, return and old log-probability; the mirror
  // loss adds coef x mse(mean(M s), M mean(s)), the mirrored mean held fixed
  bool symmetry_augmentation{false};
  double mirror_loss_coef{0.0};
  // the mirrored samples' old log-probability: false, the original's (rsl_rl's); true, the
  // roll-out policy's at the mirrored state, log pi_old(M a | M s). neither is safe while the
  // policy is far from symmetric (issue #19, docs/history/training-log.md): with the original's, the mirrored
  // actions' positive advantages, unclipped below 1 - eps, widen the std; with their own, a
  // narrow std makes their ratios explode above 1 + eps (v8h's loss went to nan). the mirror loss
  // has neither fault
  bool mirrored_old_log_prob{false};
  // fine-tuning: the actor (its encoder, log-std and observation normaliser) starts as this exported
  // policy's, the critic fresh; for the first critic_warmup iterations only the critic learns, so
  // that a critic that knows nothing yet does not steer the actor (issue #19, v8j)
  std::string init_policy;
  // slices of the observation that the checkpoint resumed from was written without (issue #44: the
  // teacher's visits channel beside M_2.5D): its weights carry over, the inputs from these slices
  // start at zero weight, so the widened policy acts as the checkpoint's; the optimiser starts afresh.
  // used only when the checkpoint's observation is the narrower one (a later resume is a plain one)
  std::vector<std::string> resume_widening;
  int critic_warmup{0};
  int update_threads{0};      // torch threads in the update (0: the run's torch_threads); the roll-out
                              // keeps torch_threads, beside the env's pool

  static PpoConfig from_config(const ConfigReader& c);
};

/// network.spatial: slices [M_3D, M_2.5D], shape3d, shape2d, map3d and map25d (each: channels,
/// kernels, strides, features), latent.
SpatialEncoderConfig spatial_encoder_config(const ConfigReader& c);
/// A yaml list of hidden-layer sizes (positive integers); `fallback` when the key is absent.
std::vector<int> layer_sizes(const ConfigReader& c, const std::string& key, const std::vector<int>& fallback);
/// A conv stack's channels, kernels, strides (one entry per layer) and its output size `features`,
/// over `fallback`.
ConvEncoderConfig conv_encoder_config(const ConfigReader& c, ConvEncoderConfig fallback);

/// The clipped surrogate loss, averaged: mean(max(-A r, -A clip(r, 1-e, 1+e))).
torch::Tensor surrogate_loss(const torch::Tensor& ratio, const torch::Tensor& advantages, double clip);
/// The (clipped) value loss: mean(max((v - R)^2, (v_old + clip(v - v_old) - R)^2)).
torch::Tensor value_loss(const torch::Tensor& values, const torch::Tensor& old_values, const torch::Tensor& returns,
                         double clip, bool clipped);
/// KL(old || new) of diagonal gaussians, averaged over the batch.
torch::Tensor gaussian_kl(const torch::Tensor& old_mean, const torch::Tensor& old_std, const torch::Tensor& mean,
                          const torch::Tensor& std);
/// rsl_rl's adaptive step: /1.5 above 2x the target, *1.5 below half of it, in [1e-5, 1e-2].
double adapt_learning_rate(double lr, double kl, double desired_kl);

}  // namespace hipan
