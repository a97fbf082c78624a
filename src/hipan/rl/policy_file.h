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
// the same way.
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
  static PolicyFile load(const std::filesystem::path& path);
  /// Refuses the file unless its observation layout is `expected`.
  void require_layout(const ObsLayout& expected) const;

  int obs_dim() const { return obs_dim_; }
  int action_dim() const { return action_dim_; }
  const ObsLayout& layout() const { return layout_; }
  const SafetensorsFile& file() const { return file_; }
  /// The mean action for one observation (normalised inside), deterministic.
  std::vector<float> act(const std::vector<float>& obs) const;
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

 private:
  SafetensorsFile file_;
  std::string origin_;
  int obs_dim_{0}, action_dim_{0};
  std::vector<float> normalized(const std::vector<float>& obs) const;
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
  struct Estimator {
    std::string name;
    int offset{0}, size{0}, out{0};
    Chain chain;
    std::shared_ptr<const Spatial> spatial;  // set: the spatial encoder instead of the chain
  };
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
  bool normalize_{true};
  ObsLayout layout_;
};

}  // namespace hipan
