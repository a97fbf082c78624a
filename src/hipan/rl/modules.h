// policy building blocks in libtorch: mlps (elu), a gaussian actor with a
// learnable state-independent log-std and a critic (asymmetric: the critic may
// read privileged observations), and an empirical observation normaliser.
#pragma once

#include <torch/torch.h>

#include <string>
#include <vector>

#include "hipan/rl/safetensors.h"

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
  // an optional encoder (paper Fig. 3): these contiguous slices of the actor's observation go
  // through an mlp to a latent z, and the actor (the backbone) reads [the other slices, z]
  std::vector<std::string> encoder_slices;
  std::vector<int> encoder_hidden{128, 64};
  int latent{32};  // z_d in R^32 (paper §IV-A)
};

/// Where the encoded part of the observation lies: [offset, offset + size); size 0 = no encoder.
struct EncodedSpan {
  int offset{0}, size{0};
};

struct ActorCriticImpl : torch::nn::Module {
  ActorCriticImpl(int obs_dim, int critic_dim, int action_dim, const ActorCriticConfig& config,
                  EncodedSpan encoded = {});
  torch::Tensor action_mean(const torch::Tensor& obs);
  /// z of the encoder; undefined when there is none.
  torch::Tensor latent(const torch::Tensor& obs);
  /// The backbone on the unencoded slices and a given latent.
  torch::Tensor action_mean_with_latent(const torch::Tensor& obs, const torch::Tensor& z);
  torch::Tensor action_std() const { return log_std.exp(); }
  torch::Tensor value(const torch::Tensor& critic_obs) { return critic->forward(critic_obs).squeeze(-1); }
  bool has_encoder() const { return !encoder.is_empty(); }
  Mlp actor{nullptr}, critic{nullptr}, encoder{nullptr};
  EncodedSpan encoded;
  torch::Tensor log_std;
};
TORCH_MODULE(ActorCritic);

struct ConvEncoderConfig {
  std::vector<int> channels{16, 32, 32};  // per conv layer
  std::vector<int> kernels{5, 3, 3};
  std::vector<int> strides{2, 2, 2};
  int latent{32};                          // z_d, z_s in R^32 (paper Fig. 3)
};

/// A convolutional encoder of 2d inputs (C x H x W: the 2.5d map, depth images) to a latent.
struct ConvEncoder2dImpl : torch::nn::Module {
  ConvEncoder2dImpl(int in_channels, int height, int width, const ConvEncoderConfig& config);
  torch::Tensor forward(const torch::Tensor& x);  // (B x C x H x W) -> (B x latent)
  torch::nn::Sequential convs{nullptr};
  torch::nn::Linear project{nullptr};
};
TORCH_MODULE(ConvEncoder2d);

/// A convolutional encoder of 3d inputs (C x D x H x W: the 3d occupancy map) to a latent.
struct ConvEncoder3dImpl : torch::nn::Module {
  ConvEncoder3dImpl(int in_channels, int depth, int height, int width, const ConvEncoderConfig& config);
  torch::Tensor forward(const torch::Tensor& x);  // (B x C x D x H x W) -> (B x latent)
  torch::nn::Sequential convs{nullptr};
  torch::nn::Linear project{nullptr};
};
TORCH_MODULE(ConvEncoder3d);

/// An encoder composed with a backbone (paper Fig. 3): the encoder maps one slice of the
/// observation to a latent z, the backbone maps [the other slices, z] to the output.
struct LatentPolicyImpl : torch::nn::Module {
  /// encoded: [offset, offset + size) of the observation goes through `encoder` (an mlp here;
  /// conv encoders plug in through encode()).
  LatentPolicyImpl(int obs_dim, int encoded_offset, int encoded_size, const std::vector<int>& encoder_hidden,
                   int latent, const std::vector<int>& backbone_hidden, int out_dim);
  torch::Tensor encode(const torch::Tensor& obs);                       // (B x latent)
  torch::Tensor forward(const torch::Tensor& obs);                      // (B x out)
  torch::Tensor forward_with_latent(const torch::Tensor& obs, const torch::Tensor& z);
  Mlp encoder{nullptr}, backbone{nullptr};
  int offset{0}, size{0};
};
TORCH_MODULE(LatentPolicy);

/// The distillation loss (SPEC §4, §5): ||a - a_hat||^2 + ||z - z_hat||^2, each summed over its
/// dimension and averaged over the batch; an undefined latent pair is left out.
torch::Tensor distillation_loss(const torch::Tensor& action, const torch::Tensor& action_label,
                                const torch::Tensor& latent = {}, const torch::Tensor& latent_label = {});

/// Log-density of a diagonal gaussian, summed over the last dimension.
torch::Tensor gaussian_log_prob(const torch::Tensor& x, const torch::Tensor& mean, const torch::Tensor& std);
/// Entropy of a diagonal gaussian per sample, summed over the action dimension.
torch::Tensor gaussian_entropy(const torch::Tensor& std, int64_t batch);

/// Re-initialises every linear layer from `gen` (pytorch's default: U(+-1/sqrt(fan_in))), so that
/// weights depend on the run's seed and no global rng.
void init_linear_layers(torch::nn::Module& module, torch::Generator& gen);

/// Appends a tensor (as float32) to a safetensors file under `name`.
void append_tensor(SafetensorsFile& file, const std::string& name, const torch::Tensor& t);
/// Appends an mlp's linear layers as prefix.k.weight / prefix.k.bias; returns their count.
int append_mlp(SafetensorsFile& file, const std::string& prefix, const Mlp& mlp);
/// The bytes of a string as a uint8 tensor (for checkpoint archives), and back.
torch::Tensor bytes_tensor(const std::string& s);
std::string tensor_bytes(const torch::Tensor& t);

}  // namespace hipan
