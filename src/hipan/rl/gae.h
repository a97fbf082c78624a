// returns and advantages (schulman et al. 2016). time-outs are not terminal:
// a truncated step's reward gets gamma * V(final state) added, then the
// episode boundary stops the recursion either way.
#pragma once

#include <torch/torch.h>

namespace hipan {

/// rewards, values, dones: (T x N); last_values: (N). Returns advantages (T x N).
torch::Tensor compute_gae(const torch::Tensor& rewards, const torch::Tensor& values, const torch::Tensor& dones,
                          const torch::Tensor& last_values, double gamma, double lambda);

/// rewards + gamma * final_values where truncated (all (N) or (T x N)).
torch::Tensor bootstrap_truncated(const torch::Tensor& rewards, const torch::Tensor& truncated,
                                  const torch::Tensor& final_values, double gamma);

}  // namespace hipan
