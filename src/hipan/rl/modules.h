// policy building blocks in libtorch: mlps (elu), a gaussian actor with a
// learnable state-independent log-std and a critic (asymmetric: the critic may
// read privileged observations), and an empirical observation normaliser.
#pragma once

#include <torch/torch.h>

#include <array>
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
  /// These dims (indices) stay at mean 0 and variance 1 (ppo.unnormalized_slices: the maps): update
  /// skips them and forward only divides them by 1 + eps: the whole computation's values with their
  /// statistics reset (theirs bit for bit; the other dims' up to the reductions' rounding). The
  /// high-level teacher's maps are 2345 of its 2363 dims, and the statistics and the subtraction
  /// over them were most of its roll-out's time (docs/PERFORMANCE.md).
  void keep_identity(const torch::Tensor& dims);
  /// Folds a batch (B x dim) into the running statistics.
  void update(const torch::Tensor& x);
  /// Folds a batch given by its size and moments over the normalised dims (its population
  /// variance): what update does once it has them, and what ranks that pooled theirs call.
  void fold(double n, const torch::Tensor& batch_mean, const torch::Tensor& batch_var);
  torch::Tensor forward(const torch::Tensor& x) const;
  torch::Tensor mean, var, count;
  double eps{1e-2};
  torch::Tensor normalized;  // the dims that are not kept at identity; undefined: every dim
};
TORCH_MODULE(Normalizer);

struct ConvEncoderConfig {
  std::vector<int> channels{16, 32, 32};  // per conv layer
  std::vector<int> kernels{5, 3, 3};
  std::vector<int> strides{2, 2, 2};
  int latent{32};                          // z_d, z_s in R^32 (paper Fig. 3)
};

/// The high level's spatial encoder (paper Fig. 3, SPEC §5): a convolution over M_3D and one over
/// M_2.5D, each to a feature vector, fused by a linear layer into z_s. M_3D's convolution is 3d
/// with kernels that span the map's full height (3 x 3 x 11): computed as a 2d convolution over
/// (x, y) with the height cells as channels, which libtorch runs ~60x faster than its conv3d on a
/// cpu (docs/navigation-teacher.md).
struct SpatialEncoderConfig {
  std::string slice3d, slice2d;     // the two map slices (contiguous, M_3D first) of the observation
  // further M_2.5D-shaped slices right after slice2d, read as more channels of its convolution (the
  // teacher's visits channel, issue #44)
  std::vector<std::string> extra2d;
  std::array<int, 3> shape3d{14, 11, 11};  // (x, y, z), x-major as the slice is laid out
  std::array<int, 2> shape2d{31, 21};      // (x, y)
  ConvEncoderConfig map3d{{16, 16}, {3, 3}, {1, 2}, 64};
  ConvEncoderConfig map25d{{8, 16, 16}, {3, 3, 3}, {2, 2, 1}, 64};
  int latent{32};                   // z_s in R^32 (paper Fig. 3)
  bool enabled() const { return !slice3d.empty(); }
  int channels2d() const { return 1 + static_cast<int>(extra2d.size()); }
};

struct ActorCriticConfig {
  std::vector<int> actor_hidden{256, 128, 64};
  std::vector<int> critic_hidden{256, 128, 64};
  double init_std{1.0};
  // the action std's ceiling (0: none). issue #19: v8f's rear calves' std grew to 4-6 (log 1.5-1.8)
  // while every other joint's stayed at 0.6-0.9; above the ceiling the std is clamped, and neither
  // the surrogate nor the entropy bonus pushes it further
  double max_std{0.0};
  // an optional encoder (paper Fig. 3): these contiguous slices of the actor's observation go
  // through an mlp to a latent z, and the actor (the backbone) reads [the other slices, z]
  std::vector<std::string> encoder_slices;
  std::vector<int> encoder_hidden{128, 64};
  int latent{32};  // z_d in R^32 (paper §IV-A)
  // or, instead of the mlp encoder, the spatial encoder over two map slices (the high level)
  SpatialEncoderConfig spatial;
};

/// Where the encoded part of the observation lies: [offset, offset + size); size 0 = no encoder.
struct EncodedSpan {
  int offset{0}, size{0};
};

/// A convolutional encoder of 2d inputs (C x H x W: the 2.5d map, depth images) to a latent.
/// glibc serves a block over 32 MB by mmap, with fresh pages (page faults) every call: a conv
/// stack run over a batch whose activations are that large spent 8-10x its arithmetic's time
/// faulting (2,048 frames of 45 x 80 through the student's cnn, measured 2026-12-18). Batches whose
/// largest activation would exceed this many bytes run in pieces that stay under it.
inline constexpr int64_t kConvPieceBytes = int64_t{24} << 20;

/// x (B x C x H x W) in channels-last memory, with strides that say so. libtorch's cpu convolution
/// runs an input whose strides suggest channels-last through mkldnn's channels-last kernels; a
/// one-channel batch (the 2.5d map, depth frames) keeps NCHW strides under
/// contiguous(ChannelsLast), and the student's cnn then took 2.4x as long backward, its DAgger
/// fit 1.1x (2026-12-23, docs/PERFORMANCE.md). The values are the same.
torch::Tensor channels_last(const torch::Tensor& x);

