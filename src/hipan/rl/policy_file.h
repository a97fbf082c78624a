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

 private:
  SafetensorsFile file_;
  std::string origin_;
  int obs_dim_{0}, action_dim_{0};
  std::vector<const NamedTensor*> weights_, biases_;
  const NamedTensor* mean_{nullptr};
  const NamedTensor* var_{nullptr};
  double eps_{1e-2};
  bool normalize_{true};
  ObsLayout layout_;
};

}  // namespace hipan
