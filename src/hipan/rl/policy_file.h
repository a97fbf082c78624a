// a deployed policy (hipan-policy/1 in safetensors), read and run without
// libtorch: the loader checks the architecture, the shapes and the layout, and
// refuses a mismatched or corrupted file with a clear error.
//
// the architecture: estimators (elu mlps, each over one span of the normalised
// observation: the teacher's domain encoder, the student's domain and motion
// estimators) and a backbone (the actor mlp) over a list of inputs, each a
// span of the normalised observation or an estimator's output. a file with
// only an "encoder" entry reads as [the other slices, encoder(span)]; a "spatial" entry (the high
// level's encoder: convolutions over M_3D, its height as channels, and over M_2.5D, fused) reads
// the same way. a "recurrent" entry (the high-level student's spatial-perception estimator) is a
// convolution stack over a depth image, then a gru over [elu(the stack's features), further spans],
// then a linear head: it carries a memory from step to step, which the caller owns (one per
// episode) and passes to act().
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hipan/core/obs_layout.h"
#include "hipan/rl/safetensors.h"

namespace hipan {

class PolicyFile {
 public:
  PolicyFile() = default;
  // move-only: the layers point into the file's tensors, so a copy's would point into the original
  PolicyFile(const PolicyFile&) = delete;
  PolicyFile& operator=(const PolicyFile&) = delete;
  PolicyFile(PolicyFile&&) = default;
  PolicyFile& operator=(PolicyFile&&) = default;
  static PolicyFile load(const std::filesystem::path& path);
  /// The same from a file's bytes; `origin` names it in errors.
  static PolicyFile parse(const std::string& bytes, const std::string& origin);
  /// Refuses the file unless its observation layout is `expected`.
  void require_layout(const ObsLayout& expected) const;

  int obs_dim() const { return obs_dim_; }
  int action_dim() const { return action_dim_; }
  const ObsLayout& layout() const { return layout_; }
  const SafetensorsFile& file() const { return file_; }
  /// The mean action for one observation (normalised inside), deterministic. A recurrent policy
  /// refuses it: it needs the memory below.
  std::vector<float> act(const std::vector<float>& obs) const;
  /// The same action, and the encoder's latent (as latent() gives it) from the same pass: the
  /// encoder runs once.
  std::vector<float> act(const std::vector<float>& obs, std::vector<float>* latent) const;
  /// The mean actions for n observations at once: `obs` row after row (n x obs_dim), `out` the same
  /// (n x action_dim). Each layer is one matrix product over the batch, so the weights are read once
  /// for all n (issue #46: the physics tier's low-level passes); the same as act() row by row up to
  /// float rounding. A policy with a spatial or recurrent part refuses it.
  void act_batch(const float* obs, int n, float* out) const;
  /// A recurrent policy's step: reads and updates `memory` (memory_dim() values, zeros at an
  /// episode's start); writes the recurrent estimator's output into `latent` when given.
  std::vector<float> act(const std::vector<float>& obs, std::vector<float>& memory,
                         std::vector<float>* latent = nullptr) const;
  bool recurrent() const { return recurrent_ != nullptr; }
  /// The memory's size (0 for a feed-forward policy).
  int memory_dim() const;
  /// A recurrent policy's depth image: its span of the observation and its shape (h, w).
  int depth_offset() const;
  std::array<int, 2> depth_shape() const;
  /// The latent for one observation: the teacher's encoder z_d, the student's estimate of it
  /// (empty without one).
  std::vector<float> latent(const std::vector<float>& obs) const;
  bool has_encoder() const { return latent_ >= 0; }
  int latent_dim() const { return latent_ >= 0 ? estimators_[latent_].out : 0; }
  /// An estimator's output for one observation (in the backbone's units); throws Error if none.
  std::vector<float> estimate(const std::string& name, const std::vector<float>& obs) const;
  bool has_estimator(const std::string& name) const;
  /// A metadata entry, or `fallback` when absent.
  std::string metadata(const std::string& key, const std::string& fallback = "") const;
  /// The file it was loaded from (for messages).
  const std::string& origin() const { return origin_; }

 private:
  SafetensorsFile file_;
  std::string origin_;
  int obs_dim_{0}, action_dim_{0};
  std::vector<float> normalized(const std::vector<float>& obs) const;
  /// One observation (obs_dim values) normalised into `out`; throws on a value that is not finite.
  void normalize_into(const float* obs, float* out) const;
  struct Chain {
    std::vector<const NamedTensor*> weights, biases;
  };
  // a valid-padding convolution stack then a linear projection (the spatial encoder's halves)
  struct ConvLayer {
    const NamedTensor* weight{nullptr};  // (out x in x kd x kh x kw); 2d layers read kd = 1
    const NamedTensor* bias{nullptr};
    int stride{1};
  };
  struct ConvNet {
    std::array<int, 4> input{1, 1, 1, 1};  // channels, d, h, w
    std::vector<ConvLayer> layers;
    const NamedTensor* project_w{nullptr};
    const NamedTensor* project_b{nullptr};
  };
  struct Spatial {
    ConvNet net3d, net2d;
    const NamedTensor* fuse_w{nullptr};
    const NamedTensor* fuse_b{nullptr};
  };
  // the recurrent estimator: cnn over the depth span, gru over [elu(cnn), spans], linear head
  struct Recurrent {
    ConvNet cnn;
    std::vector<std::array<int, 2>> spans;  // (offset, size) of the gru's further inputs
    int memory{0}, input{0};
    const NamedTensor *w_ih{nullptr}, *w_hh{nullptr}, *b_ih{nullptr}, *b_hh{nullptr};
    const NamedTensor *head_w{nullptr}, *head_b{nullptr};
  };
  struct Estimator {
    std::string name;
    int offset{0}, size{0}, out{0};
    Chain chain;
    std::shared_ptr<const Spatial> spatial;  // set: the spatial encoder instead of the chain
  };
  std::vector<float> run_recurrent(const std::vector<float>& normalized, std::vector<float>& memory) const;
  /// `estimate`: the recurrent estimator's output; `latent`, when given, receives the latent
  /// estimator's output.
  std::vector<float> backbone(const std::vector<float>& normalized, const std::vector<float>* estimate,
                              std::vector<float>* latent = nullptr) const;
  std::shared_ptr<const Recurrent> recurrent_;
  int recurrent_estimator_{-1};
  static std::vector<float> run_conv_net(const ConvNet& net, const float* x);
  std::vector<float> run_spatial(const Spatial& s, const float* maps) const;
  struct Input {
    int offset{0}, size{0};
    int estimator{-1};  // >= 0: that estimator's output, else the span [offset, offset + size)
  };
  std::vector<float> run_estimator(const Estimator& e, const std::vector<float>& normalized) const;
  Chain actor_;
  std::vector<Estimator> estimators_;
  std::vector<Input> inputs_;
  int latent_{-1};
  const NamedTensor* mean_{nullptr};
  const NamedTensor* var_{nullptr};
  double eps_{1e-2};
  std::vector<float> norm_scale_;  // 1 / (sqrt(var) + eps), one a value
  bool normalize_{true};
  ObsLayout layout_;
};

}  // namespace hipan