struct ConvEncoder2dImpl : torch::nn::Module {
  ConvEncoder2dImpl(int in_channels, int height, int width, const ConvEncoderConfig& config);
  /// (B x C x H x W) -> (B x latent), run channels-last; in pieces of at most piece_bytes of
  /// activations each (the same values: each image's path is its own).
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Sequential convs{nullptr};
  torch::nn::Linear project{nullptr};
  int64_t largest_activation{0};  // floats per image, over the conv layers' outputs
  int64_t piece_bytes{kConvPieceBytes};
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

/// The spatial encoder: z_s = W [elu(conv(M_3D)), elu(conv(M_2.5D))] + b, over the span
/// [M_3D, M_2.5D] of the observation (B x (X*Y*Z + X2*Y2)) -> (B x latent).
struct SpatialEncoderImpl : torch::nn::Module {
  explicit SpatialEncoderImpl(const SpatialEncoderConfig& config);
  torch::Tensor forward(const torch::Tensor& maps);
  SpatialEncoderConfig config;
  ConvEncoder2d map3d{nullptr};   // over (x, y), the height cells as channels
  ConvEncoder2d map25d{nullptr};
  torch::nn::Linear fuse{nullptr};
  int size3d{0}, size2d{0};
};
TORCH_MODULE(SpatialEncoder);

struct ActorCriticImpl : torch::nn::Module {
  ActorCriticImpl(int obs_dim, int critic_dim, int action_dim, const ActorCriticConfig& config,
                  EncodedSpan encoded = {});
  torch::Tensor action_mean(const torch::Tensor& obs);
  /// z of the encoder; undefined when there is none.
  torch::Tensor latent(const torch::Tensor& obs);
  /// The backbone on the unencoded slices and a given latent.
  torch::Tensor action_mean_with_latent(const torch::Tensor& obs, const torch::Tensor& z);
  torch::Tensor action_std() const { return max_log_std < 1e30 ? log_std.clamp_max(max_log_std).exp() : log_std.exp(); }
  /// The ceiling as a projection: log_std clamped at log(max_std) in place, after each optimizer
  /// step. Without it the clamp in action_std() alone froze a std that crossed the ceiling: above
  /// it the clamp passes no gradient, so neither the entropy bonus nor a surrogate asking for a
  /// narrower std moved it again (v8h-v8k sat at 1.0; docs/history/training-log.md, "v8l").
  void project_std();
  torch::Tensor value(const torch::Tensor& critic_obs);
  /// An encoder of either kind (the mlp's z_d or the spatial z_s).
  bool has_encoder() const { return !encoder.is_empty() || !spatial.is_empty(); }
  bool has_spatial() const { return !spatial.is_empty(); }
  Mlp actor{nullptr}, critic{nullptr}, encoder{nullptr};
  // the spatial encoders of the actor and of the critic (the critic's own weights, same span)
  SpatialEncoder spatial{nullptr}, critic_spatial{nullptr};
  EncodedSpan encoded;
  torch::Tensor log_std;
  double max_log_std{1e300};  // log(config.max_std), or no ceiling
};
TORCH_MODULE(ActorCritic);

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

/// Re-initialises every linear, conv and gru layer from `gen` (pytorch's default bounds: U(+-1/sqrt(fan_in)),
/// a gru's U(+-1/sqrt(hidden))), so that weights depend on the run's seed and no global rng.
void init_linear_layers(torch::nn::Module& module, torch::Generator& gen);

/// Appends a tensor (as float32) to a safetensors file under `name`.
void append_tensor(SafetensorsFile& file, const std::string& name, const torch::Tensor& t);
/// Appends an mlp's linear layers as prefix.k.weight / prefix.k.bias; returns their count.
int append_mlp(SafetensorsFile& file, const std::string& prefix, const Mlp& mlp);
/// The inverse: PREFIX.k.weight and PREFIX.k.bias into the mlp's k-th linear layer. Every layer must
/// be in the file with the mlp's shape, and the file may hold no more layers; errors name `origin`.
void copy_mlp_from_file(const SafetensorsFile& file, const std::string& prefix, Mlp& mlp, const std::string& origin);
/// Appends a spatial encoder as prefix.conv3d.k.{weight,bias} (then .project), prefix.conv2d...,
/// prefix.fuse (the torch-free PolicyFile runs them).
void append_spatial(SafetensorsFile& file, const std::string& prefix, const SpatialEncoder& encoder);
/// Appends a 2d conv encoder as prefix.k.{weight,bias} per conv layer, then prefix.project.
void append_conv_encoder(SafetensorsFile& file, const std::string& prefix, const ConvEncoder2d& encoder);
/// The bytes of a string as a uint8 tensor (for checkpoint archives), and back.
torch::Tensor bytes_tensor(const std::string& s);
std::string tensor_bytes(const torch::Tensor& t);

}  // namespace hipan
