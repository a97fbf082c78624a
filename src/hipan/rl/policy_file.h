// a deployed policy (hipan-policy/1 in safetensors), read and run without
// libtorch: the loader checks the architecture, the shapes and the layout, and
// refuses a mismatched or corrupted file with a clear error.
#pragma once

#include <filesystem>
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
  /// The encoder's latent for one observation (empty without an encoder).
  std::vector<float> latent(const std::vector<float>& obs) const;
  bool has_encoder() const { return !enc_weights_.empty(); }
  int latent_dim() const { return latent_dim_; }
  /// A metadata entry, or `fallback` when absent.
  std::string metadata(const std::string& key, const std::string& fallback = "") const;

 private:
  SafetensorsFile file_;
  std::string origin_;
  int obs_dim_{0}, action_dim_{0};
  std::vector<float> normalized(const std::vector<float>& obs) const;
  std::vector<const NamedTensor*> weights_, biases_;
  std::vector<const NamedTensor*> enc_weights_, enc_biases_;
  int enc_offset_{0}, enc_size_{0}, latent_dim_{0};
  const NamedTensor* mean_{nullptr};
  const NamedTensor* var_{nullptr};
  double eps_{1e-2};
  bool normalize_{true};
  ObsLayout layout_;
};

}  // namespace hipan
